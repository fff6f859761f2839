"""The architecture the folders show: fab imports learn, never the reverse; no import circles."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def test_learn_never_imports_fab():
    pattern = re.compile(r"^\s*(from|import)\s+fab\b", re.M)
    offenders = [p.name for p in (REPO / "learn").glob("*.py") if pattern.search(p.read_text())]
    assert offenders == []


def test_run_folders_and_configs_load_without_the_training_code():
    script = ("import sys, learn.runs, learn.train_config, learn.metrics, learn.design_file; "
              "assert 'learn.ppo' not in sys.modules, 'learn.ppo was imported'")
    done = subprocess.run([sys.executable, "-c", script], cwd=REPO, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-2000:]
