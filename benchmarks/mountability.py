"""How much of each design space the design step refuses as unmountable, and what the check costs.

For each task and design space, draws random designs uniformly over [-1, 1]^d and at the training
start (the design Gaussian's initial mean and spread, `learn.runs.config.PPOConfig`), and prints
the fraction that `learn.design.mountability` refuses, by reason, with the time per check (median, ms): with
the hull's points, and beyond them (the design step computes them once per design, for the check and
the simulated part alike). With `--exports N` it
also runs `fab export`'s checks on the first N uniform designs and counts how many of the refused
ones `fab` refuses too (the rest are refused conservatively) and whether any accepted one fails.

    python benchmarks/mountability.py [--designs 1000] [--exports 0] [--only box:mesh ...]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from fab.export import build_and_check
from fab.options import FabOptions
from learn.design.design_file import Design
from learn.design.geometry import mesh_hull_points
from learn.design.mountability import mount_problem
from learn.design.spaces import get_design_space
from learn.objects.catalogue import TASKS, load_object
from learn.runs.config import PPOConfig

SPACES = ("primitive", "handle", "mesh", "mesh_axes")
REASONS = {"flange": "flange", "upright fin": "neck fin", "split on": "split plane", "edge": "hull edge"}  # first match


def reason(problem: str) -> str:
    return next(name for key, name in REASONS.items() if key in problem)


def draws(space: str, n: int, seed: int, start: bool) -> np.ndarray:
    """(n, d) design actions: uniform, or from the design Gaussian where training starts."""
    ds = get_design_space(space)
    rng = np.random.default_rng(seed)
    if not start:
        return rng.uniform(-1.0, 1.0, (n, ds.dim))
    std = PPOConfig().design_init_std * ds.initial_spread()
    return ds.initial_action() + std * rng.standard_normal((n, ds.dim))


def survey(task: str, space: str, n: int, exports: int) -> dict:
    site = load_object(task).site
    ds = get_design_space(space)
    out = {}
    for start in (False, True):
        counts, times = {}, []
        for a in draws(space, n, seed=0, start=start):
            params = ds.decode(a).params
            t0 = time.perf_counter()
            if space.startswith("mesh"):
                mesh_hull_points(params, site.kind)  # remembered for the check
            t1 = time.perf_counter()
            problem = mount_problem(params, site)
            times.append((time.perf_counter() - t0, time.perf_counter() - t1))
            if problem is not None:
                counts[reason(problem)] = counts.get(reason(problem), 0) + 1
        out["start" if start else "uniform"] = counts
        if not start:
            out["ms"] = 1e3 * np.median(np.asarray(times), axis=0)
    if exports:
        spec = load_object(task)
        agree, extra, missed = 0, 0, 0
        for a in draws(space, exports, seed=0, start=False):
            params = ds.decode(a).params
            refused = mount_problem(params, site) is not None
            checked, _ = build_and_check(Design(task, "panda", space, tuple(a), params, spec), FabOptions())
            agree += refused and not checked.passed
            extra += refused and checked.passed
            missed += not refused and not checked.passed
        out["fab"] = (agree, extra, missed)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--designs", type=int, default=1000, help="random designs per task and space")
    parser.add_argument("--exports", type=int, default=0, help="of them, how many to export with fab's checks")
    parser.add_argument("--only", nargs="+", help="task:space cells, e.g. box:mesh")
    args = parser.parse_args()
    cells = [(t, s) for t in TASKS for s in SPACES]
    if args.only:
        cells = [tuple(c.split(":")) for c in args.only]
    print(f"{args.designs} designs per cell; refused: uniform over [-1, 1]^d (by reason) | at the training start")
    print(f"{'task':<8}{'space':<11}{'uniform':>9}{'start':>8}{'check ms':>10}{'beyond hull':>13}  reasons (uniform)"
          + ("   fab: refused by both / by the design step only / accepted but failing" if args.exports else ""))
    for task, space in cells:
        r = survey(task, space, args.designs, args.exports)
        uniform, start = sum(r["uniform"].values()) / args.designs, sum(r["start"].values()) / args.designs
        reasons = ", ".join(f"{k} {v / args.designs:.1%}" for k, v in sorted(r["uniform"].items())) or "-"
        fab = "   {} / {} / {} of {}".format(*r["fab"], args.exports) if args.exports else ""
        print(f"{task:<8}{space:<11}{uniform:>9.1%}{start:>8.1%}{r['ms'][0]:>10.3f}{r['ms'][1]:>13.3f}  {reasons}{fab}",
              flush=True)


if __name__ == "__main__":
    main()
