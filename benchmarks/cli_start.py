"""How long `learn` and `fab` take to print their help, and which heavy libraries that imports.

Each command runs as `python -m learn.cli.main ... --help` (or `fab.cli`) in a fresh subprocess whose working
directory is the tree measured, so that tree's code is timed, not an installed copy. The figure is the
median wall time of `--runs` runs, after one untimed run per tree that compiles its .pyc files. Another
subprocess per command then lists which of torch, pybullet, trimesh, manifold3d and scipy its help
imported, and whether it printed anything on stderr (pybullet's build banner would). Target: under 1 s
for each command on an idle machine, neither torch nor pybullet imported, nothing on stderr.

    python benchmarks/cli_start.py [--runs 5]
    python benchmarks/cli_start.py --baseline ../wt-base    # a checkout of the old commit, alternating
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from machine import describe  # benchmarks/machine.py (the script folder is on sys.path)

REPO = Path(__file__).resolve().parent.parent
COMMANDS = (
    ("learn.cli.main",), ("learn.cli.main", "train"), ("learn.cli.main", "eval"), ("learn.cli.main", "sweep"), ("learn.cli.main", "render"),
    ("learn.cli.main", "demo"), ("learn.cli.main", "report"), ("learn.cli.main", "object", "init"),
    ("fab.cli",), ("fab.cli", "export"), ("fab.cli", "verify"), ("fab.cli", "check"), ("fab.cli", "slice"),
    ("fab.cli", "printouts"),
)
HEAVY = ("torch", "pybullet", "trimesh", "manifold3d", "scipy")
# Runs the command's help in-process, then prints the heavy modules it imported: the `--help` exits
# through SystemExit, which is caught so the report still comes out.
PROBE = """
import json, sys, importlib
module, args, heavy = sys.argv[1], sys.argv[2:], {heavy!r}
try:
    importlib.import_module(module).main(args + ["--help"], prog_name=module.split(".")[0])
except SystemExit:
    pass
print(json.dumps([name for name in heavy if name in sys.modules]), file=sys.__stderr__)
"""


def label(command: tuple[str, ...]) -> str:
    return " ".join((command[0].split(".")[0], *command[1:], "--help"))


def run_env(tree: Path) -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(tree)}


def time_once(tree: Path, command: tuple[str, ...]) -> float:
    """Wall seconds of one `python -m <module> <args> --help` in `tree`."""
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", *command, "--help"], cwd=tree, env=run_env(tree), check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def probe(tree: Path, command: tuple[str, ...]) -> tuple[list[str], bool]:
    """(heavy modules the help imported, whether it wrote anything else on stderr)."""
    done = subprocess.run([sys.executable, "-c", PROBE.format(heavy=HEAVY), *command], cwd=tree, env=run_env(tree),
                          check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    *other, last = done.stderr.strip().splitlines()
    return json.loads(last), bool(other)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5, help="timed runs per command (the median is shown)")
    parser.add_argument("--baseline", type=Path, default=None, help="another checkout, timed alternately")
    args = parser.parse_args()
    trees = {"this": REPO} if args.baseline is None else {"baseline": args.baseline.resolve(), "this": REPO}
    print(describe())
    for tree in trees.values():
        time_once(tree, COMMANDS[0])  # compile the tree's .pyc files before anything is timed
    times = {(name, c): [] for name in trees for c in COMMANDS}
    for _ in range(args.runs):  # round by round, so that every tree and command sees the same load
        for command in COMMANDS:
            for name, tree in trees.items():
                times[name, command].append(time_once(tree, command))
    header = "".join(f"{name + ' s':>12}" for name in trees)
    print(f"{'command':<28}{header}  heavy imports, stderr ({'this' if args.baseline is None else 'each'} tree)")
    for command in COMMANDS:
        medians = "".join(f"{statistics.median(times[name, command]):>12.2f}" for name in trees)
        notes = []
        for tree in trees.values():
            heavy, stderr = probe(tree, command)
            notes.append(f"{', '.join(heavy) or 'none'}{'; stderr output' if stderr else ''}")
        print(f"{label(command):<28}{medians}  {' | '.join(notes)}")


if __name__ == "__main__":
    main()
