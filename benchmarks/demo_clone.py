"""How good is a demonstration-seeded start before PPO? (learn.training.demo_start)

Records the demonstrations a run would clone (its seed, design and DemoStartConfig), clones them
into a fresh agent and prints the clone's success in deterministic episodes and in stochastic ones
at a few exploration stds, on evaluation seeds (learn.training.evaluate.evaluation_jobs).

    python benchmarks/demo_clone.py --task bucket --hand barrett --design primitive --noise 0.6
    python benchmarks/demo_clone.py --task box --design chain --noise 0.2 --seed 2
    python benchmarks/demo_clone.py --task bucket --hand barrett --demos 96 --design-stds 0,0.1,0.3

--design-stds also plays the deterministic clone with designs drawn around its own (one generator,
seed 1, for all the stds in the order given): a clone knows the script's design only.
"""

from __future__ import annotations

import math
import time

import click
import numpy as np
import torch

from learn.runs.config import DemoStartConfig, make_config
from learn.sim.envs import AdaptationEnv
from learn.training.agent import Agent
from learn.training.demo_start import clone, record_demonstrations, start_at_demo_design
from learn.training.evaluate import evaluation_jobs
from learn.training.rollouts import EpisodeJob, run_episode


@click.command()
@click.option("--task", default="bucket")
@click.option("--hand", default="panda")
@click.option("--design", default="primitive")
@click.option("--seed", default=0, show_default=True)
@click.option("--demos", default=48, show_default=True)
@click.option("--noise", default=0.6, show_default=True)
@click.option("--episodes", default=20, show_default=True)
@click.option("--stds", default="0.1,0.3", show_default=True, help="exploration stds to try")
@click.option("--design-stds", default="", help="design stds to draw designs at, deterministic control")
def main(task, hand, design, seed, demos, noise, episodes, stds, design_stds):
    torch.set_num_threads(1)
    cfg = make_config(task, hand, design, seed=seed, demo=DemoStartConfig(episodes=demos, noise=noise))
    env = AdaptationEnv(cfg.env)
    torch.manual_seed(0)
    agent = Agent(cfg, env.obs_dim)
    t0 = time.time()
    action = start_at_demo_design(cfg, agent)
    recorded = record_demonstrations(cfg, action)
    error = clone(agent, recorded, cfg.demo.epochs, cfg.seed)
    print(f"{task}-{hand}-{design}, seed {seed}: {recorded.successes}/{recorded.episodes} demonstrations "
          f"successful at noise {noise:g}, {recorded.steps} steps, clone's action MSE {error:.4f} "
          f"({time.time() - t0:.0f} s)")
    jobs = evaluation_jobs(cfg, agent.design_mean(), episodes)
    wins = sum(run_episode(env, agent.control, job).success for job in jobs)
    print(f"  deterministic: {wins}/{episodes}")
    for std in (float(s) for s in stds.split(",")):
        with torch.no_grad():
            agent.control.log_std.fill_(math.log(std))
        wins = sum(run_episode(env, agent.control, EpisodeJob(j.design_action, j.env_seed, i, False)).success
                   for i, j in enumerate(jobs))
        print(f"  stochastic, std {std:g}: {wins}/{episodes}")
    rng = np.random.default_rng(1)
    for design_std in (float(s) for s in design_stds.split(",") if s):
        wins = sum(run_episode(env, agent.control, EpisodeJob(
            np.clip(j.design_action + design_std * rng.standard_normal(j.design_action.shape), -1, 1),
            j.env_seed, 0, True)).success for j in jobs)
        print(f"  designs drawn at std {design_std:g}, deterministic: {wins}/{episodes}")
    env.close()


if __name__ == "__main__":
    main()
