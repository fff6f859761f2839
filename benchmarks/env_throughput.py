"""Environment overhead against raw physics, for the six environments.

For each task x hand (random primitive designs, random actions) it times the environment's control
steps, episode resets and design steps included, and the `stepSimulation` calls inside those same
steps (same scenes, same 30 substeps), and prints control steps per second for both and their ratio
(target: ratio >= 0.8, i.e. the environment adds at most 20 % to the physics).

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
    done, n = False, 0
    physics_before, start = env.sim.physics_time_s, time.perf_counter()
    while n < steps:
        if done:
            env.reset()
            env.step({"design": rng.uniform(-1, 1, 3)})
        _, _, terminated, truncated, _ = env.step({"control": rng.uniform(-1, 1, 7)})
        done = terminated or truncated
        n += 1
    env_rate = n / (time.perf_counter() - start)
    physics_rate = n / (env.sim.physics_time_s - physics_before)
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
