"""Sweep throughput, local backend against a local Ray, on this machine (a benchmark, not a test).

    python benchmarks/sweep_backends.py [--steps 4000] [--rounds 3] [--out /tmp/sweep_backends]

Runs the same 2-run grid (Panda box handle, ours and random, seed 0) on both backends from fresh
folders, alternating local and Ray for `--rounds` rounds so that a machine's changing load falls on
both alike, and prints each sweep's wall time, the median ratio local / ray time (target: Ray's
throughput at least 0.9 of the local one's, i.e. a ratio >= 0.9), and whether the summaries agree.
"""

from __future__ import annotations

import argparse
import csv
import os
import platform
import shutil
import statistics
import time
from pathlib import Path

from learn.experiments.sweep import run_sweep
from learn.experiments.sweep_spec import SweepSpec


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=4000)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--out", type=Path, default=Path("/tmp/sweep_backends"))
    args = parser.parse_args()
    spec = SweepSpec(name="backends", tasks=("box",), designs=("handle",), methods=("ours", "random"),
                     steps=args.steps, eval_episodes=4)
    print(f"{platform.node()}: {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}; "
          f"2 runs of {args.steps} steps each, {args.rounds} rounds")
    ratios, summaries = [], {}
    for round_ in range(args.rounds):
        wall = {}
        for backend in ("local", "ray"):
            out = args.out / backend
            shutil.rmtree(out, ignore_errors=True)
            t0 = time.perf_counter()
            run_sweep(spec, out, report=lambda line: None, backend=backend)
            wall[backend] = time.perf_counter() - t0
            with (out / "summary.csv").open() as handle:
                rows = [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(handle)]
            summaries.setdefault(backend, rows)
            same = rows == summaries[backend]
            print(f"round {round_ + 1} {backend:<6} {wall[backend]:8.1f} s  (load {os.getloadavg()[0]:.1f})"
                  + ("" if same else "  results differ from round 1"))
        ratios.append(wall["local"] / wall["ray"])
    print(f"throughput ray / local = {statistics.median(ratios):.2f} median of "
          f"{', '.join(f'{r:.2f}' for r in ratios)} (target >= 0.9); "
          f"same results on both backends: {summaries['local'] == summaries['ray']}")


if __name__ == "__main__":
    main()
