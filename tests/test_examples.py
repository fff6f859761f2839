"""The examples run as their docstrings say (each in a subprocess, as a user runs it)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


def test_sb3_ppo_trains_on_a_fixed_design_and_saves_its_model(tmp_path):
    pytest.importorskip("stable_baselines3")
    model = tmp_path / "model.zip"
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    done = subprocess.run([sys.executable, "examples/sb3_ppo.py", "--steps", "200", "--out", str(model)], cwd=REPO,
                          env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "RobotAdaptations/Box-Panda-v0 (primitive): 256 steps, deterministic success" in done.stdout
    assert model.is_file() and model.stat().st_size > 0
    bad = subprocess.run([sys.executable, "examples/sb3_ppo.py", "--design", "[1, 2]"], cwd=REPO, env=env,
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode == 1 and "Error: design must have 3 values" in bad.stderr and "Traceback" not in bad.stderr
