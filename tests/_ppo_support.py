"""Helpers for the PPO and run-folder tests: tiny configurations and one shared tiny run."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from learn.ppo import train
from learn.train_config import make_config

TINY = dict(episodes_per_iter=4, minibatch_size=64, update_epochs=2, checkpoint_every=80)


def tiny_config(task="box", hand="panda", design="handle", steps=160, num_envs=1, **overrides):
    return make_config(task, hand, design, steps=steps, num_envs=num_envs, **{**TINY, **overrides})


def deterministic_metrics(run_dir: Path) -> list[dict]:
    """metrics.csv without the wall-clock columns (time/...)."""
    with open(Path(run_dir) / "metrics.csv", newline="") as handle:
        return [{k: v for k, v in row.items() if not k.startswith("time/")} for row in csv.DictReader(handle)]


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    """A finished 160-step box/panda/handle run folder (in-process envs)."""
    run_dir = tmp_path_factory.mktemp("runs") / "box_handle"
    cfg = tiny_config()
    train(cfg, run_dir, processes=False)
    return run_dir, cfg
