"""The architecture the folders show: fab imports learn, never the reverse; no import circles; the command
lines' help without the training stack or the simulator."""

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


# Runs every command's --help in one process, then names the heavy libraries that were imported.
HELP_IMPORTS = """
import contextlib, io, sys
import fab.cli, learn.cli

def paths(command, path=()):
    yield path
    for name, sub in getattr(command, "commands", {}).items():
        yield from paths(sub, (*path, name))

for main in (learn.cli.main, fab.cli.main):
    for path in paths(main):
        with contextlib.redirect_stdout(io.StringIO()):
            main([*path, "--help"], standalone_mode=False)
print(" ".join(name for name in ("torch", "pybullet") if name in sys.modules))
"""


def test_the_command_lines_and_every_help_import_neither_torch_nor_pybullet():
    """`learn --help`, `fab export --help` and the like start in well under a second: the commands import
    the training stack and the simulator in their bodies (benchmarks/cli_start.py times them)."""
    done = subprocess.run([sys.executable, "-c", HELP_IMPORTS], cwd=REPO, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip() == "", f"imported by the help: {done.stdout.strip()}"
    assert done.stderr == ""  # pybullet's build banner among others
