"""Where a spec's grid stands in a results folder (`learn sweep --list`): each cell's state, the steps
left and an estimate of the training time they need, priced at the median pace of the done runs."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from learn.experiments.sweep_spec import SweepSpec
from learn.experiments.up_policy_rebuild import rebuild_steps
from learn.methods.registry import METHODS
from learn.runs import folder as runs
from learn.runs.metrics import read_metrics
from learn.runs.names import Cell, up_cell


@dataclass(frozen=True)
class CellState:
    cell: Cell
    state: str  # "done", "started" or "to do"
    resumable_steps: int  # steps of its own budget trained at its latest checkpoint (0 unless started)
    wall_s: float | None  # training wall time of a done run (its metrics.csv), None otherwise
    rebuild_steps: int = 0  # up-cmaes: steps of its Control UP run to train again first (policy not kept)

    @property
    def steps_left(self) -> int:
        if self.state == "done":
            return 0
        return max(self.cell.steps - self.resumable_steps, 0) + self.rebuild_steps


@dataclass(frozen=True)
class GridProgress:
    """Where a spec's grid stands in a results folder, and how much training it still needs."""

    cells: tuple[CellState, ...]

    def count(self, state: str) -> int:
        return sum(c.state == state for c in self.cells)

    @property
    def steps_left(self) -> int:
        return sum(c.steps_left for c in self.cells)

    @property
    def seconds_per_step(self) -> float | None:
        """The median over the done runs with a recorded wall time (under whatever load they ran)."""
        rates = sorted(c.wall_s / c.cell.steps for c in self.cells if c.state == "done" and c.wall_s)
        return rates[len(rates) // 2] if rates else None

    def summary(self) -> str:
        text = (f"{len(self.cells)} runs: {self.count('done')} done, {self.count('started')} started, "
                f"{self.count('to do')} to do; {self.steps_left / 1e6:.2f}M environment steps left")
        rate = self.seconds_per_step
        if self.steps_left and rate:
            text += (f"; about {self.steps_left * rate / 3600:.1f} h of training at {rate * 1000:.1f} s per 1k steps "
                     f"(the median of its done runs, at the load they ran under)")
        return text


def grid_progress(spec: SweepSpec, out: Path) -> GridProgress:
    states = []
    for cell in spec.cells():
        run_dir = out / "runs" / cell.name
        if runs.folder_is_finished(run_dir):
            states.append(CellState(cell, "done", cell.steps, _wall_s(run_dir)))
        elif run_dir.is_dir():
            states.append(CellState(cell, "started", _trained_steps(cell, run_dir), None, rebuild_steps(cell, out)))
        else:
            states.append(CellState(cell, "to do", 0, None, rebuild_steps(cell, out)))
    return GridProgress(tuple(states))


def _trained_steps(cell: Cell, run_dir: Path) -> int:
    """Steps of the run's own budget at its latest checkpoint: an up-cmaes run's step count starts at
    its Control UP run's (read from the sibling folder, not the config's path: a sweep run with a
    relative --out stored one relative to where it ran)."""
    checkpoints = runs.list_checkpoints(run_dir)
    if not checkpoints:
        return 0
    start = 0
    if METHODS[cell.method].starts_from:
        start = runs.last_logged_steps(run_dir.parent / up_cell(cell).name) or 0
    return max(checkpoints[-1][0] - start, 0)



def _wall_s(run_dir: Path) -> float | None:
    try:
        rows = read_metrics(run_dir)
        return float(rows[-1]["time/wall_s"]) if rows else None
    except (OSError, KeyError, ValueError):
        return None

