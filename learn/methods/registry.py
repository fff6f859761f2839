"""The training methods: one `Method` each in `METHODS`, keyed by the name config.json stores.

Everything that differs between methods is an attribute here (what the design is, which optimiser
trains, what a run builds on, how figures draw it), so no other module compares method names; a new
method is one entry in `METHODS` (and its trainer, if it needs one of its own). `train_run` trains a
config with its method's trainer. This module imports neither torch nor the simulator: the trainers
import theirs when they run, so configs and `--help` load without them.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from learn.runs.config import TrainConfig

Trainer = Callable[..., dict]
"""trainer(cfg, run_dir, resume, progress, processes, on_checkpoint, stop) -> the last metrics row"""

PPO = "learn.training.ppo:train"
"""PPO over the control (and the design, for a method that learns it)"""
CMAES = "learn.training.cmaes:train_cmaes"
"""CMA-ES over the design (and an open-loop control, for an open-loop method)"""


def load_trainer(path: str) -> Trainer:
    """The trainer a `Method.trainer` path ("module:function") names, imported when a run trains: the
    registry sits below the trainers (they read it), so it names them instead of importing them."""
    module, _, function = path.partition(":")
    return getattr(importlib.import_module(module), function)


@dataclass(frozen=True)
class Method:
    """One training method. The flags describe the design the control is trained with: learned
    (`learns_design`), drawn once from the seed (`random_design`), drawn anew every episode
    (`universal`), or, for none of them, whatever the trainer sets (CMA-ES's candidates)."""

    name: str
    """the method's name in config.json, run folder names, sweep specs and `learn train --method`"""
    summary: str
    """what it does, in a few words, for `learn train --help`"""
    label: str
    """its name in figure legends and titles"""
    trainer: str
    """the function that trains (or resumes) a run folder, as "module:function" (`load_trainer`)"""
    learns_design: bool = False
    """a design Gaussian learned jointly with the control (PPO); the design the run reports is its mean"""
    random_design: bool = False
    """one design drawn at random from the seed (`TrainConfig.random_draw`), fixed for the whole run"""
    universal: bool = False
    """a new uniform design every episode, in training and evaluation: a control policy universal over
    the design space, with no design of its own to print"""
    open_loop: bool = False
    """the control is an action sequence searched with the design (no policy network)"""
    searches: bool = False
    """trained by a search (CMA-ES): its checkpoints hold a search state, not a policy"""
    demo_start: bool = False
    """may start from a demonstration-seeded control actor (`learn.training.demo_start`)"""
    starts_from: str = ""
    """the method of the run of the same cell this one builds on ("": none): its control policy is taken
    (`CmaesConfig.up_run`), its steps are counted first, and a sweep trains it first"""
    colour: str = ""
    """one matplotlib colour in every figure whatever the design space ("": its space's colour)"""
    lighten: float = 0.0
    """how far its space's colour is moved towards white, to tell it from another method's in that space"""
    line_style: str = "-"
    """its curves' matplotlib line style in the success figures"""
    legend_rank: int = 100
    """its place in figure legends (2 is "no adaptation", after the methods drawn in their space's colour)"""


METHODS: dict[str, Method] = {m.name: m for m in (
    Method("ours", "learn the design", "ours", PPO, learns_design=True, demo_start=True, legend_rank=0),
    Method("random", "one uniform design, fixed", "random design", PPO, random_design=True, demo_start=True,
           lighten=0.45, line_style="--", legend_rank=1),
    Method("control-up", "a universal control policy over uniform designs, one per episode", "Control UP", PPO,
           universal=True, colour="tab:brown", legend_rank=4),
    Method("cmaes", "CMA-ES over the design and an open-loop action sequence", "CMA-ES", CMAES, open_loop=True,
           searches=True, colour="tab:purple", legend_rank=3),
    Method("up-cmaes", "CMA-ES over the design for the Control UP policy of --up-run", "Control UP + CMA-ES",
           CMAES, searches=True, starts_from="control-up", colour="tab:pink", legend_rank=5),
)}

WITHOUT_ADAPTATION = "ours"
"""the method a run without an adaptation (design space "none") is stored under: with no design to
learn, draw or search, a sweep runs one such run per environment and seed, whatever its methods"""


def train_run(cfg: TrainConfig, run_dir: Path, resume: bool = False, progress: bool = False,
              processes: bool = True, on_checkpoint: Callable[[Path], None] | None = None,
              stop: Callable[[], bool] | None = None) -> dict:
    """Train (or resume) `cfg` in `run_dir` with its method's trainer; returns the last metrics row.
    `on_checkpoint(run_dir)` runs after each checkpoint (an exception from it stops the run there);
    `stop()`, asked after each iteration, stops it with a checkpoint (learn.common.interrupt.TrainingStopped)."""
    cfg.validate()  # an unknown method is a ConfigError, not a KeyError
    trainer = load_trainer(METHODS[cfg.method].trainer)
    return trainer(cfg, run_dir, resume=resume, progress=progress, processes=processes, on_checkpoint=on_checkpoint,
                   stop=stop)
