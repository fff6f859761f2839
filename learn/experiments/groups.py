"""The finished runs of a results folder grouped over seeds, each group's mean with its standard error.

The runs are read by `learn.runs.records`; success rates are fractions in [0, 1], steps environment steps.
"""

from __future__ import annotations

import dataclasses
import math
from collections import defaultdict
from dataclasses import dataclass

import numpy as np

from learn.runs.records import RunRecord


@dataclass(frozen=True, order=True)
class GroupKey:
    """Runs that differ only in their seed."""

    task: str
    hand: str
    design: str
    method: str
    friction: float
    variant: str  # `RunRecord.setting`, "" for the paper's setting

    @property
    def env(self) -> str:
        return f"{self.task}-{self.hand}"


def key_of(record: RunRecord) -> GroupKey:
    c = record.cell
    return GroupKey(c.task, c.hand, c.design, c.method, c.friction, record.setting)


def group_runs(records) -> dict[GroupKey, list[RunRecord]]:
    groups: dict[GroupKey, list[RunRecord]] = defaultdict(list)
    for record in sorted(records, key=lambda r: r.cell.seed):
        groups[key_of(record)].append(record)
    return dict(sorted(groups.items()))


@dataclass(frozen=True)
class Estimate:
    """A group's mean with its standard error; `se` is None when it cannot be measured (one seed, and
    no within-run error for the quantity). `basis` says what the error is over."""

    mean: float
    se: float | None
    n: int  # seeds
    basis: str
    censored: bool = False  # steps to 80 %: no seed reached it, the mean is only a lower bound

    def text(self, digits: int = 2) -> str:
        if self.se is None:
            return f"{self.mean:.{digits}f}"
        return f"{self.mean:.{digits}f} +- {self.se:.{digits}f}"


def seed_estimate(values, basis: str = "seeds") -> Estimate:
    values = np.asarray(values, dtype=float)
    se = float(values.std(ddof=1) / np.sqrt(values.size)) if values.size > 1 else None
    return Estimate(float(values.mean()), se, int(values.size), basis)


def eval_estimate(members: list[RunRecord]) -> Estimate:
    """Evaluation success over seeds; for one seed, the binomial standard error over its episodes
    (evaluation noise only: a lower bound of the seed-to-seed spread)."""
    if len(members) > 1:
        return seed_estimate([m.eval_success for m in members], f"{len(members)} seeds")
    (run,) = members
    p = run.eval_success
    return Estimate(p, math.sqrt(p * (1.0 - p) / run.eval_episodes), 1, f"1 seed, {run.eval_episodes} episodes")


def steps_estimate(members: list[RunRecord]) -> Estimate:
    """Steps to 80 % training success over seeds; a seed that never reached it counts as its whole
    budget (a lower bound). No standard error for one seed."""
    values = [m.steps_to_80 if m.steps_to_80 is not None else m.trained_steps for m in members]
    reached = sum(m.steps_to_80 is not None for m in members)
    estimate = seed_estimate(values, f"{len(members)} seed{'s' if len(members) > 1 else ''}, {reached} reached 80 %")
    return dataclasses.replace(estimate, censored=reached == 0)
