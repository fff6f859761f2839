"""Helpers for the PPO and run-folder tests: tiny configurations and one shared tiny run."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from learn.design.print_cost import PAPER
from learn.runs.config import make_config
from learn.training.ppo import train

TINY = dict(episodes_per_iter=4, minibatch_size=64, update_epochs=2, checkpoint_every=80)
TINY_SWEEP_SPEC = """
name = "tiny"
objective = "paper"
tasks = ["box"]
designs = ["handle"]
methods = ["ours", "random"]
seeds = [0]
steps = 160
eval_episodes = 2
[ppo]
""" + "\n".join(f"{k} = {v}" for k, v in TINY.items()) + "\n"
"""Two tiny runs (box-panda handle, ours and random, seed 0) for the sweep tests."""


def tiny_config(task="box", hand="panda", design="handle", steps=160, num_envs=1, cost=PAPER, **overrides):
    """A tiny run of the paper's free design step (the default objective's tests say so)."""
    return make_config(task, hand, design, steps=steps, num_envs=num_envs, cost=cost, **{**TINY, **overrides})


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
