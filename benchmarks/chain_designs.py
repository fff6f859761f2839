"""Random chain designs through the design step and the fabrication stage (a benchmark, not a test).

    python benchmarks/chain_designs.py [--designs 300] [--seed 0] [--tasks box drawer bucket]

For each task, `--designs` uniform actions of the chain space: the environment's design
step (decode, build, load, settle the object; a DesignError there is a refusal, which training turns
into the invalid-design return), then the CAD stage and every printability check of `fab export`
(`build_and_check`, default options). Prints how many were refused, passed, or failed (by check or
error); the target is that none fails: a design is either refused or printable and mountable.
`tests/test_fab_cad.py` runs a dozen per task of the same.
"""

from __future__ import annotations

import argparse
import collections
import time

import numpy as np
from machine import describe  # benchmarks/machine.py (the script folder is on sys.path)

from fab.errors import FabError
from fab.export import build_and_check
from fab.options import FabOptions
from learn.design.design_file import Design
from learn.design.params import DesignError
from learn.design.spaces import get_design_space
from learn.objects.catalogue import TASKS
from learn.sim.envs import AdaptationEnv, EnvConfig


def run_task(task: str, actions: np.ndarray, options: FabOptions) -> tuple[collections.Counter, list, float]:
    """Outcome counts, the failing actions with their reasons, and the wall time per design (s)."""
    space = get_design_space("chain")
    env = AdaptationEnv(EnvConfig(task=task, hand="panda", design_space="chain"))
    outcomes, failing = collections.Counter(), []
    t0 = time.perf_counter()
    try:
        for i, a in enumerate(actions):
            env.reset(seed=i)
            try:
                env.step({"design": a})
            except DesignError as exc:
                outcomes[f"refused: {str(exc)[:70]}"] += 1
                continue
            design = Design(task, "panda", space.name, tuple(a), space.decode(a).params, env.spec_obj)
            try:
                checked, _ = build_and_check(design, options)
            except FabError as exc:
                outcomes[f"{type(exc).__name__}: {str(exc)[:70]}"] += 1
                failing.append((i, str(exc)))
                continue
            failures = sorted({c.name for _, c in checked.failures()})
            outcomes["passed" if not failures else "failed: " + ", ".join(failures)] += 1
            if failures:
                failing.append((i, [c.where for _, c in checked.failures()]))
    finally:
        env.close()
    return outcomes, failing, (time.perf_counter() - t0) / len(actions)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--designs", type=int, default=300)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--tasks", nargs="+", choices=TASKS, default=list(TASKS))
    args = parser.parse_args()
    print(f"machine: {describe()}")
    space = get_design_space("chain")
    actions = np.random.default_rng(args.seed).uniform(-1.0, 1.0, (args.designs, space.dim))
    for task in args.tasks:
        outcomes, failing, seconds = run_task(task, actions, FabOptions())
        summary = ", ".join(f"{n} {what}" for what, n in outcomes.most_common())
        print(f"{task}: {args.designs} designs, {seconds:.2f} s each: {summary}", flush=True)
        for i, reason in failing[:5]:
            print(f"  design {i}: {reason}")


if __name__ == "__main__":
    main()
