"""Is the physics bit-identical to another tree's? Noisy scripted rollouts of all six (task, hand) pairs.

    python benchmarks/physics_fingerprint.py --out /tmp/new.npz
    PYTHONPATH=../wt-old python benchmarks/physics_fingerprint.py --out /tmp/old.npz
    python benchmarks/physics_fingerprint.py --compare /tmp/old.npz /tmp/new.npz

Each (task, hand), with the script's adaptation and bare, runs the scripted demonstration on seeds
0-2 with noise 0.3 on its arm actions and keeps every observation and reward; --compare counts the
rollouts that are exactly equal. A change that must not touch the physics (writing the object URDFs
another way) shows 36 of 36.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

TASKS, HANDS, SEEDS = ("bucket", "drawer", "box"), ("panda", "barrett"), (0, 1, 2)


def fingerprint() -> dict[str, np.ndarray]:
    from learn.design.print_cost import PrintCostConfig
    from learn.design.spaces import get_design_space
    from learn.runs.config import make_config
    from learn.sim.demos import DEMO_DESIGNS, run_demo
    from learn.sim.envs import AdaptationEnv

    out = {}
    for task in TASKS:
        space, params = DEMO_DESIGNS[task]
        for hand in HANDS:
            for design in (space, "none"):
                # the free design step in every tree: the default objective refuses the script's parts
                env = AdaptationEnv(make_config(task, hand, design, cost=PrintCostConfig()).env)
                action = get_design_space(space).encode(params) if design != "none" else np.zeros(0)
                for seed in SEEDS:
                    result = run_demo(env, action, seed=seed, noise_std=0.3, noise_seed=seed)
                    out[f"{task}-{hand}-{design}-s{seed}"] = np.concatenate(
                        [result.observations.ravel(), result.rewards.ravel()])
                env.close()
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--out", help="write this tree's rollouts to an .npz file")
    group.add_argument("--compare", nargs=2, metavar=("A", "B"), help="compare two .npz files")
    args = parser.parse_args()
    if args.out:
        np.savez(args.out, **fingerprint())
        print(f"wrote {args.out}")
        return 0
    try:
        a, b = (np.load(path) for path in args.compare)
    except (OSError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    keys = sorted(set(a.files) | set(b.files))
    equal = [k for k in keys if k in a.files and k in b.files and np.array_equal(a[k], b[k])]
    for key in keys:
        if key not in equal:
            print(f"  differs: {key}")
    print(f"{len(equal)} of {len(keys)} rollouts bit-identical")
    return 0


if __name__ == "__main__":
    sys.exit(main())
