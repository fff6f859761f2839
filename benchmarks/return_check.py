"""Episode returns of fixed seeds, designs and action sequences: old code against new.

Each episode runs in a fresh environment (so it depends only on its seed, design and actions, not
on episodes before it), once with `learn` imported from a checkout of the old code and once from
this tree, each in its own subprocess. Prints per environment the returns' mean, the largest and
the mean absolute difference, and how many episodes' success flags differ.

    python benchmarks/return_check.py --baseline ../wt-base [--episodes 8] [--designs primitive handle]

`--designs` runs the six environments (three tasks, two hands) with each of the given design spaces
instead of the default cases.

Random actions rarely touch the object, so these returns mostly measure the approach (r_obj); the
scripted demonstrations (`learn demo`) check the manipulation.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
CASES = [("bucket", "panda", "primitive"), ("bucket", "barrett", "primitive"), ("bucket", "panda", "none"),
         ("drawer", "panda", "primitive"), ("drawer", "barrett", "primitive"),
         ("box", "panda", "primitive"), ("box", "barrett", "primitive")]


def rollouts(task: str, hand: str, design: str, episodes: int) -> list[tuple[float, bool]]:
    """(return, success) of `episodes` episodes: seed i, design and 40 actions drawn from seed 1000 + i;
    a design the design step refuses (e.g. unmountable) gives (-inf, False) on both sides."""
    try:
        from learn.design.params import DesignError
        from learn.design.print_cost import PrintCostConfig
        from learn.sim.envs import AdaptationEnv, EnvConfig
    except ImportError:  # a tree from before learn/ was in layers
        from learn.design_params import DesignError
        from learn.envs import AdaptationEnv, EnvConfig
        from learn.print_cost import PrintCostConfig

    results = []
    for i in range(episodes):
        # PrintCostConfig(): the free design step in every tree (today's default objective refuses most
        # random designs, which would compare refusals, not episodes)
        env = AdaptationEnv(EnvConfig(task=task, hand=hand, design_space=design, cost=PrintCostConfig()))
        rng = np.random.default_rng(1000 + i)
        env.reset(seed=i)
        design_action = rng.uniform(-1, 1, max(env.space.dim, 1))
        actions = rng.uniform(-1, 1, (env.config.control_steps, 7))
        try:
            env.step({"design": design_action})
        except DesignError:
            env.close()
            results.append((float("-inf"), False))
            continue
        total, success = 0.0, False
        for action in actions:
            _, reward, terminated, truncated, info = env.step({"control": action})
            total += reward
            if terminated or truncated:
                success = bool(info["success"])
                break
        env.close()
        results.append((total, success))
    return results


def run_in(tree: Path, task: str, hand: str, design: str, episodes: int) -> list[tuple[float, bool]]:
    out = subprocess.run(
        [sys.executable, str(Path(__file__).resolve()), "--worker", task, hand, design, str(episodes)],
        cwd=tree, env=dict(os.environ, PYTHONPATH=str(tree)), check=True, capture_output=True, text=True,
    ).stdout
    result = json.loads(out.strip().splitlines()[-1])
    if Path(result["learn"]).resolve().parent.parent != tree.resolve():
        raise RuntimeError(f"imported learn from {result['learn']}, not from {tree}")
    return [tuple(r) for r in result["episodes"]]


def main() -> None:
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        import learn

        task, hand, design, episodes = sys.argv[2:6]
        print(json.dumps({"episodes": rollouts(task, hand, design, int(episodes)), "learn": learn.__file__}))
        return
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, required=True, help="a checkout of the old code")
    parser.add_argument("--episodes", type=int, default=8)
    parser.add_argument("--designs", nargs="+", help="design spaces to run on all six environments")
    args = parser.parse_args()
    cases = CASES if not args.designs else [(task, hand, design) for design in args.designs
                                            for task in ("bucket", "drawer", "box") for hand in ("panda", "barrett")]
    print(f"old: {args.baseline.resolve()}  new: {REPO}  ({args.episodes} episodes each, fresh env per episode)")
    print(f"{'environment':<26}{'mean old':>10}{'mean new':>10}{'max |d|':>10}{'mean |d|':>10}{'success differs':>17}")
    for task, hand, design in cases:
        old = run_in(args.baseline, task, hand, design, args.episodes)
        new = run_in(REPO, task, hand, design, args.episodes)
        r_old, r_new = np.array([r for r, _ in old]), np.array([r for r, _ in new])
        d = np.where(r_old == r_new, 0.0, np.abs(r_new - r_old))  # refused on both sides: equal
        flips = sum(a[1] != b[1] for a, b in zip(old, new, strict=True))
        print(f"{f'{task}-{hand}-{design}':<26}{r_old.mean():>10.3f}{r_new.mean():>10.3f}{d.max():>10.2e}{d.mean():>10.2e}"
              f"{flips:>17d}", flush=True)


if __name__ == "__main__":
    main()
