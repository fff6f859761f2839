"""The finished runs of a results folder, each read into a `RunRecord`.

Read from the run folders themselves (`results/<sweep>/runs/<name>/`: `config.json`, `metrics.csv`,
`eval.json`), not from `summary.csv`: every spec sharing the folder rewrites that file, and a fresh
clone has the run folders' small files but no policies. A run is finished once it has `eval.json`;
one with a config but no evaluation is in progress.

Success rates are fractions in [0, 1]; steps are environment (control) steps.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from learn.common.names import HANDS
from learn.design.print_cost import PrintCostConfig
from learn.design.print_estimate import LATEST_ESTIMATOR, get_estimator
from learn.methods.registry import METHODS
from learn.objects.catalogue import TASKS
from learn.runs.config import DemoStartConfig
from learn.runs.curve_measures import final_mean, steps_to_mark, steps_to_sustained_mark
from learn.runs.folder import CONFIG_FILE, POLICY_FILE, RunError, format_version, last_logged_steps
from learn.runs.metrics import read_metrics
from learn.runs.migrations import migrate
from learn.runs.names import Cell, demo_tag, ppo_tag, price_tag

EVAL_FILE = "eval.json"
RUNS_DIR = "runs"
ENVS = tuple((task, hand) for hand in HANDS for task in TASKS)  # (task, hand), the six environments


class ResultsError(ValueError):
    """A results folder that does not exist or holds no finished run."""


@dataclass(frozen=True)
class RunRecord:
    """One finished run: its place in the grid, its training curve and its evaluation."""

    cell: Cell
    run_dir: Path
    steps: np.ndarray  # (n,) environment steps at the end of each iteration
    success: np.ndarray  # (n,) training success rate of each iteration
    eval_success: float  # deterministic evaluation success rate
    eval_episodes: int
    wall_s: float  # training wall time, nan if not recorded
    # Steps counted before the run's own: for up-cmaes its Control UP run's (its curve starts there, the
    # paper's accounting); 0 for every other method; None when that run is not in the results folder.
    start_steps: int | None = 0

    @property
    def name(self) -> str:
        return self.run_dir.name

    @property
    def variant(self) -> bool:
        """Not the paper's setting: the design step paid for the print (`[cost]`), the gripper has
        hysteresis (`gripper_deadband`), control started from demonstrations (`demo`) or PPO ran with
        settings other than its preset's (`[ppo]`)."""
        return bool(self.setting)

    @property
    def setting(self) -> str:
        """How the run departs from the paper's setting (`Cell.variant`, read from its config, so a
        folder renamed by hand is still told apart); "" for none."""
        return self.cell.variant

    @property
    def own_steps_to_80(self) -> int | None:
        """`steps_to_80` without the steps counted before the run's own (`start_steps`); None if it never
        reached 80 % or those steps are unknown."""
        if self.steps_to_80 is None or self.start_steps is None:
            return None
        return self.steps_to_80 - self.start_steps

    @property
    def final_success(self) -> float:
        return float(self.success[-1])

    @property
    def trained_steps(self) -> int:
        return int(self.steps[-1])

    @property
    def steps_to_80(self) -> int | None:
        """The first iteration's step count at >= 80 % training success, None if never."""
        return steps_to_mark(self.steps, self.success)

    @property
    def steps_to_80_sustained(self) -> int | None:
        """The step count at the end of the first 5 consecutive iterations averaging >= 80 % training
        success, None if never (`learn.runs.curve_measures`)."""
        return steps_to_sustained_mark(self.steps, self.success)

    @property
    def final10_success(self) -> float:
        """Mean training success over the last 10 iterations."""
        return final_mean(self.success)

    @property
    def eval_successes(self) -> int:
        """Successful evaluation episodes (of `eval_episodes`)."""
        return round(self.eval_success * self.eval_episodes)

    @property
    def has_policy(self) -> bool:
        return (self.run_dir / POLICY_FILE).is_file()


@dataclass(frozen=True)
class ResultsFolder:
    runs: tuple[RunRecord, ...]  # finished, sorted by name
    in_progress: tuple[str, ...]  # run folders with a config and no evaluation yet
    unreadable: tuple[tuple[str, str], ...]  # (name, reason)


