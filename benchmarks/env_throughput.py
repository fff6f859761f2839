"""Environment overhead against raw physics, for the six environments; optionally old code vs new.

For each task x hand (random designs, primitive unless --design says otherwise; random actions) it
times the environment's control steps, episode resets and design steps included, and the
`stepSimulation` calls inside those same steps (same scenes, same 30 substeps), and prints control
steps per second for both and their ratio
(target: ratio >= 0.9, i.e. the environment adds at most about 10 % to the physics).

    python benchmarks/env_throughput.py [--steps 600] [--rounds 3]
    python benchmarks/env_throughput.py --baseline ../wt-base    # a checkout of the old commit

With --baseline, each measurement runs in a subprocess that imports `learn` from the given tree
(old) or from this one (new); old and new alternate chunk by chunk (steps / rounds control steps
each, the same designs and actions for both), so both see the same machine load.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from machine import cpu_name  # benchmarks/machine.py (the script folder is on sys.path)

REPO = Path(__file__).resolve().parent.parent
TASKS = ("bucket", "drawer", "box")
HANDS = ("panda", "barrett")


def measure(task: str, hand: str, steps: int, seed: int = 0, design: str = "primitive") -> tuple[float, float]:
    """(wall s, stepSimulation s) of `steps` control steps with the resets and design steps they need."""
    from learn.sim.envs import AdaptationEnv, EnvConfig

    env = AdaptationEnv(EnvConfig(task=task, hand=hand, design_space=design))
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    env.step({"design": rng.uniform(-1, 1, max(env.space.dim, 1))})
    done, n = False, 0
    physics_before, start = env.sim.physics_time_s, time.perf_counter()
    while n < steps:
        if done:
            env.reset()
            env.step({"design": rng.uniform(-1, 1, max(env.space.dim, 1))})
        _, _, terminated, truncated, _ = env.step({"control": rng.uniform(-1, 1, 7)})
        done = terminated or truncated
        n += 1
    wall_s = time.perf_counter() - start
    physics_s = env.sim.physics_time_s - physics_before
    env.close()
    return wall_s, physics_s


def measure_in_subprocess(tree: Path, task: str, hand: str, steps: int, seed: int, design: str) -> tuple[float, float]:
    """`measure` with `learn` imported from `tree` (its working directory and PYTHONPATH)."""
    env = dict(os.environ, PYTHONPATH=str(tree))
    out = subprocess.run(
        [sys.executable, str(Path(__file__).resolve()), "--worker", task, hand, str(steps), str(seed), design],
        cwd=tree, env=env, check=True, capture_output=True, text=True,
    ).stdout
    result = json.loads(out.strip().splitlines()[-1])
    if Path(result["learn"]).resolve().parent.parent != tree.resolve():
        raise RuntimeError(f"imported learn from {result['learn']}, not from {tree}")
    return result["wall_s"], result["physics_s"]


def worker(task: str, hand: str, steps: int, seed: int, design: str) -> None:
    import learn

    wall_s, physics_s = measure(task, hand, steps, seed, design)
    print(json.dumps({"wall_s": wall_s, "physics_s": physics_s, "learn": learn.__file__}))


def load_average() -> str:
    try:
        return " ".join(f"{v:.2f}" for v in os.getloadavg())
    except OSError:
        return "n/a"


def compare(baseline: Path, steps: int, rounds: int, envs: list[tuple[str, str]], design: str) -> None:
    chunk = max(1, steps // rounds)
    print(f"old: {baseline.resolve()}  new: {REPO}  ({rounds} x {chunk} steps each, alternating)")
    print(f"{'environment':<16}{'old env/s':>10}{'new env/s':>10}{'speed-up':>9}"
          f"{'old phys/s':>11}{'new phys/s':>11}{'old ratio':>10}{'new ratio':>10}")
    for task, hand in envs:
        totals = {"old": [0.0, 0.0], "new": [0.0, 0.0]}
        for r in range(rounds):
            order = [("old", baseline), ("new", REPO)] if r % 2 == 0 else [("new", REPO), ("old", baseline)]
            for label, tree in order:
                wall_s, physics_s = measure_in_subprocess(tree, task, hand, chunk, r, design)
                totals[label][0] += wall_s
                totals[label][1] += physics_s
        n = chunk * rounds
        (ow, op), (nw, np_) = totals["old"], totals["new"]
        print(f"{task + '-' + hand:<16}{n / ow:>10.1f}{n / nw:>10.1f}{ow / nw:>8.2f}x"
              f"{n / op:>11.1f}{n / np_:>11.1f}{op / ow:>10.2f}{np_ / nw:>10.2f}", flush=True)


def main() -> None:
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        task, hand, steps, seed, design = sys.argv[2:7]
        worker(task, hand, int(steps), int(seed), design)
        return
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=600, help="control steps per environment (and version)")
    parser.add_argument("--rounds", type=int, default=3, help="chunks per version, alternating old/new")
    parser.add_argument("--baseline", type=Path, default=None, help="a checkout of the old code to compare")
    parser.add_argument("--design", default="primitive", help="design space of the random designs")
    parser.add_argument("--only", nargs="*", default=None, help="environments, e.g. bucket-panda")
    args = parser.parse_args()
    envs = [(t, h) for t in TASKS for h in HANDS if not args.only or f"{t}-{h}" in args.only]
    print(f"machine: {cpu_name()}, {os.cpu_count()} cores, "
          f"python {platform.python_version()}, load average before: {load_average()}")
    if args.baseline is not None:
        compare(args.baseline, args.steps, args.rounds, envs, args.design)
    else:
        print(f"{'environment':<18}{'env steps/s':>12}{'physics steps/s':>17}{'ratio':>8}")
        for task, hand in envs:
            wall_s, physics_s = measure(task, hand, args.steps, design=args.design)
            print(f"{task + '-' + hand:<18}{args.steps / wall_s:>12.1f}{args.steps / physics_s:>17.1f}"
                  f"{physics_s / wall_s:>8.2f}", flush=True)
    print(f"load average after: {load_average()}")


if __name__ == "__main__":
    main()
