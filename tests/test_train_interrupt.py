"""`learn train` in a subprocess, as a user runs it: Ctrl-C writes a checkpoint and names the resume
command (exit 130), the resumed run is the run never stopped; a step budget that is no whole number of
iterations is announced and counted by the progress bar."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

from _ppo_support import deterministic_metrics

REPO = Path(__file__).resolve().parent.parent
# Default preset: 16 episodes of up to 40 steps per iteration (640 steps). 1500 steps are three
# iterations (1920 steps, none of a random box policy's episodes ends early); no scheduled checkpoint
# but the last, so the one Ctrl-C writes is the only other.
TRAIN = ("train", "--task", "box", "--design", "handle", "--no-print-budget", "--steps", "1500", "--num-envs", "1",
         "--checkpoint-every", "100000")


def learn(*args, cwd) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    return subprocess.run([sys.executable, "-m", "learn.cli.main", *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=600)


def rows(run_dir: Path) -> int:
    path = run_dir / "metrics.csv"
    return max(len(path.read_text().splitlines()) - 1, 0) if path.is_file() else 0


def test_ctrl_c_checkpoints_names_the_resume_command_and_the_resumed_run_is_the_whole_run(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    proc = subprocess.Popen([sys.executable, "-m", "learn.cli.main", *TRAIN, "--out", "stopped"], cwd=tmp_path, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 300
    while rows(tmp_path / "stopped") < 1 and proc.poll() is None and time.time() < deadline:
        time.sleep(0.2)
    assert proc.poll() is None, proc.communicate()[1][-2000:]
    proc.send_signal(signal.SIGINT)  # usually during the second iteration: it finishes, then the checkpoint
    out, err = proc.communicate(timeout=300)
    assert proc.returncode == 130, err[-2000:]
    # On a loaded machine the signal can land between the first iteration's metrics row and its stop
    # check: the run then stops at 640 steps, as correctly. Either way the checkpoint is where it says.
    at = re.search(r"stopped at (\d+) steps with a checkpoint", err)
    assert at and int(at[1]) in (640, 1280) and "continue with: learn train --resume stopped" in err, err[-2000:]
    assert "Traceback" not in err
    stopped = tmp_path / "stopped"
    assert (stopped / f"ckpt_{int(at[1]):09d}.pt").is_file() and not (stopped / "policy.pt").exists()

    resumed = learn("train", "--resume", "stopped", cwd=tmp_path)
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    assert "stopped: 1920 steps" in resumed.stdout and (stopped / "policy.pt").is_file()

    whole = learn(*TRAIN, "--out", "whole", cwd=tmp_path)
    assert whole.returncode == 0, whole.stderr[-2000:]
    assert ("stops at the first to end at or past 1500 steps: at 1920 steps" in whole.stderr
            and "1920/1920" in whole.stderr)  # said up front, and the bar's total
    assert deterministic_metrics(stopped) == deterministic_metrics(tmp_path / "whole")
