"""One entry point for every training method: PPO (ours, random, control-up) or CMA-ES (cmaes, up-cmaes)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from learn.train_config import TrainConfig


def train_run(cfg: TrainConfig, run_dir: Path, resume: bool = False, progress: bool = False,
              processes: bool = True, on_checkpoint: Callable[[Path], None] | None = None,
              stop: Callable[[], bool] | None = None) -> dict:
    """Train (or resume) `cfg` in `run_dir` with its method's optimiser; returns the last metrics row.
    `on_checkpoint(run_dir)` runs after each checkpoint (an exception from it stops the run there);
    `stop()`, asked after each iteration, stops it with a checkpoint (learn.interrupt.TrainingStopped)."""
    if cfg.method in ("cmaes", "up-cmaes"):
        from learn.cmaes import train_cmaes

        return train_cmaes(cfg, run_dir, resume=resume, progress=progress, processes=processes,
                           on_checkpoint=on_checkpoint, stop=stop)
    from learn.ppo import train

    return train(cfg, run_dir, resume=resume, progress=progress, processes=processes, on_checkpoint=on_checkpoint,
                 stop=stop)
