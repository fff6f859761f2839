"""Sweep throughput, local backend against a local Ray, on this machine (a benchmark, not a test).

    python benchmarks/sweep_backends.py [--steps 4000] [--out /tmp/sweep_backends]

Runs the same 2-run grid (Panda box handle, ours and random, seed 0) on both backends from fresh
folders and prints each one's wall time and the ratio local / ray time (target: Ray's throughput at
least 0.9 of the local one's, i.e. a ratio >= 0.9), and whether the summaries agree.
"""

from __future__ import annotations

import argparse
import csv
import os
import platform
import shutil
import time
from pathlib import Path

from learn.sweep import SweepSpec, run_sweep


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=4000)
    parser.add_argument("--out", type=Path, default=Path("/tmp/sweep_backends"))
    args = parser.parse_args()
    spec = SweepSpec(name="backends", tasks=("box",), designs=("handle",), methods=("ours", "random"),
                     steps=args.steps, eval_episodes=4)
    print(f"{platform.node()}: {os.cpu_count()} cores; 2 runs of {args.steps} steps each")
    wall, summaries = {}, {}
    for backend in ("local", "ray"):
        out = args.out / backend
        shutil.rmtree(out, ignore_errors=True)
        t0 = time.perf_counter()
        run_sweep(spec, out, report=lambda line: None, backend=backend)
        wall[backend] = time.perf_counter() - t0
        with (out / "summary.csv").open() as handle:
            summaries[backend] = [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(handle)]
        print(f"{backend:<6} {wall[backend]:8.1f} s")
    print(f"throughput ray / local = {wall['local'] / wall['ray']:.2f} (target >= 0.9); "
          f"same results: {summaries['local'] == summaries['ray']}")


if __name__ == "__main__":
    main()
