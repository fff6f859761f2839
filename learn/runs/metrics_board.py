"""TensorBoard event files of a run: `<run>/tb/`, the metrics.csv rows as scalars.

    tensorboard --logdir runs/          # every run folder below, one curve each

Each numeric column of a metrics row (`learn.runs.metrics`) becomes a scalar of the same name
(`charts/success_rate`, `losses/value_loss`, `design/r_major_m`, ...) at the row's `env_steps`, the
curves' x-axis as in curve.png; text columns (`design/action`, `design/shape`) are left out. metrics.csv
stays the record that runs are compared by: the event files repeat it for TensorBoard's viewer and
change nothing in training (no random number, no file training reads).

Written with torch's SummaryWriter when the `tensorboard` package is installed (the `tensorboard`
extra); without it a run writes no tb/ and says nothing, the feature being optional. A resumed run
appends a new event file and purges, in TensorBoard's view, the rows the interrupted run logged after
the checkpoint it resumes from, which the resumed run logs again.

A run whose config says `wandb` (`learn train --wandb`) logs the same scalars to Weights & Biases too
(`learn.runs.wandb_board`); `metrics_board` returns one board that writes to both.
"""

from __future__ import annotations

import logging
from contextlib import ExitStack
from pathlib import Path

from learn.runs.config import TrainConfig
from learn.runs.folder import last_logged_steps, to_jsonable
from learn.runs.metrics import scalar_columns
from learn.runs.wandb_board import import_wandb, wandb_board

TB_DIR = "tb"

log = logging.getLogger(__name__)


class _NoBoard:
    def add(self, row: dict) -> None:
        return None

    def close(self) -> None:
        return None


class _Board(_NoBoard):
    def __init__(self, writer):
        self.writer = writer

    def add(self, row: dict) -> None:
        step = int(row["env_steps"])
        for name, value in scalar_columns(row).items():
            self.writer.add_scalar(name, value, global_step=step)
        self.writer.flush()  # one flush per iteration: an interrupted run's board ends where metrics.csv does

    def close(self) -> None:
        self.writer.close()


class _Boards(_NoBoard):
    def __init__(self, boards: list):
        self.boards = boards

    def add(self, row: dict) -> None:
        for board in self.boards:
            board.add(row)

    def close(self) -> None:
        with ExitStack() as stack:  # every board closes, even after another one's error
            for board in self.boards:
                stack.callback(board.close)


def check_boards(cfg: TrainConfig) -> None:
    """ConfigError when `cfg` asks for a board whose package is missing: training calls it before it
    writes the run folder (TensorBoard is optional, W&B asked for)."""
    if cfg.wandb:
        import_wandb()


def metrics_board(run_dir: Path, cfg: TrainConfig, resumed_at_steps: int | None = None):
    """The board a run adds its metrics rows to: TensorBoard's `<run_dir>/tb/` and, with `cfg.wandb`,
    the folder's W&B run (`learn.runs.wandb_board`; ConfigError when W&B does not start).

    `resumed_at_steps`: the checkpoint's step count when resuming (later rows of an earlier event file
    are purged); None for a run that starts, whose earlier attempts' rows (a run killed before its
    first checkpoint starts again in its folder) are all purged."""
    boards = []
    if cfg.wandb:  # first: it may refuse to start, and then no event file is left open
        boards.append(wandb_board(run_dir, to_jsonable(cfg), last_logged_steps(run_dir)))
    return _Boards([*boards, tensorboard_board(run_dir, resumed_at_steps)])


def tensorboard_board(run_dir: Path, resumed_at_steps: int | None):
    """The writer of `<run_dir>/tb/` (or one that writes nothing, without the tensorboard package)."""
    try:
        from torch.utils.tensorboard import SummaryWriter
    except ImportError:  # torch says "TensorBoard logging requires TensorBoard ..." when the package is missing
        log.debug("tensorboard is not installed: no event files")
        return _NoBoard()
    purge_step = 0 if resumed_at_steps is None else resumed_at_steps + 1
    return _Board(SummaryWriter(log_dir=str(Path(run_dir) / TB_DIR), purge_step=purge_step))
