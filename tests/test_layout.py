"""The architecture the folders show: learn/ in layers, each importing only those below it; fab imports
learn, never the reverse, and not its experiments; the command lines' help without the training stack or
the simulator; no tracker numbers in the tracked files."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


# learn/'s layers from the bottom up: a module may import its own layer's modules and those of the layers
# below, never above (so no import circle can span two layers).
LAYERS = (
    "common",       # helpers: files, seeds, progress, Ctrl-C
    "objects",      # what an object is: the catalogue, object folders, URDF geometry
    "design",       # the part: parameters, design spaces, geometry, mountability, print cost, strength
    "sim",          # PyBullet, the hands, the environment, scripted demonstrations
    "methods",      # what each method is (the registry names its trainers, it does not import them)
    "runs",         # run folders: config, checkpoints, metrics, names, migrations, records
    "training",     # PPO, CMA-ES, rollouts, evaluation
    "gym",          # Gymnasium ids and wrappers
    "object_kit",   # a user's own object folder: new, laid out, checked
    "experiments",  # sweeps, claims, figures, reports
    "cli",          # the `learn` command line
)
FAB_NEVER = ("experiments", "cli")  # fab builds parts from runs; the campaign's analysis is not its business


def _python_files(folder: str) -> list[Path]:
    return sorted(p for p in (REPO / folder).rglob("*.py") if "__pycache__" not in p.parts)


def _imports(path: Path) -> list[tuple[int, str]]:
    """(line, module) of every import in `path`, in function bodies too, but not under `if TYPE_CHECKING:`
    (annotations only: nothing is imported when the code runs)."""
    tree = ast.parse(path.read_text())
    skipped = {id(node) for block in ast.walk(tree)
               if isinstance(block, ast.If) and "TYPE_CHECKING" in ast.unparse(block.test)
               for stmt in block.body for node in ast.walk(stmt)}
    found = []
    for node in ast.walk(tree):
        if id(node) in skipped:
            continue
        if isinstance(node, ast.ImportFrom) and node.module and not node.level:
            base = node.module
            found += [(node.lineno, f"{base}.{a.name}" if base in ("learn", "fab") else base) for a in node.names]
        elif isinstance(node, ast.Import):
            found += [(node.lineno, a.name) for a in node.names]
    return found


def _layer(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if parts[0] == "learn" and len(parts) > 1 and parts[1] in LAYERS else None


def test_every_learn_module_lives_in_a_layer():
    flat = [p.name for p in (REPO / "learn").glob("*.py") if p.name != "__init__.py"]
    folders = sorted(p.name for p in (REPO / "learn").iterdir() if p.is_dir() and p.name != "__pycache__")
    assert flat == [] and folders == sorted(LAYERS)


def test_each_layer_imports_only_the_layers_below_it():
    upward = []
    for path in _python_files("learn"):
        own = path.relative_to(REPO / "learn").parts[0]
        if own not in LAYERS:
            continue  # learn/__init__.py: the package's face
        for line, module in _imports(path):
            theirs = _layer(module)
            if theirs and LAYERS.index(theirs) > LAYERS.index(own):
                upward.append(f"learn/{path.relative_to(REPO / 'learn')}:{line} ({own}) imports {module} ({theirs})")
    assert upward == []


def test_learn_never_imports_fab_and_fab_never_the_experiments():
    offenders = [f"{p.relative_to(REPO)}:{line} {module}" for p in _python_files("learn")
                 for line, module in _imports(p) if module.split(".")[0] == "fab"]
    offenders += [f"{p.relative_to(REPO)}:{line} {module}" for p in _python_files("fab")
                  for line, module in _imports(p) if _layer(module) in FAB_NEVER]
    assert offenders == []


def test_the_layer_check_sees_a_lazy_upward_import(tmp_path):
    """The checks above read function bodies: a module that imports upwards inside a function counts."""
    module = tmp_path / "m.py"
    module.write_text("import typing\nif typing.TYPE_CHECKING:\n    from learn.cli.main import main\n"
                      "def f():\n    from learn.experiments.sweep import run_sweep\n")
    assert _imports(module) == [(1, "typing"), (5, "learn.experiments.sweep")]


def test_run_folders_and_configs_load_without_the_training_code():
    script = ("import sys, learn.runs.folder, learn.runs.config, learn.runs.metrics, learn.design.design_file; "
              "assert 'learn.training.ppo' not in sys.modules, 'learn.training.ppo was imported'")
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
import fab.cli, learn.cli.main

def paths(command, path=()):
    yield path
    for name, sub in getattr(command, "commands", {}).items():
        yield from paths(sub, (*path, name))

for main in (learn.cli.main.main, fab.cli.main):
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
