"""One cell of a sweep: trained (or resumed, or skipped), evaluated, and made into its summary row.

A cell whose final policy exists is skipped (and evaluated if it has no `eval.json`); one with
checkpoints is resumed; others start. A cell that another process is training (`learn.runs.lock`,
runs/.locks/) is passed over.
"""

from __future__ import annotations

import json
from pathlib import Path

from learn.experiments.sweep_spec import SweepSpec
from learn.experiments.sweep_summary import summary_row
from learn.experiments.up_policy_rebuild import restore_up_policy
from learn.methods.registry import METHODS
from learn.runs import folder as runs
from learn.runs.config import CmaesConfig, ConfigError, TrainConfig, make_config, same_run
from learn.runs.lock import RunBusyError, hold_run
from learn.runs.names import Cell, SweepError, up_cell


def run_cell(cell: Cell, run_dir: Path, spec: SweepSpec) -> dict:
    """Train (or resume, or skip) one cell, evaluate it, and return its summary row; a cell that another
    process is training (or whose Control UP run it is training) is passed over, as {"run", "busy"}."""
    try:
        with hold_run(run_dir):
            return _run_cell(cell, run_dir, spec)
    except RunBusyError as exc:
        return {"run": cell.name, "busy": str(exc)}


def cell_config(cell: Cell, run_dir: Path, spec: SweepSpec) -> TrainConfig:
    """The cell's training config as the spec sets it (its `num_envs`, the environment worker processes
    the run starts, is make_config's default); an up-cmaes cell's names the same cell's Control UP run,
    beside `run_dir` (earlier in the grid's order)."""
    up_run = str(run_dir.parent / up_cell(cell).name) if METHODS[cell.method].starts_from else ""
    try:
        return make_config(cell.task, cell.hand, cell.design, method=cell.method, seed=cell.seed, steps=cell.steps,
                           preset=spec.preset, friction=cell.friction, cmaes=CmaesConfig(up_run=up_run),
                           cost=spec.cost_config, gripper_deadband=cell.gripper_deadband,
                           demo=spec.demo_config, **spec.ppo)
    except ConfigError as exc:
        raise SweepError(f"the spec's [ppo] table: {exc}") from None


def _run_cell(cell: Cell, run_dir: Path, spec: SweepSpec) -> dict:
    from learn.methods.registry import train_run
    from learn.training.evaluate import evaluate

    cfg = cell_config(cell, run_dir, spec)
    up_run = cfg.cmaes.up_run
    eval_path = run_dir / "eval.json"
    # A finished run kept without its policy and checkpoints is done as well: training it again would
    # overwrite its results.
    if not runs.is_finished(run_dir, cfg):
        if up_run:
            with hold_run(Path(up_run)):  # not while another sweep trains it
                restore_up_policy(Path(up_run))
        train_run(cfg, run_dir, resume=run_dir.is_dir() and bool(runs.list_checkpoints(run_dir)))
    elif not same_run(runs.load_config(run_dir), cfg):
        raise SweepError(f"{run_dir} holds another run than the spec's {cell.name}: move it away")
    result = json.loads(eval_path.read_text()) if eval_path.is_file() else None
    if result is None or result.get("episodes") != spec.eval_episodes:
        if not (run_dir / runs.POLICY_FILE).is_file():
            raise SweepError(f"{run_dir} is finished but its policy is not kept: it cannot be evaluated "
                             f"over the spec's {spec.eval_episodes} episodes")
        result = evaluate(run_dir, spec.eval_episodes)
    return summary_row(cell, run_dir, result)
