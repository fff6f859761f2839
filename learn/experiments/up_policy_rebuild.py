"""A Control UP run kept without its policy, given it back for the up-cmaes run that starts from it.

results/ keeps a Control UP run's policy (up-cmaes starts from it); one kept without it is trained
again under `runs/.rebuilt/<run>/` and its policy taken only if the curve is reproduced bit for bit.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

from learn.methods.registry import METHODS
from learn.runs import folder as runs
from learn.runs.metrics import compare_metrics
from learn.runs.names import Cell, SweepError, up_cell

REBUILT_DIR = ".rebuilt"  # runs/.rebuilt/<run>: a Control UP run trained again for its policy


def restore_up_policy(up_dir: Path) -> None:
    """Give a finished Control UP run kept without its policy (results/ from before Control UP
    policies were kept, or a machine lost with its ignored files) that policy back, for the up-cmaes run
    that starts from it: the run is trained again from its config.json under runs/.rebuilt/ (training
    is deterministic) and its policy moved in only if the curve matches the kept one bit for bit. The
    curve so far is compared at every checkpoint, so a retraining that parts from it stops there."""
    from learn.methods.registry import train_run

    if (up_dir / runs.POLICY_FILE).is_file() or not runs.folder_is_finished(up_dir):
        return  # up-cmaes's own check names a missing or unfinished Control UP run
    cfg = runs.load_config(up_dir)
    rebuilt = up_dir.parent / REBUILT_DIR / up_dir.name

    def check_curve(run_dir: Path, whole: bool = False) -> None:
        """Raise unless `run_dir`'s curve so far (or, `whole`, all of it) is the kept one."""
        match = compare_metrics(run_dir, up_dir)
        if match.identical or (match.first_difference is None and not whole):
            return
        where = (f"iteration {match.first_difference + 1}, {match.column}" if match.first_difference is not None
                 else f"{match.rows} iterations against {match.reference_rows}")
        raise SweepError(f"{up_dir} has no policy, and training it again in {rebuilt} did not reproduce its curve "
                         f"({where}): compare the two, then move one of them away")

    if not runs.is_finished(rebuilt, cfg):
        resume = rebuilt.is_dir() and bool(runs.list_checkpoints(rebuilt))
        if resume:
            check_curve(rebuilt)
        print(f"{up_dir.name}: its policy is not kept; training it again for its up-cmaes run", flush=True)
        train_run(cfg, rebuilt, resume=resume, on_checkpoint=check_curve)
    check_curve(rebuilt, whole=True)
    os.replace(rebuilt / runs.POLICY_FILE, up_dir / runs.POLICY_FILE)
    shutil.rmtree(rebuilt)


def rebuild_steps(cell: Cell, out: Path) -> int:
    """An up-cmaes cell's Control UP run finished but kept without its policy is trained again before
    the cell starts (`restore_up_policy`): those steps, less a retraining's latest checkpoint."""
    if not METHODS[cell.method].starts_from:
        return 0
    up = up_cell(cell)
    up_dir = out / "runs" / up.name
    if not runs.folder_is_finished(up_dir) or (up_dir / runs.POLICY_FILE).is_file():
        return 0
    rebuilt = up_dir.parent / REBUILT_DIR / up_dir.name
    checkpoints = runs.list_checkpoints(rebuilt) if rebuilt.is_dir() else []
    return max(up.steps - (checkpoints[-1][0] if checkpoints else 0), 0)
