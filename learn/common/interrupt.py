"""Stopping a training run on request (Ctrl-C) at the end of an iteration, with a checkpoint.

A run stopped in the middle of an iteration has weights half updated and counters not: nothing to
checkpoint. So the first Ctrl-C only asks: `StopRequest.requested` turns true, the training loop
(`learn.training.ppo.train`, `learn.training.cmaes.train_cmaes`, their `stop` argument) ends the iteration it is in,
writes a checkpoint and raises `TrainingStopped`; `learn train --resume` goes on from there. A second
Ctrl-C raises KeyboardInterrupt at once, as Python does by default (the iteration is lost; the last
scheduled checkpoint is where a resume starts). The rollout workers ignore SIGINT
(`learn.training.rollouts`), so the iteration a terminal's Ctrl-C lands in can still finish.
"""

from __future__ import annotations

import signal
from collections.abc import Callable
from pathlib import Path


class TrainingStopped(Exception):
    """Training stopped on request after writing the checkpoint at `steps` environment steps."""

    def __init__(self, run_dir: Path, steps: int, checkpoint: Path):
        super().__init__(f"{run_dir}: stopped at {steps} steps, checkpoint {checkpoint.name}")
        self.run_dir, self.steps, self.checkpoint = Path(run_dir), steps, Path(checkpoint)


class StopRequest:
    """A SIGINT handler for the duration of a `with` block: the first SIGINT sets `requested` (and
    calls `on_request`, e.g. to say so), a later one raises KeyboardInterrupt."""

    def __init__(self, on_request: Callable[[], None] | None = None):
        self.on_request = on_request
        self._requested = False
        self._previous = None

    def requested(self) -> bool:
        return self._requested

    def _handle(self, signum, frame) -> None:
        self._requested = True
        signal.signal(signal.SIGINT, signal.default_int_handler)  # the next Ctrl-C stops at once
        if self.on_request is not None:
            self.on_request()

    def __enter__(self) -> StopRequest:
        self._previous = signal.signal(signal.SIGINT, self._handle)
        return self

    def __exit__(self, *exc) -> None:
        signal.signal(signal.SIGINT, self._previous)
