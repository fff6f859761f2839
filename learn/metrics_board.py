"""TensorBoard event files of a run: `<run>/tb/`, the metrics.csv rows as scalars.

    tensorboard --logdir runs/          # every run folder below, one curve each

Each numeric column of a metrics row (`learn.metrics`) becomes a scalar of the same name
(`charts/success_rate`, `losses/value_loss`, `design/r_major_m`, ...) at the row's `env_steps`, the
curves' x-axis as in curve.png; text columns (`design/action`, `design/shape`) are left out. metrics.csv
stays the record that runs are compared by: the event files repeat it for TensorBoard's viewer and
change nothing in training (no random number, no file training reads).

Written with torch's SummaryWriter when the `tensorboard` package is installed (the `tensorboard`
extra); without it a run writes no tb/ and says nothing, the feature being optional. A resumed run
appends a new event file and purges, in TensorBoard's view, the rows the interrupted run logged after
the checkpoint it resumes from, which the resumed run logs again.
"""

from __future__ import annotations

import logging
import numbers
from pathlib import Path

TB_DIR = "tb"
STEP_COLUMN = "env_steps"  # the x-axis, not a scalar of its own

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
        step = int(row[STEP_COLUMN])
        for name, value in row.items():
            if name != STEP_COLUMN and isinstance(value, numbers.Real) and not isinstance(value, bool):
                self.writer.add_scalar(name, float(value), global_step=step)
        self.writer.flush()  # one flush per iteration: an interrupted run's board ends where metrics.csv does

    def close(self) -> None:
        self.writer.close()


def metrics_board(run_dir: Path, resumed_at_steps: int | None = None):
    """The writer of `<run_dir>/tb/` (or one that writes nothing, without the tensorboard package).

    `resumed_at_steps`: the checkpoint's step count when resuming (later rows of an earlier event file
    are purged); None for a run that starts, whose earlier attempts' rows (a run killed before its
    first checkpoint starts again in its folder) are all purged."""
    try:
        from torch.utils.tensorboard import SummaryWriter
    except ImportError:  # torch says "TensorBoard logging requires TensorBoard ..." when the package is missing
        log.debug("tensorboard is not installed: no event files")
        return _NoBoard()
    purge_step = 0 if resumed_at_steps is None else resumed_at_steps + 1
    return _Board(SummaryWriter(log_dir=str(Path(run_dir) / TB_DIR), purge_step=purge_step))
