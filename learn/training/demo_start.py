"""A demonstration-seeded start: PPO's control actor cloned from scripted demonstrations.

Some (task, hand) pairs never find a first success by exploration: the Barrett hand on the bucket closes
early, arrives with closed fingers and never moves the bail
(docs/notes/barrett-bucket-demonstrations.md). The scripts of `learn.sim.demos` solve them, so the actor
starts as their clone (behaviour cloning, a mean-squared regression of the actor's mean onto the
script's actions) and the critic starts from the demonstrations' discounted returns; then PPO trains as
usual, design included.

The demonstrations are executed with noise on the arm (`DemoStartConfig.noise`) while the script's
clean action is recorded: the clone then knows how to come back from the states its own errors lead
to (DART). Their environment steps count as training steps: a run's x-axis holds every step the
robot took.

Deterministic for a seed: the episodes' resets and noise come from `learn.common.seeds` streams, the
regression's minibatch order from a torch generator seeded from the run seed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch

from learn.common.seeds import STREAM_DEMO, STREAM_DEMO_NOISE, derive_seed
from learn.design.print_cost import DesignRefusal, check_design
from learn.design.spaces import get_design_space
from learn.objects.catalogue import load_object
from learn.runs.config import ConfigError, TrainConfig
from learn.sim.demos import DEMO_DESIGNS, PRACTICAL_DEMO_DESIGNS, run_demo
from learn.sim.envs import AdaptationEnv
from learn.training.agent import Agent

LEARNING_RATE = 1e-3  # Adam, actor and critic; the cloning is a small supervised problem
MINIBATCH = 128  # (observation, action) pairs


@dataclass(frozen=True)
class Demonstrations:
    observations: np.ndarray  # (n, obs_dim)
    actions: np.ndarray  # (n, 7) the script's actions
    returns: np.ndarray  # (n,) discounted return from each step on, scaled reward units
    episodes: int
    successes: int

    @property
    def steps(self) -> int:
        return len(self.actions)


def start_at_demo_design(cfg: TrainConfig, agent: Agent) -> np.ndarray:
    """Move `agent`'s design Gaussian to the script's own adaptation (with `cfg.demo.design_std` as its
    spread, if set) when the run learns in the script's design space and its objective accepts that
    design (else to the script's design inside the practical budgets, `PRACTICAL_DEMO_DESIGNS`), and
    return the design the demonstrations hold (that one, else the run's start design)."""
    candidates = [DEMO_DESIGNS.get(cfg.env.task), PRACTICAL_DEMO_DESIGNS.get((cfg.env.task, cfg.env.hand))]
    for space_name, params in (c for c in candidates if c is not None):
        if agent.learns_design and cfg.env.design_space == space_name and _within_objective(cfg, params):
            action = get_design_space(space_name).encode(params)
            agent.start_design_at(action, cfg.demo.design_std or None)
            return action
    return agent.design_mean()


def _within_objective(cfg: TrainConfig, params) -> bool:
    """Does the objective accept the script's design (else the run keeps the start inside its budgets)?"""
    env = cfg.env
    try:
        check_design(params, load_object(env.task).site, env.hand, env.cost, env.cost.max_print_min, env.mass)
    except DesignRefusal:
        return False
    return True


def record_demonstrations(cfg: TrainConfig, design_action: np.ndarray) -> Demonstrations:
    """`cfg.demo.episodes` noisy scripted episodes; ConfigError if none of them succeeds (the script
    cannot handle this design, and a clone of its failures would teach nothing)."""
    env = AdaptationEnv(cfg.env)
    obs, actions, returns, successes = [], [], [], 0
    try:
        for i in range(cfg.demo.episodes):
            result = run_demo(env, design_action, seed=derive_seed(cfg.seed, STREAM_DEMO, i),
                              noise_std=cfg.demo.noise, noise_seed=derive_seed(cfg.seed, STREAM_DEMO_NOISE, i))
            obs.append(result.observations)
            actions.append(result.actions)
            returns.append(discounted_returns(result.rewards * cfg.ppo.reward_scale, cfg.ppo.gamma))
            successes += result.success
    finally:
        env.close()
    if successes == 0:
        raise ConfigError(f"none of {cfg.demo.episodes} scripted {cfg.env.task} demonstrations with the "
                          f"{cfg.env.hand} hand succeeded with this design (noise {cfg.demo.noise:g}): "
                          "nothing to start from")
    return Demonstrations(np.concatenate(obs), np.concatenate(actions), np.concatenate(returns),
                          cfg.demo.episodes, successes)


def discounted_returns(rewards: np.ndarray, gamma: float) -> np.ndarray:
    out = np.zeros(len(rewards), np.float32)
    running = 0.0
    for t in range(len(rewards) - 1, -1, -1):
        running = rewards[t] + gamma * running
        out[t] = running
    return out


def clone(agent: Agent, demos: Demonstrations, epochs: int, seed: int) -> float:
    """Fit the actor's mean to the demonstrations' actions and the critic to their returns; returns the
    final epoch's mean squared action error."""
    obs = torch.as_tensor(demos.observations)
    actions = torch.as_tensor(demos.actions)
    returns = torch.as_tensor(demos.returns)
    control = agent.control
    optimizer = torch.optim.Adam([*control.actor.parameters(), *control.critic.parameters()], lr=LEARNING_RATE)
    generator = torch.Generator().manual_seed(derive_seed(seed, STREAM_DEMO))
    action_error = float("nan")
    for _ in range(epochs):
        order = torch.randperm(len(obs), generator=generator)
        errors = []
        for start in range(0, len(obs), MINIBATCH):
            idx = order[start:start + MINIBATCH]
            action_loss = ((control.actor(obs[idx]) - actions[idx]) ** 2).mean()
            value_loss = ((control.value(obs[idx]) - returns[idx]) ** 2).mean()
            optimizer.zero_grad()
            (action_loss + value_loss).backward()
            optimizer.step()
            errors.append(action_loss.item() * len(idx))
        action_error = sum(errors) / len(obs)
    return action_error


def seed_from_demonstrations(cfg: TrainConfig, agent: Agent) -> Demonstrations:
    """Record the demonstrations and clone them into `agent` (before PPO's optimiser is built)."""
    demos = record_demonstrations(cfg, start_at_demo_design(cfg, agent))
    clone(agent, demos, cfg.demo.epochs, cfg.seed)
    if cfg.demo.control_std > 0.0:
        with torch.no_grad():
            agent.control.log_std.fill_(math.log(cfg.demo.control_std))
    return demos
