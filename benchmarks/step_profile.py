"""Where a control step's time goes, per environment: Python-side sections, then inside PyBullet.

Part 1 (perf_counter): random primitive designs and random actions as in env_throughput.py; the
environment's methods are wrapped with timers that count their own time (a section's time excludes
the sections it calls), so the rows add up to the wall time. Reset and design step are charged to
the control steps of their episode.

Part 2 (PyBullet's own profiler, STATE_LOGGING_PROFILE_TIMINGS): a few control steps with Bullet's
internal timers on, summed by name into broad phase, narrow phase, solver setup (one row per
contact and friction direction), solver iterations and the rest of the step; the timers add some
overhead of their own, so read the shares, not the absolute times. Alongside: collision shapes per
body and contact points per substep between each pair of bodies (counted at the end of each step).

    python benchmarks/step_profile.py [--steps 400] [--bullet-steps 20]
"""

from __future__ import annotations

import argparse
import collections
import functools
import json
import tempfile
import time
from pathlib import Path

import numpy as np

from learn.objects.catalogue import TASKS
from learn.sim import bullet_records as bullet
from learn.sim.envs import AdaptationEnv, EnvConfig
from learn.sim.hands import HANDS
from learn.sim.simulator import quiet_stdout

# Python-side sections: (label, object attribute path). The env's own methods and the hand's.
SECTIONS = [
    ("stepSimulation", "sim.step"),
    ("IK + motor commands", "hand.command"),
    ("hand state", "hand.state"),
    ("finger contacts", "finger_contacts"),
    ("distance to link (r_obj)", "distance_to_link"),
    ("task state", "task_state"),
    ("observation", "_obs"),
    ("design: URDF + mesh (cache miss)", "_prepared_object"),
    ("design: load object", "load_urdf"),
    ("design: bail start-angle search", "_settle_on_rest"),
    ("design: place robot", "_place_robot"),
]

# Bullet's timer names (a numeric suffix stripped) -> rows of part 2.
BULLET_ROWS = {
    "calculateOverlappingPairs": "broad phase",
    "updateAabbs": "broad phase (AABB update)",
    "dispatchAllCollisionPairs": "narrow phase",
    "solveGroupCacheFriendlySetup": "solver setup (contacts, joints)",
    "solveGroupCacheFriendlyIterations": "solver iterations",
    "internalSingleStepSimulation": "whole substep",
}


class SectionTimer:
    """Self time per section: a nested section's time is taken off its caller's."""

    def __init__(self):
        self.self_s = collections.Counter()
        self._stack: list[list[float]] = []

    def wrap(self, label: str, function):
        @functools.wraps(function)
        def timed(*args, **kwargs):
            self._stack.append([time.perf_counter(), 0.0])
            try:
                return function(*args, **kwargs)
            finally:
                start, children = self._stack.pop()
                elapsed = time.perf_counter() - start
                self.self_s[label] += elapsed - children
                if self._stack:
                    self._stack[-1][1] += elapsed

        return timed


def instrument(env: AdaptationEnv) -> SectionTimer:
    timer = SectionTimer()
    for label, path in SECTIONS:
        owner_path, _, name = path.rpartition(".")
        owner = env
        for part in filter(None, owner_path.split(".")):
            owner = getattr(owner, part)
        setattr(owner, name, timer.wrap(label, getattr(owner, name)))
    return timer


def random_rollout(env: AdaptationEnv, steps: int, rng: np.random.Generator, on_step=None) -> float:
    """Control steps (with the resets and design steps they need); returns the wall time."""
    done, start = True, time.perf_counter()
    for _ in range(steps):
        if done:
            env.reset(seed=int(rng.integers(1 << 30)))
            env.step({"design": rng.uniform(-1, 1, env.space.dim)})
        _, _, terminated, truncated, _ = env.step({"control": rng.uniform(-1, 1, 7)})
        done = terminated or truncated
        if on_step is not None:
            on_step()
    return time.perf_counter() - start


