"""Which knobs can the scripted demonstration grasp, and which would a sideways strength floor refuse?

    python docs/notes/probes/knob_sizes.py sizes --task drawer [--hand panda] [--episodes 8] 20x30 22x40 ...
    python docs/notes/probes/knob_sizes.py runs results/examples/runs/wide_drawer-* ...

`sizes`: per cylinder knob (width x length, mm) the script's successes over seeds 0..episodes-1
(`learn.sim.demos.run_demo`, the default objective's environment), the design step's print estimate and
its safety factor under the hand's load limit. `runs`: the same safety factors for committed runs'
learned designs. The safety factor is printed twice: as the default objective estimates it (the pull
give or take 30 degrees, `learn.design.strength`) and with rings of directions every 15 degrees out to
90 (loads pressing the part sideways too), the alternative weighed in docs/notes/example-objects.md.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import learn.design.strength as part_strength
from learn.design.design_file import load_design
from learn.design.geometry import build_mesh
from learn.design.params import PrimitiveParams
from learn.design.print_estimate import estimate
from learn.design.spaces import get_design_space
from learn.objects.catalogue import load_object
from learn.sim.adapted_urdf import PrintedMass

SIDEWAYS_TILTS_DEG = (15, 30, 45, 60, 75, 90)


def directions(tilts_deg, n_around: int = 8) -> np.ndarray:
    """The pull (+z) and `n_around` directions at each tilt from it (the estimate's own construction)."""
    around = np.linspace(0.0, 2.0 * np.pi, n_around, endpoint=False)
    rings = [np.column_stack([np.sin(t) * np.cos(around), np.sin(t) * np.sin(around), np.full(n_around, np.cos(t))])
             for t in np.radians(tilts_deg)]
    return np.vstack([[0.0, 0.0, 1.0], *rings])


def safety_factors(params, site, hand: str) -> tuple[float, float]:
    """(the default objective's, the sideways rings') estimated safety factor of a design."""
    mesh = build_mesh(params, site.kind)
    fraction = PrintedMass().solid_fraction(mesh)
    default = part_strength.estimate_safety_factor(params, site, hand, fraction, mesh=mesh).safety_factor
    kept = part_strength._DIRECTIONS
    part_strength._DIRECTIONS = directions(SIDEWAYS_TILTS_DEG)  # a probe: the estimate's directions swapped
    try:
        sideways = part_strength.estimate_safety_factor(params, site, hand, fraction, mesh=mesh).safety_factor
    finally:
        part_strength._DIRECTIONS = kept
    return default, sideways


def sizes(args) -> None:
    from learn.sim.demos import run_demo
    from learn.sim.envs import AdaptationEnv, EnvConfig

    env = AdaptationEnv(EnvConfig(task=args.task, hand=args.hand, design_space="primitive"))
    site, space = load_object(args.task).site, get_design_space("primitive")
    print(f"{args.task}-{args.hand}, cylinder knobs, script over seeds 0-{args.episodes - 1}")
    print(f"{'knob (mm)':>10}  {'script':>6}  {'minutes':>7}  {'grams':>5}  {'sf +-30':>7}  {'sf to 90':>8}")
    for text in args.sizes:
        width_mm, length_mm = (float(v) for v in text.lower().split("x"))
        params = PrimitiveParams(shape="cylinder", width_m=width_mm / 1000, length_m=length_mm / 1000)
        wins = sum(run_demo(env, space.encode(params), seed=s).success for s in range(args.episodes))
        cost = estimate(params, site.kind)
        default, sideways = safety_factors(params, site, args.hand)
        print(f"{text:>10}  {wins:>3}/{args.episodes:<2}  {cost.minutes:>7.0f}  {cost.grams:>5.1f}  "
              f"{default:>7.2f}  {sideways:>8.2f}")
    env.close()


def runs(args) -> None:
    print(f"{'run':<60}  {'design':<32}  {'sf +-30':>7}  {'sf to 90':>8}")
    for run_dir in args.runs:
        design = load_design(Path(run_dir))
        default, sideways = safety_factors(design.params, design.spec.site, design.hand)
        p = design.params
        shape = f"{p.shape} {p.width_m * 1000:.0f} x {p.length_m * 1000:.0f} mm" if hasattr(p, "shape") else p.space
        print(f"{Path(run_dir).name[:60]:<60}  {shape:<32}  {default:>7.2f}  {sideways:>8.2f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    by_size = commands.add_parser("sizes", help="script success, print cost and strength per knob size")
    by_size.add_argument("sizes", nargs="+", help="cylinder knobs as WIDTHxLENGTH in mm, e.g. 22x40")
    by_size.add_argument("--task", default="drawer")
    by_size.add_argument("--hand", default="panda")
    by_size.add_argument("--episodes", type=int, default=8)
    by_run = commands.add_parser("runs", help="strength of committed runs' learned designs")
    by_run.add_argument("runs", nargs="+")
    args = parser.parse_args()
    {"sizes": sizes, "runs": runs}[args.command](args)


if __name__ == "__main__":
    main()