def load_results(results: Path) -> ResultsFolder:
    """Every run folder of `results/runs/`; ResultsError when the folder is missing or none has finished."""
    runs_dir = Path(results) / RUNS_DIR
    if not Path(results).is_dir():
        raise ResultsError(f"the results folder {results} does not exist")
    folders = sorted(p for p in runs_dir.iterdir() if p.is_dir()) if runs_dir.is_dir() else []
    finished, in_progress, unreadable = [], [], []
    for folder in folders:
        if not (folder / CONFIG_FILE).is_file():
            continue
        if not (folder / EVAL_FILE).is_file():
            in_progress.append(folder.name)
            continue
        try:
            finished.append(read_run(folder))
        except ResultsError as exc:
            unreadable.append((folder.name, str(exc)))
    if not finished:
        raise ResultsError(f"{results} holds no finished run ({RUNS_DIR}/<name>/{EVAL_FILE}): run `learn sweep` first")
    return ResultsFolder(tuple(finished), tuple(in_progress), tuple(unreadable))


def load_all(folders: list[Path]) -> ResultsFolder:
    """The runs of several results folders together (e.g. a campaign and a study kept in a folder of
    its own); each folder must hold a finished run."""
    loaded = [load_results(f) for f in folders]
    return ResultsFolder(tuple(sorted((r for f in loaded for r in f.runs), key=lambda r: (r.name, str(r.run_dir)))),
                         tuple(n for f in loaded for n in f.in_progress),
                         tuple(u for f in loaded for u in f.unreadable))


def read_run(run_dir: Path) -> RunRecord:
    run_dir = Path(run_dir)
    try:
        config = _current_config(run_dir)
        result = json.loads((run_dir / EVAL_FILE).read_text())
        rows = read_metrics(run_dir)
        env = config["env"]
        cell = Cell(env["task"], env["hand"], env["design_space"], config["method"], int(config["seed"]),
                    float(env["friction"]), int(config["total_steps"]), price_tag(PrintCostConfig(**env["cost"])),
                    float(env["gripper_deadband"]), demo_tag(DemoStartConfig(**config["demo"])),
                    ppo_tag(config["preset"], dict(config["ppo"])))
        steps = np.array([float(r["env_steps"]) for r in rows])
        success = np.array([float(r["charts/success_rate"]) for r in rows])
        eval_success, episodes = float(result["success_rate"]), int(result["episodes"])
        wall_s = float(rows[-1].get("time/wall_s") or "nan") if rows else math.nan
        method = METHODS.get(config["method"])
        start = _up_run_steps(run_dir, config["cmaes"]["up_run"]) if method and method.starts_from else 0
    except RunError as exc:
        raise ResultsError(f"{run_dir.name}: {exc}") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, KeyError, TypeError, ValueError) as exc:
        raise ResultsError(f"{run_dir.name}: unreadable run folder ({type(exc).__name__}: {exc})") from None
    if steps.size == 0:
        raise ResultsError(f"{run_dir.name}: metrics.csv has no iterations")
    return RunRecord(cell, run_dir, steps, success, eval_success, episodes, wall_s, start)


def print_estimator(run_dir: Path) -> int:
    """The print-cost estimator (`learn.design.print_estimate.ESTIMATORS`) that the run in `run_dir` priced its
    designs with: its config's (1 in folders from before the setting), or the latest for a folder without
    a config.json (a design.json written on its own). RunError when the config cannot be read."""
    run_dir = Path(run_dir)
    if not (run_dir / CONFIG_FILE).is_file():
        return LATEST_ESTIMATOR
    try:
        version = _current_config(run_dir)["env"]["cost"]["estimator"]
        get_estimator(version)  # ValueError unless one of ESTIMATORS
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, KeyError, TypeError, ValueError) as exc:
        if isinstance(exc, RunError):
            raise
        raise RunError(f"{run_dir / CONFIG_FILE}: no print-cost estimator to read ({type(exc).__name__}: {exc})") \
            from None
    return version


def _current_config(run_dir: Path) -> dict:
    """config.json as today's format has it (`learn.runs.migrations`), as JSON: not loaded into a
    TrainConfig, which would look for a user's object folder that another machine's run names."""
    data = json.loads((run_dir / CONFIG_FILE).read_text())
    if not isinstance(data, dict):
        raise RunError(f"{CONFIG_FILE} is not a run config")
    return migrate(data, format_version(data.pop("format", None), run_dir / CONFIG_FILE))


def _up_run_steps(run_dir: Path, up_run: str) -> int | None:
    """The steps of the Control UP run an up-cmaes run started from, read from that run's folder beside
    this one: the config's path is where the run trained (another machine's absolute path, perhaps), and
    the report must read the same on every clone. None if that folder is not there."""
    return last_logged_steps(run_dir.parent / Path(up_run).name)
