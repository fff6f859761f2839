"""Environment overhead against raw physics, for the six environments.

For each task x hand (primitive design) it times random control steps of the environment and
`stepSimulation` alone on the same scene with the same substeps, and prints control steps per second
for both and their ratio (target: ratio >= 0.8, i.e. the environment adds at most 20 % to physics).
Episode resets (the design step: URDF writing and loading) are included in the environment figure.

    python benchmarks/env_throughput.py [--steps 400]
"""

from __future__ import annotations

import argparse
import platform
import time

import numpy as np

from learn.envs import AdaptationEnv, EnvConfig
from learn.hands import HANDS
from learn.objects import TASKS


def measure(task: str, hand: str, steps: int) -> tuple[float, float]:
    env = AdaptationEnv(EnvConfig(task=task, hand=hand, design_space="primitive"))
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    env.step({"design": rng.uniform(-1, 1, 3)})
    done, n, start = False, 0, time.perf_counter()
    while n < steps:
        if done:
            env.reset()
            env.step({"design": rng.uniform(-1, 1, 3)})
        _, _, terminated, truncated, _ = env.step({"control": rng.uniform(-1, 1, 7)})
        done = terminated or truncated
        n += 1
    env_rate = n / (time.perf_counter() - start)
    # Raw physics of the scene as it stands now (robot, object and adaptation loaded).
    substeps = env.config.substeps
    start = time.perf_counter()
    for _ in range(steps):
        env.sim.step(substeps)
    physics_rate = steps / (time.perf_counter() - start)
    env.close()
    return env_rate, physics_rate


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=400)
    args = parser.parse_args()
    print(f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}")
    print(f"{'environment':<18}{'env steps/s':>12}{'physics steps/s':>17}{'ratio':>8}")
    for task in TASKS:
        for hand in HANDS:
            env_rate, physics_rate = measure(task, hand, args.steps)
            print(f"{task + '-' + hand:<18}{env_rate:>12.1f}{physics_rate:>17.1f}{env_rate / physics_rate:>8.2f}")


if __name__ == "__main__":
    main()
