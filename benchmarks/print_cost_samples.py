"""Slicer figures for a sample of designs: what `learn.design.print_cost` is calibrated and tested against.

    python benchmarks/print_cost_samples.py [--per-space 6] [--small-per-space 6]
                                            [--out tests/data/print_cost_samples.json]

For every task x design space it exports the default design, `--per-space` - 1 uniformly drawn
ones and `--small-per-space` small ones (the smallest bodies of 500 uniform draws: a print-time
budget is about small parts, which uniform draws rarely are), all seeded, slices every
piece with PrusaSlicer on the Ender-3 profile and records the design,
the body's geometry features (`learn.design.print_cost.features`) and the slicer's grams and minutes (all
pieces). Designs that cannot be exported are skipped (and counted). Takes some minutes: each slice
runs PrusaSlicer once.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from fab.errors import FabError
from fab.export import export_run
from fab.slice import slice_export
from learn.common.atomic_files import write_json_atomic
from learn.design.design_file import write_design
from learn.design.print_cost import features
from learn.design.spaces import get_design_space
from learn.objects.catalogue import load_object

TASKS = ("box", "drawer", "bucket")
SPACES = ("primitive", "handle", "mesh", "chain")


def small_designs(space, site_kind: str, count: int, rng, draws: int = 500) -> list[np.ndarray]:
    """The `count` smallest bodies (by volume) of `draws` uniform draws of the space."""
    actions = rng.uniform(-1, 1, (draws, space.dim))
    volumes = [features(space.decode(a).params, site_kind)["volume_cm3"] for a in actions]
    return [actions[i] for i in np.argsort(volumes, kind="stable")[:count]]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-space", type=int, default=6)
    parser.add_argument("--small-per-space", type=int, default=6)
    parser.add_argument("--out", type=Path, default=Path("tests/data/print_cost_samples.json"))
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    samples, skipped, t0 = [], 0, time.time()
    with tempfile.TemporaryDirectory() as tmp:
        for task in TASKS:
            site = load_object(task).site.kind
            for space_name in SPACES:
                space = get_design_space(space_name)
                actions = [np.zeros(space.dim)] + [rng.uniform(-1, 1, space.dim) for _ in range(args.per_space - 1)]
                actions += small_designs(space, site, args.small_per_space, rng)
                for k, action in enumerate(actions):
                    run = Path(tmp) / "runs" / f"{task}_{space_name}_{k}"
                    params = space.decode(action).params
                    write_design(run, task, "panda", params, action)
                    try:
                        folder = export_run(run, Path(tmp) / "printouts").out_dir
                        sliced = slice_export(folder, "ender3")
                    except FabError as exc:
                        skipped += 1
                        print(f"skip {run.name}: {str(exc).splitlines()[0]}")
                        continue
                    grams = sum(r.filament_g for r in sliced.jobs)
                    minutes = sum(r.print_time_s for r in sliced.jobs) / 60.0
                    samples.append({"task": task, "site": site, "space": space_name,
                                    "action": [float(a) for a in action],
                                    "features": features(params, site), "slicer_g": round(grams, 3),
                                    "slicer_min": round(minutes, 2), "pieces": sum(len(r.pieces) for r in sliced.jobs)})
                    print(f"{run.name}: {grams:.1f} g, {minutes:.0f} min", flush=True)
    write_json_atomic(args.out, {"printer": "ender3", "profile": "fab/profiles/ender3.ini", "samples": samples,
                                 "skipped": skipped})
    print(f"{len(samples)} designs ({skipped} skipped) in {time.time() - t0:.0f} s -> {args.out}")


if __name__ == "__main__":
    main()
