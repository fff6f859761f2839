"""How much a trained run's deterministic evaluation undersells it: mean actions against sampled ones.

    python docs/notes/probes/policy_noise.py RUN [--episodes 20]

On the run's evaluation episodes (learn.training.evaluate.evaluation_jobs) it plays the final policy four
ways: the learned design with mean actions (what `learn eval` reports), the learned design with
actions sampled at the policy's learned std, designs drawn around the learned one at the design
Gaussian's std with mean actions, and mean actions from other episode seeds (1000 + i).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import torch

from learn.runs import folder as runs
from learn.sim.envs import AdaptationEnv
from learn.training.agent import Agent
from learn.training.evaluate import evaluation_jobs, learned_design_action
from learn.training.rollouts import EpisodeJob, run_episode


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("--episodes", type=int, default=20)
    args = parser.parse_args()
    torch.set_num_threads(1)
    try:
        cfg = runs.load_config(args.run)
        env = AdaptationEnv(cfg.env)
        agent = Agent(cfg, env.obs_dim)
        runs.load_policy(args.run, agent)
        action = learned_design_action(args.run, cfg)
    except runs.RunError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    jobs = evaluation_jobs(cfg, action, args.episodes)
    n = args.episodes

    def wins(episodes) -> str:
        return f"{sum(run_episode(env, agent.control, job).success for job in episodes)}/{n}"

    print(f"{args.run.name}, {n} evaluation episodes")
    print(f"  learned design, mean actions:       {wins(jobs)}")
    print(f"  learned design, sampled actions:    "
          f"{wins(EpisodeJob(j.design_action, j.env_seed, i, False) for i, j in enumerate(jobs))}"
          f"  (std {float(agent.control.log_std.detach().exp().mean()):.3f})")
    if agent.learns_design:
        design_std = float(agent.design.log_std.detach().exp().mean())
        rng = np.random.default_rng(0)
        drawn = (EpisodeJob(action + design_std * rng.standard_normal(action.shape), j.env_seed, 0, True)
                 for j in jobs)
        print(f"  designs drawn at std {design_std:.3f}, mean actions: {wins(drawn)}")
    print(f"  learned design, mean actions, seeds 1000+: "
          f"{wins(EpisodeJob(action, 1000 + i, i, True) for i in range(n))}")
    env.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
