"""Weights & Biases logging of a run (`TrainConfig.wandb`, `learn train --wandb`): `<run>/wandb/`.

    learn train ... --out runs/box_handle --wandb          # offline: runs/box_handle/wandb/offline-run-*/
    wandb sync runs/box_handle/wandb/offline-run-*         # later, to the W&B server (after `wandb login`)
    WANDB_MODE=online learn train ... --wandb               # straight to the server

The scalars are `learn.runs.metrics_board`'s (metrics.csv's numeric columns, under the same names) at the row's
`env_steps`, W&B's step; the W&B run's config is the run's config.json. The mode is WANDB_MODE when the
environment sets it, else offline, so that a run never needs the network or an account.

One W&B run per run folder: `<run>/wandb/board.json` keeps its id and, as of the segment that last
started, the `env_steps` of the last row it may hold. A resumed run, or one started again in its folder
after a kill before its first checkpoint, continues that W&B run (W&B's resume="allow"; offline, a new
offline-run folder that `wandb sync` appends to the same run) and logs only the rows after that mark:
training is deterministic, so the rows it computes again are the ones W&B has (wall times aside), and
W&B is given none twice.

Changes nothing in training: the id comes from the operating system's entropy (uuid4), not from a random
number generator training draws from, and W&B reads nothing back into the run.
"""

from __future__ import annotations

import logging
import os
import re
import uuid
from pathlib import Path

from learn.common.atomic_files import write_json_atomic
from learn.common.json_files import read_json
from learn.runs.config import ConfigError
from learn.runs.folder import RunError
from learn.runs.metrics import scalar_columns

WANDB_DIR = "wandb"  # W&B's own name for the folder under `dir=`
STATE_FILE = "board.json"
PROJECT = "robot-adaptations"  # unless WANDB_PROJECT says otherwise
ID_RE = re.compile(r"[0-9a-z]{1,64}")

log = logging.getLogger(__name__)


def import_wandb():
    """The wandb module, or ConfigError saying how to install it (before a run folder is written)."""
    try:
        import wandb
    except ImportError:
        raise ConfigError("the run logs to Weights & Biases (--wandb), which needs the wandb package: "
                          "pip install wandb") from None
    return wandb


class WandbBoard:
    """A W&B run that takes metrics rows; `add` and `close` as `learn.runs.metrics_board`'s boards."""

    def __init__(self, run, logged_steps: int):
        self.run, self.logged_steps = run, logged_steps

    def add(self, row: dict) -> None:
        step = int(row["env_steps"])
        if step <= self.logged_steps:  # W&B has this row from before the resume
            return
        self.run.log(scalar_columns(row), step=step)
        self.logged_steps = step

    def close(self) -> None:
        self.run.finish()


def wandb_board(run_dir: Path, config: dict, last_csv_steps: int | None) -> WandbBoard:
    """The W&B run of `run_dir` (started, or continued from `<run_dir>/wandb/board.json`).

    `config`: the run's config.json; `last_csv_steps`: the `env_steps` of metrics.csv's last row before
    training goes on (None without one). Raises ConfigError without the wandb package or when W&B
    refuses to start (online without a login, say)."""
    wandb = import_wandb()
    run_dir = Path(run_dir)
    state = _read_state(run_dir)
    if state is None:
        state = {"id": uuid.uuid4().hex[:12], "logged_steps": -1}
    else:
        # Every row in metrics.csv reached W&B or was about to (the csv is written first): a row W&B
        # lacks is the one of a kill between the two, a gap rather than a repeat.
        state["logged_steps"] = max(state["logged_steps"], -1 if last_csv_steps is None else last_csv_steps)
    (run_dir / WANDB_DIR).mkdir(parents=True, exist_ok=True)
    write_json_atomic(run_dir / WANDB_DIR / STATE_FILE, state)
    try:
        run = wandb.init(dir=str(run_dir), id=state["id"], resume="allow", name=run_dir.name,
                         project=os.environ.get("WANDB_PROJECT") or PROJECT, config=config,
                         mode=os.environ.get("WANDB_MODE") or "offline",
                         # metrics only: the terminal's output (the progress bar) stays the user's
                         settings=wandb.Settings(console="off", quiet=True))
    except wandb.errors.Error as exc:
        raise ConfigError(f"Weights & Biases did not start the run: {exc}") from None
    log.debug("W&B run %s in %s, rows after %d steps", state["id"], run_dir / WANDB_DIR, state["logged_steps"])
    return WandbBoard(run, state["logged_steps"])


def _read_state(run_dir: Path) -> dict | None:
    """`board.json` of `run_dir`, checked (a run folder may come from elsewhere), or None without one."""
    path = run_dir / WANDB_DIR / STATE_FILE
    if not path.is_file():
        return None
    state = read_json(path, RunError)
    steps = state.get("logged_steps") if isinstance(state, dict) else None
    if (not isinstance(state, dict) or not isinstance(state.get("id"), str) or not ID_RE.fullmatch(state["id"])
            or isinstance(steps, bool) or not isinstance(steps, int)):
        raise RunError(f"{path} is not a W&B board state ({{\"id\": lowercase letters and digits, "
                       f"\"logged_steps\": a whole number}})")
    return {"id": state["id"], "logged_steps": steps}
