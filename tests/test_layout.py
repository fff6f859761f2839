"""The architecture the folders show: fab imports learn, never the reverse; no import circles; the command
lines' help without the training stack or the simulator; no tracker numbers in the tracked files."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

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


# The word "issue" and a number (with a space, "#", "_" or "-" between, or none): a tracker's number,
# which a reader of the code, the specs or the results cannot follow. The changelog is history and keeps
# its mentions.
ISSUE_NUMBER = re.compile(r"(?<![a-z])issues?[\s_#-]*\d+", re.IGNORECASE)


def test_no_issue_numbers_outside_the_changelog():
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=REPO, capture_output=True)
    if listed.returncode != 0:
        pytest.skip("not a git checkout: no list of tracked files")
    offenders = []
    for name in filter(None, listed.stdout.decode().split("\0")):
        if name == "CHANGELOG.md":
            continue
        if ISSUE_NUMBER.search(name):
            offenders.append(name)
        offenders += [f"{name}:{line}" for line in _issue_number_lines(REPO / name)]
    assert offenders == [], "name the work instead of its issue number"


def _issue_number_lines(path: Path) -> list[int]:
    """The numbers of the lines of a text file that carry an issue number (none for a binary file)."""
    try:
        data = path.read_bytes()
    except OSError:  # listed by git but deleted in the work tree
        return []
    if b"\0" in data[:8192]:
        return []
    text = data.decode("utf-8", errors="replace")
    if not ISSUE_NUMBER.search(text):
        return []
    return [n for n, line in enumerate(text.splitlines(), 1) if ISSUE_NUMBER.search(line)]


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
