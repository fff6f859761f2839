"""How many environment steps the committed results say a (task, hand, design space) cell needs.

`learn train --steps N` with N below what any committed run of the cell took to reach 80 % evaluation
success most likely trains a policy that solves nothing; `fewest_steps_needed` reads the sweeps'
`summary.csv` files (the csv module only: no torch or pybullet, so it costs nothing before training)
and `steps_warning` turns it into the one line `learn train` prints on stderr.

A committed run counts when its deterministic evaluation succeeded (`eval_success` >= 0.8) and it
records when training got there: `steps_to_80_sustained` (80 % held to the end), or `steps_to_80`
(first reached) for rows without the sustained column. The cell's number is the smallest over its
runs, of any method: the least the results show is enough, so the warning errs towards silence.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

from learn.common.folder_files import PROJECT_DIR

SUCCESS = 0.8
"""the least evaluation success of a run that counts as having solved the task"""

REPO = PROJECT_DIR
SUMMARIES = (REPO / "results" / "campaign" / "summary.csv", REPO / "results" / "practical" / "summary.csv")


@dataclass(frozen=True)
class StepsNeeded:
    """The fewest steps a committed run of the cell took to reach `SUCCESS`, and which run it was."""

    steps: int
    column: str  # "steps_to_80_sustained" or "steps_to_80"
    run: str
    summary: Path


def _int_or_none(text: str | None) -> int | None:
    try:
        return int(float(text)) if text not in (None, "") else None
    except ValueError:
        return None


def _steps_of(row: dict) -> tuple[int, str] | None:
    """The row's steps to 80 % success (sustained if recorded) when its evaluation succeeded."""
    try:
        if float(row.get("eval_success") or "nan") < SUCCESS:
            return None
    except ValueError:
        return None
    for column in ("steps_to_80_sustained", "steps_to_80"):
        steps = _int_or_none(row.get(column))
        if steps is not None:
            return steps, column
    return None


def fewest_steps_needed(task: str, hand: str, design: str,
                        summaries: tuple[Path, ...] = SUMMARIES) -> StepsNeeded | None:
    """The smallest steps-to-80 % over the successful committed runs of (task, hand, design) in
    `summaries`; None when there is no such run (or no summary file, as in an installed package)."""
    best: StepsNeeded | None = None
    for summary in summaries:
        if not summary.is_file():
            continue
        with summary.open(newline="", encoding="utf-8") as handle:
            for row in csv.DictReader(handle):
                if (row.get("task"), row.get("hand"), row.get("design")) != (task, hand, design):
                    continue
                found = _steps_of(row)
                if found is not None and (best is None or found[0] < best.steps):
                    best = StepsNeeded(found[0], found[1], row.get("run", "?"), summary)
    return best


def steps_warning(task: str, hand: str, design: str, steps: int,
                  summaries: tuple[Path, ...] = SUMMARIES) -> str | None:
    """One line for `learn train` when `steps` is below what the committed results show the cell
    needs, else None."""
    needed = fewest_steps_needed(task, hand, design, summaries)
    if needed is None or steps >= needed.steps:
        return None
    try:
        where = needed.summary.relative_to(REPO)
    except ValueError:
        where = needed.summary
    return (f"warning: --steps {steps} is below {needed.steps}, the fewest steps a committed "
            f"{task}/{hand}/{design} run took to reach {SUCCESS:.0%} success ({needed.column} of run "
            f"{needed.run} in {where}); this run will most likely not solve the task (training goes on)")
