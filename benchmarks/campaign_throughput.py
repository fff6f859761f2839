"""Live throughput of the sweeps training into a results folder, and the time left at that rate
(a benchmark, not a test: it measures whatever is running now, under the machine's load now).

    python benchmarks/campaign_throughput.py [results/campaign] [--minutes 10] [--spec sweeps/X.toml ...]

Reads the last row of `metrics.csv` of every unfinished run folder, waits `--minutes`, reads them
again, and prints each run's environment steps per second over the window, their sum (the
campaign's throughput: all lanes together), the load average, and the hours the grid's steps left
need at that sum. Steps left are counted over the specs (default: the `sweeps/*.toml` named after the
results folder, `sweeps/campaign*.toml` for results/campaign, or every spec if none is) once per run,
from the last checkpoint of a started run, as `learn sweep --list` counts them.
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from pathlib import Path

from learn.experiments.sweep_progress import grid_progress
from learn.experiments.sweep_spec import load_spec
from learn.experiments.up_policy_rebuild import REBUILT_DIR
from learn.runs.folder import folder_is_finished, last_logged_steps, load_config, start_steps
from learn.runs.lock import is_held


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path, nargs="?", default=Path("results/campaign"))
    parser.add_argument("--minutes", type=float, default=10.0)
    parser.add_argument("--spec", dest="specs", type=Path, action="append", default=None)
    args = parser.parse_args()
    runs_dir = args.results / "runs"
    if not runs_dir.is_dir():
        raise SystemExit(f"error: {runs_dir} is not a folder of run folders")

    before = training_steps(runs_dir)
    start = time.monotonic()
    held = [is_held(lock_dir(runs_dir, name)) for name in before]
    training = "" if None in held else f", {sum(held)} of them training now"
    print(f"{platform.node()}: {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}; "
          f"{len(before)} runs started{training}; measuring {args.minutes:g} min ...", flush=True)
    time.sleep(args.minutes * 60)
    window_s = time.monotonic() - start
    after = training_steps(runs_dir, also=set(before))

    total = 0
    for name in sorted(set(before) | set(after)):
        # a run that started in the window counts from its first step, not from 0: an up-cmaes run's
        # first row already holds its Control UP run's steps, trained long before
        start = before.get(name, first_step(runs_dir / name))
        delta = after.get(name, start) - start
        total += max(delta, 0)
        # a started folder that no sweep holds (its spec has no lane) is not a slow run
        idle = "" if delta or is_held(lock_dir(runs_dir, name)) is not False else "  (waiting: no sweep trains it)"
        print(f"  {name:<50} {start:>7} -> {after.get(name, start):>7} steps  "
              f"{delta / window_s:6.1f} steps/s{idle}")
    rate = total / window_s
    print(f"all lanes: {rate:.1f} environment steps/s over {window_s / 60:.1f} min "
          f"(load {os.getloadavg()[0]:.1f} at the end)")

    specs = args.specs or default_specs(args.results)
    left = steps_left(specs, args.results)
    text = f"{left / 1e6:.2f}M environment steps left in {len(specs)} specs"
    if rate > 0:
        text += f": {left / rate / 3600:.1f} h at this rate"
    print(text)


def default_specs(results: Path) -> list[Path]:
    # the other specs in sweeps/ write elsewhere: counted against this folder, all their runs look undone
    return sorted(Path("sweeps").rglob(f"{results.name}*.toml")) or sorted(Path("sweeps").rglob("*.toml"))


def training_steps(runs_dir: Path, also: set[str] = frozenset()) -> dict[str, int]:
    """Environment steps of each unfinished run's last metrics row; `also` adds runs that may have
    finished since (read at their last row too). A Control UP run trained again for its policy, in
    runs/.rebuilt/<run>, is a lane's work as well (its steps are in the steps left): it is listed as
    `.rebuilt/<run>`."""
    steps = {}
    # other dot-folders are the sweep's own scratch, not the grid's runs
    for run_dir in sorted(p for p in runs_dir.iterdir() if p.is_dir() and not p.name.startswith(".")):
        if run_dir.name not in also and folder_is_finished(run_dir):
            continue
        logged = last_logged_steps(run_dir)  # None: no iteration logged yet
        steps[run_dir.name] = first_step(run_dir) if logged is None else logged
    rebuilt_dir = runs_dir / REBUILT_DIR
    rebuilt = {p.name for p in rebuilt_dir.iterdir() if p.is_dir()} if rebuilt_dir.is_dir() else set()
    rebuilt |= {Path(key).name for key in also if key.startswith(f"{REBUILT_DIR}/")}
    for name in sorted(rebuilt):
        folder = rebuilt_dir / name
        # a retraining that finished in the window was moved in: its curve is the kept run's, bit for bit
        logged = last_logged_steps(folder if folder.is_dir() else runs_dir / name)
        steps[f"{REBUILT_DIR}/{name}"] = logged or 0
    return steps


def lock_dir(runs_dir: Path, name: str) -> Path:
    """The folder whose lock says a lane trains `name`: a run trained again in runs/.rebuilt/ is
    trained under its kept run folder's lock."""
    return runs_dir / Path(name).name


def first_step(run_dir: Path) -> int:
    """The step count `run_dir`'s training starts from (0 for a folder without a readable config)."""
    try:
        return start_steps(load_config(run_dir))
    except (OSError, ValueError):  # RunError is a ValueError
        return 0


def steps_left(specs: list[Path], results: Path) -> int:
    left: dict[str, int] = {}  # specs overlap: a run in two specs counts once
    for path in specs:
        for state in grid_progress(load_spec(path), results).cells:
            left[state.cell.name] = state.steps_left  # 0 for a done run
    return sum(left.values())


if __name__ == "__main__":
    main()
