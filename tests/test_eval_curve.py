"""Evaluation along training: each checkpoint evaluated deterministically, and the clear errors."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest
from _ppo_support import tiny_config, tiny_run  # noqa: F401 (fixture)

from learn.runs import folder as runs
from learn.training.eval_curve import evaluate_checkpoints, steps_to
from learn.training.evaluate import evaluate
from learn.training.ppo import train


def test_each_checkpoint_is_evaluated_and_the_last_one_is_the_final_policy(tmp_path):
    run_dir = tmp_path / "run"
    train(tiny_config(steps=320), run_dir, processes=False)  # two iterations, a checkpoint after each
    seen = []
    result = evaluate_checkpoints(run_dir, episodes=2, processes=False, report=seen.append)
    steps = [s for s, _ in runs.list_checkpoints(run_dir)]
    assert len(steps) >= 2 and [p["env_steps"] for p in result["points"]] == steps and seen == result["points"]
    assert json.loads((run_dir / "eval_curve.json").read_text())["points"] == result["points"]
    assert (run_dir / "eval_curve.png").stat().st_size > 10_000
    # the last checkpoint is taken at the end, with the weights of policy.pt: the same episodes
    final = evaluate(run_dir, episodes=2, processes=False)
    assert result["points"][-1]["mean_return"] == pytest.approx(final["mean_return"])


def test_steps_to_a_success_level():
    points = [{"env_steps": 10, "success_rate": 0.1}, {"env_steps": 20, "success_rate": 0.85},
              {"env_steps": 30, "success_rate": 0.7}]
    assert steps_to(points, 0.8) == 20 and steps_to(points, 0.9) is None


def test_a_run_without_checkpoints_is_a_clear_error(tiny_run, tmp_path):  # noqa: F811
    run_dir = tmp_path / "kept"
    shutil.copytree(tiny_run[0], run_dir)
    for _, path in runs.list_checkpoints(run_dir):
        path.unlink()
    done = subprocess.run([sys.executable, "-m", "learn.cli.main", "eval", "--run", str(run_dir), "--checkpoints",
                           "--episodes", "2"], capture_output=True, text=True)
    assert done.returncode == 1 and "no checkpoints" in done.stderr and "Traceback" not in done.stderr
    assert not (run_dir / "eval_curve.json").exists()


def test_the_progress_bar_counts_each_episode_and_changes_no_result(tiny_run, capsys):  # noqa: F811
    # worker processes send a tick per episode: the bar reaches the episode count, results unchanged
    run_dir, _ = tiny_run
    quiet = evaluate(run_dir, episodes=3, num_envs=2)
    capsys.readouterr()
    shown = evaluate(run_dir, episodes=3, num_envs=2, progress=True)
    captured = capsys.readouterr()
    assert shown["episode_returns"] == quiet["episode_returns"]
    assert "3/3" in captured.err and captured.out == ""