def python_profile(task: str, hand: str, steps: int) -> None:
    env = AdaptationEnv(EnvConfig(task=task, hand=hand, design_space="primitive"))
    rng = np.random.default_rng(0)
    random_rollout(env, 40, rng)  # warm-up: caches, first URDF parse
    timer = instrument(env)
    wall_s = random_rollout(env, steps, rng)
    env.close()
    print(f"\n{task}-{hand}: {steps} control steps, {1e3 * wall_s / steps:.2f} ms each, "
          f"{steps / wall_s:.0f} steps/s")
    rows = [(label, timer.self_s[label]) for label, _ in SECTIONS]
    rows.append(("other Python (step, reward, numpy)", wall_s - sum(t for _, t in rows)))
    for label, seconds in rows:
        print(f"  {label:<36}{1e3 * seconds / steps:8.3f} ms {100 * seconds / wall_s:6.1f} %")


def _bullet_timings(path: Path) -> collections.Counter:
    """Inclusive microseconds per timer name from PyBullet's chrome-trace JSON."""
    events = json.loads(path.read_text())
    events = events["traceEvents"] if isinstance(events, dict) else events
    totals, stack = collections.Counter(), []
    for event in events:
        if event["ph"] == "B":
            stack.append((event["name"].rstrip("0123456789"), event["ts"]))
        elif event["ph"] == "E" and stack:
            name, start = stack.pop()
            totals[name] += event["ts"] - start
    return totals


def bullet_profile(task: str, hand: str, steps: int) -> None:
    env = AdaptationEnv(EnvConfig(task=task, hand=hand, design_space="primitive"))
    p = env.sim.p
    rng = np.random.default_rng(1)
    env.reset(seed=1)
    env.step({"design": rng.uniform(-1, 1, env.space.dim)})
    bodies = {env.sim.plane: "plane", env.hand.body: hand, env.object_body: task}
    shapes = {name: sum(len(p.getCollisionShapeData(body, link)) for link in range(-1, p.getNumJoints(body)))
              for body, name in bodies.items()}
    pairs = collections.Counter()

    def count_contacts():
        for contact in bullet.contact_points(p):
            a, b = sorted((bodies[contact.body_a], bodies[contact.body_b]))
            pairs[f"{a}-{b}" if a != b else f"{a} self"] += 1

    with tempfile.TemporaryDirectory() as folder:
        log_path = Path(folder) / "bullet_timings.json"
        log = p.startStateLogging(p.STATE_LOGGING_PROFILE_TIMINGS, str(log_path))
        for _ in range(steps):  # no reset inside: stay within one episode
            _, _, terminated, truncated, _ = env.step({"control": rng.uniform(-1, 1, 7)})
            count_contacts()
            if terminated or truncated:
                break
        with quiet_stdout():  # it announces the number of timings it writes
            p.stopStateLogging(log)
        # PyBullet appends the thread index to the file name.
        totals = sum((_bullet_timings(f) for f in Path(folder).glob("bullet_timings.json*")), collections.Counter())
    env.close()
    whole = totals["internalSingleStepSimulation"] or 1.0
    print(f"\n{task}-{hand} inside stepSimulation ({steps} control steps, Bullet's timers on):")
    for name, label in BULLET_ROWS.items():
        print(f"  {label:<36}{100 * totals[name] / whole:6.1f} %")
    print(f"  collision shapes: {shapes}")
    print("  contact points per control step (end of step): "
          + (", ".join(f"{k} {v / steps:.1f}" for k, v in pairs.most_common()) or "none"))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=400)
    parser.add_argument("--bullet-steps", type=int, default=20)
    parser.add_argument("--only", nargs="*", default=None, help="environments, e.g. bucket-panda")
    args = parser.parse_args()
    envs = [(t, h) for t in TASKS for h in HANDS if not args.only or f"{t}-{h}" in args.only]
    for task, hand in envs:
        python_profile(task, hand, args.steps)
    for task, hand in envs:
        bullet_profile(task, hand, args.bullet_steps)


if __name__ == "__main__":
    main()
