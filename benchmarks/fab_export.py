"""Timings of the fabrication stage per design space and task (a benchmark, not a test).

    python benchmarks/fab_export.py [--repeats 3] [--coacd]

For each design space x task at the default design: the CAD stage, the validation (orientation and
every check on every piece), with --coacd CoACD on the exported mesh (the exact collision pieces
come with the CAD stage) and the whole `export_run` (design.json to a renamed folder, URDF included).
Targets: CAD + validation under 1 s per design; the whole export under 10 s for primitives and handles.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from machine import describe  # benchmarks/machine.py (the script folder is on sys.path)

from fab import solids, urdf
from fab.export import build_and_check, export_run
from fab.options import FabOptions
from fab.units import mm_to_m
from learn.design.design_file import load_design, write_design
from learn.design.spaces import get_design_space

TASKS = ("box", "drawer", "bucket")
SPACES = ("primitive", "handle", "mesh")


def _median_s(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--coacd", action="store_true", help="also time CoACD on each exported mesh")
    args = parser.parse_args()
    options = FabOptions()
    print(f"machine: {describe()}")
    header = f"{'space':<10} {'task':<7} {'cad s':>7} {'checks s':>9} {'cad+chk s':>10}"
    header += f" {'coacd s':>8} {'hulls':>5}" if args.coacd else ""
    print(header + f" {'export s':>9}")
    with tempfile.TemporaryDirectory() as tmp:
        for space in SPACES:
            for task in TASKS:
                run = Path(tmp) / "runs" / f"{task}_{space}"
                write_design(run, task, "panda", get_design_space(space).default())
                design = load_design(run)
                timings = [build_and_check(design, options)[1] for _ in range(args.repeats)]
                cad = statistics.median(t["cad_s"] for t in timings)
                check = statistics.median(t["validation_s"] for t in timings)
                row = f"{space:<10} {task:<7} {cad:7.3f} {check:9.3f} {cad + check:10.3f}"
                if args.coacd:
                    checked, _ = build_and_check(design, options)
                    mesh = solids.to_trimesh(checked.part.solid)
                    mesh.vertices = mm_to_m(mesh.vertices)
                    t0 = time.perf_counter()
                    hulls = urdf.coacd_parts(mesh)
                    row += f" {time.perf_counter() - t0:8.2f} {len(hulls):5d}"
                out = Path(tmp) / "printouts"
                total = _median_s(lambda run=run, out=out: export_run(run, out, options), args.repeats)
                print(row + f" {total:9.3f}", flush=True)


if __name__ == "__main__":
    main()
