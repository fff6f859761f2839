"""Slicer figures for a sample of designs: what `learn.design.print_cost` is calibrated and tested against.

    python benchmarks/print_cost_samples.py [--per-space 6] [--small-per-space 6] [--budget-per-space 8]
                                            [--extra-uniform 2] [--keep] [--out tests/data/print_cost_samples.json]

Two sets of designs, each seeded. The first (seed 0): for every task x design space the default
design, `--per-space` - 1 uniformly drawn ones and `--small-per-space` small ones (the smallest bodies
of 500 uniform draws). The second (seed 1, `--budget-per-space`, `--extra-uniform`): the designs that
the default objective (`PRACTICAL`: 90 min, 20 g) trains with, which uniform draws rarely are: uniform
draws that mount on the task's site and that the first estimator (version 1) puts within 1.3 x those
budgets (it overestimates small parts, so that covers the parts just over the budgets too), plus a few
uniform ones, for mesh_axes hulls too (priced with the mesh model); the bucket (the only rod task) draws
twice as many, so that every design space and every site kind x design space model has >= 30 samples
(a few designs fab cannot export are skipped).

Every piece is sliced with PrusaSlicer on the Ender-3 profile; each sample records the design, the
body's geometry features (`learn.design.print_estimate.features`, the version-1 features), the slicer's
grams and minutes (all pieces; "part_g": the grams without support and skirt), how it was drawn
("draw", and its set's "seed") and what fab exported ("export": the pieces' volume, area and size in
mm; "needs_support"). The first set's samples were written before "draw", "seed" and what follows the
minutes, which `--keep` fills in where it can (draw and seed). Designs that cannot be exported are
skipped (and counted). `--keep` keeps the samples already in `--out` and slices only the designs
missing from it. Takes minutes: each slice runs PrusaSlicer once (run it with `nice` on a shared
machine).
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np

from fab.errors import FabError
from fab.export import export_run
from fab.slice import slice_export
from learn.common.atomic_files import write_json_atomic
from learn.design.design_file import write_design
from learn.design.mountability import is_mountable
from learn.design.print_cost import PRACTICAL
from learn.design.print_estimate import estimate, features
from learn.design.spaces import get_design_space
from learn.objects.catalogue import load_object

TASKS = ("box", "drawer", "bucket")
SPACES = ("primitive", "handle", "mesh", "chain")
BUDGET_SLACK = 1.3
"""budget designs: version-1 estimate within this many times the practical budgets"""


def small_designs(space, site_kind: str, count: int, rng, draws: int = 500) -> list[np.ndarray]:
    """The `count` smallest bodies (by volume) of `draws` uniform draws of the space."""
    actions = rng.uniform(-1, 1, (draws, space.dim))
    volumes = [features(space.decode(a).params, site_kind, version=1)["volume_cm3"] for a in actions]
    return [actions[i] for i in np.argsort(volumes, kind="stable")[:count]]


def budget_designs(space, site, count: int, rng, draws: int = 1500) -> list[np.ndarray]:
    """`count` of `draws` uniform draws that mount on `site`: those that estimator version 1 puts within
    BUDGET_SLACK x the practical objective's print time and grams, in the order drawn, then, if too few
    are (chains, whose small designs are rare), the quickest other ones."""
    within, others = [], []
    for _ in range(draws):
        action = rng.uniform(-1, 1, space.dim)
        params = space.decode(action).params
        if not is_mountable(params, site):
            continue
        cost = estimate(params, site.kind, version=1)
        if cost.minutes <= BUDGET_SLACK * PRACTICAL.max_print_min and cost.grams <= BUDGET_SLACK * PRACTICAL.max_grams:
            within.append(action)
            if len(within) == count:
                return within
        else:
            others.append((cost.minutes, len(others), action))
    return within + [a for _, _, a in sorted(others, key=lambda o: o[:2])[:count - len(within)]]


def design_plan(args) -> list[tuple[str, str, str, int, np.ndarray]]:
    """(task, space, draw, seed, action) of every design, in a fixed order: the first set (seed 0), then
    the second (seed 1)."""
    plan = []
    rng = np.random.default_rng(0)
    for task in TASKS:
        site = load_object(task).site.kind
        for space_name in SPACES:
            space = get_design_space(space_name)
            plan.append((task, space_name, "default", 0, np.zeros(space.dim)))
            plan += [(task, space_name, "uniform", 0, rng.uniform(-1, 1, space.dim)) for _ in range(args.per_space - 1)]
            plan += [(task, space_name, "small", 0, a) for a in small_designs(space, site, args.small_per_space, rng)]
    rng, groups = np.random.default_rng(1), []
    for task in TASKS:
        site = load_object(task).site
        rod = site.kind == "rod"  # one rod task against two face tasks: twice the draws
        for space_name in (*SPACES, "mesh_axes"):
            space = get_design_space(space_name)
            budget, uniform = (args.budget_per_space, args.extra_uniform) if not rod else \
                (2 * args.budget_per_space, 2 * args.extra_uniform)
            group = [(task, space_name, "budget", 1, a) for a in budget_designs(space, site, budget, rng)]
            groups.append(group + [(task, space_name, "uniform", 1, rng.uniform(-1, 1, space.dim))
                                   for _ in range(uniform)])
    # sliced in turns across the groups, so that a run cut short leaves every model about as far along
    return plan + [g[i] for i in range(max(map(len, groups))) for g in groups if i < len(g)]


def _key(task: str, space: str, action) -> tuple:
    return task, space, tuple(round(float(a), 9) for a in action)


def exported(folder: Path) -> dict:
    """What fab exported: each piece's volume, area and size (mm), and whether it asked for support."""
    import trimesh

    report = json.loads((folder / "report.json").read_text())
    pieces = []
    for piece in report["pieces"]:
        mesh = trimesh.load_mesh(folder / piece["file"])
        pieces.append({"name": piece["name"], "volume_mm3": round(float(mesh.volume), 1),
                       "area_mm2": round(float(mesh.area), 1), "size_mm": [round(float(v), 2) for v in mesh.extents]})
    return {"export": pieces, "needs_support": bool(report["needs_support"])}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-space", type=int, default=6)
    parser.add_argument("--small-per-space", type=int, default=6)
    parser.add_argument("--budget-per-space", type=int, default=8, help="per face task (twice on the rod)")
    parser.add_argument("--extra-uniform", type=int, default=2, help="per face task (twice on the rod)")
    parser.add_argument("--keep", action="store_true", help="keep the samples in --out, slice only the missing designs")
    parser.add_argument("--out", type=Path, default=Path("tests/data/print_cost_samples.json"))
    args = parser.parse_args()
    kept = {}
    if args.keep and args.out.exists():
        kept = {_key(s["task"], s["space"], s["action"]): s for s in json.loads(args.out.read_text())["samples"]}
    skipped = 0  # designs skipped before are tried again
    plan = design_plan(args)
    samples, sliced_now, t0 = [], 0, time.time()
    with tempfile.TemporaryDirectory() as tmp:
        for k, (task, space_name, draw, seed, action) in enumerate(plan):
            site = load_object(task).site.kind
            if _key(task, space_name, action) in kept:
                samples.append({**kept[_key(task, space_name, action)], "draw": draw, "seed": seed})
                continue
            run = Path(tmp) / "runs" / f"{task}_{space_name}_{k}"
            params = get_design_space(space_name).decode(action).params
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
            samples.append({"task": task, "site": site, "space": space_name, "draw": draw, "seed": seed,
                            "action": [float(a) for a in action],
                            "features": features(params, site, version=1), "slicer_g": round(grams, 3),
                            "slicer_min": round(minutes, 2), "pieces": sum(len(r.pieces) for r in sliced.jobs),
                            "part_g": round(sum(r.part_g for r in sliced.jobs), 3),
                            **exported(folder)})
            print(f"{k + 1}/{len(plan)} {run.name} ({draw}): {grams:.1f} g, {minutes:.0f} min", flush=True)
            sliced_now += 1
            if sliced_now % 10 == 0:  # a partial file to resume from (--keep)
                done = {_key(s["task"], s["space"], s["action"]) for s in samples}
                write_json_atomic(args.out, {"printer": "ender3", "profile": "fab/profiles/ender3.ini",
                                             "samples": samples + [s for key, s in kept.items() if key not in done],
                                             "skipped": skipped})
    write_json_atomic(args.out, {"printer": "ender3", "profile": "fab/profiles/ender3.ini", "samples": samples,
                                 "skipped": skipped})
    print(f"{len(samples)} designs ({sliced_now} sliced now, {skipped} skipped) in {time.time() - t0:.0f} s "
          f"-> {args.out}")


if __name__ == "__main__":
    main()
