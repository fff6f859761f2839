"""PPO over the dual MDP (paper III-A, III-B "Reinforcement learning"), in one readable pass.

Order: rollout batch -> GAE -> losses and update -> `train`. The configuration and its presets
are `learn.runs.config`, the networks `learn.training.agent`.

Each episode is one design step (a_D ~ N(mu_D, sigma_D), reward r_D: 0, or minus the print's
price when the environment's `cost` is set) followed by up to 40 control
steps (a_C ~ pi_C(. | s), s includes a_D). One iteration collects `episodes_per_iter` whole
episodes with the current policies; then, from the same rollouts,
- the control actor-critic is updated with the clipped surrogate and GAE advantages;
- the design Gaussian is updated with the clipped surrogate too, on one sample per episode whose
  advantage is the episode's return (r_D plus the discounted sum of the control rewards, gamma^0
  for the first) minus a learned scalar baseline.
Episodes end at the 40-step limit; the observation carries t / 5 s, so the limit is part of the
MDP and the value after the last step is 0 (no bootstrap). Rewards are multiplied by
`reward_scale` for the values and advantages; reported returns are unscaled.

With `cfg.demo` the control actor (and critic) start as a clone of scripted demonstrations
(`learn.training.demo_start`); their steps count as training steps.

Methods (paper IV-B): "ours" learns the design; "random" draws one design uniformly from the
design space (from the run seed) and keeps it; design space "none" has no design policy at all.

Reproducibility: every random number is derived from (seed, stream, counter): episode seeds from
the global episode index, the design noise and the minibatch order from the iteration. So a run
is the same whatever the process timing, and a resumed run (weights, optimiser state and counters
from the checkpoint, fresh envs as at every checkpoint) ends exactly where an uninterrupted run ends.
"""

from __future__ import annotations

import dataclasses
import json
import sys
import time
from collections.abc import Callable
from contextlib import closing
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import numpy as np
import torch
from torch import nn

from learn.common.interrupt import TrainingStopped
from learn.common.progress import progress_bar
from learn.common.seeds import STREAM_DESIGN, STREAM_ENV, STREAM_INIT, STREAM_MINIBATCH, STREAM_NOISE, derive_seed
from learn.design.design_file import write_design
from learn.design.params import Params
from learn.design.print_cost import annealed_budget_min, start_within_objective
from learn.design.print_estimate import estimate
from learn.design.spaces import get_design_space
from learn.objects.catalogue import load_object
from learn.runs import folder as runs
from learn.runs.config import ConfigError, PPOConfig, TrainConfig
from learn.runs.metrics import design_columns, plot_curve, write_metrics
from learn.runs.metrics_board import check_boards, metrics_board
from learn.sim.envs import AdaptationEnv
from learn.training.agent import Agent
from learn.training.demo_start import record_demonstrations, seed_from_demonstrations, start_at_demo_design
from learn.training.rollouts import ConfigEnvFactory, EpisodeJob, EpisodePool, EpisodeRecord, episode_return


# ---------------------------------------------------------------------------------------- rollout batch
class Batch(NamedTuple):
    """One iteration's rollouts, control steps as (T, N, ...) with T = 40 steps, N = episodes."""

    obs: torch.Tensor  # (T, N, obs_dim)
    actions: torch.Tensor  # (T, N, 7)
    logprobs: torch.Tensor  # (T, N)
    values: torch.Tensor  # (T, N) scaled reward units
    rewards: torch.Tensor  # (T, N) scaled
    dones: torch.Tensor  # (T, N) 1 at an episode's last step and on the padding after it
    mask: torch.Tensor  # (T, N) 1 on real steps, 0 on padding
    design_actions: torch.Tensor  # (N, d)
    design_logprobs: torch.Tensor  # (N,)
    design_returns: torch.Tensor  # (N,) discounted control return of each episode, scaled


def make_batch(records: list[EpisodeRecord], design_actions: np.ndarray, design_logprobs: np.ndarray,
               horizon: int, obs_dim: int, cfg: PPOConfig) -> Batch:
    n = len(records)
    obs = np.zeros((horizon, n, obs_dim), np.float32)
    actions = np.zeros((horizon, n, 7), np.float32)
    logprobs, values, rewards = (np.zeros((horizon, n), np.float32) for _ in range(3))
    dones = np.ones((horizon, n), np.float32)
    mask = np.zeros((horizon, n), np.float32)
    design_returns = np.zeros(n, np.float64)
    for i, rec in enumerate(records):
        t = len(rec.rewards)
        obs[:t, i], actions[:t, i] = rec.obs, rec.actions
        logprobs[:t, i], values[:t, i] = rec.logprobs, rec.values
        rewards[:t, i] = rec.rewards * cfg.reward_scale
        dones[: max(t - 1, 0), i] = 0.0
        mask[:t, i] = 1.0
        design_returns[i] = episode_return(rec, cfg.invalid_design_return, cfg.gamma) * cfg.reward_scale
    as_t = torch.as_tensor
    return Batch(as_t(obs), as_t(actions), as_t(logprobs), as_t(values), as_t(rewards), as_t(dones),
                 as_t(mask), as_t(design_actions, dtype=torch.float32),
                 as_t(design_logprobs, dtype=torch.float32), as_t(design_returns, dtype=torch.float32))


# ---------------------------------------------------------------------------------------- GAE
def compute_gae(rewards: torch.Tensor, values: torch.Tensor, dones: torch.Tensor, last_values: torch.Tensor,
                gamma: float, gae_lambda: float) -> tuple[torch.Tensor, torch.Tensor]:
    """Generalised advantage estimates and returns, both (T, N).

    rewards, values, dones: (T, N); dones[t] = 1 if the episode ended at step t (nothing is
    bootstrapped from t + 1); last_values (N,): V(s_T) for columns still running after step T - 1.
    """
    horizon = rewards.shape[0]
    advantages = torch.zeros_like(rewards)
    running = torch.zeros_like(last_values)
    for t in reversed(range(horizon)):
        next_values = last_values if t == horizon - 1 else values[t + 1]
        not_done = 1.0 - dones[t]
        delta = rewards[t] + gamma * next_values * not_done - values[t]
        running = delta + gamma * gae_lambda * not_done * running
        advantages[t] = running
    return advantages, advantages + values


# ---------------------------------------------------------------------------------------- update
def clipped_surrogate(new_logprob, old_logprob, advantages, clip_coef: float):
    """PPO's clipped policy loss (to minimise) and the approximate KL (k3 estimator)."""
    log_ratio = new_logprob - old_logprob
    ratio = log_ratio.exp()
    loss = -torch.min(ratio * advantages, ratio.clamp(1 - clip_coef, 1 + clip_coef) * advantages).mean()
    approx_kl = ((ratio - 1) - log_ratio).mean()
    return loss, approx_kl


def normalise(x: torch.Tensor) -> torch.Tensor:
    return (x - x.mean()) / (x.std() + 1e-8) if x.numel() > 1 else x - x.mean()


@dataclass(frozen=True)
class CloningTerm:
    """Demonstrations the actor's mean is pulled toward in every minibatch, with this iteration's weight."""

    observations: torch.Tensor  # (n, obs_dim)
    actions: torch.Tensor  # (n, 7)
    weight: float


def ppo_update(agent: Agent, optimizer: torch.optim.Optimizer, batch: Batch, cfg: PPOConfig,
               rng: np.random.Generator, update_design: bool = True,
               cloning: CloningTerm | None = None, update_actor: bool = True) -> dict[str, float]:
    """PPO's epochs over the batch: the control critic and (if `update_actor`) actor by minibatches
    (plus `cloning`'s regression on a minibatch of demonstrations, if given), the design Gaussian (when
    the agent learns one and `update_design`) by one full-batch step per epoch."""
    advantages, returns = compute_gae(batch.rewards, batch.values, batch.dones,
                                      torch.zeros(batch.rewards.shape[1]), cfg.gamma, cfg.gae_lambda)
    valid = batch.mask.reshape(-1) > 0
    b_obs = batch.obs.reshape(-1, batch.obs.shape[-1])[valid]
    b_actions = batch.actions.reshape(-1, batch.actions.shape[-1])[valid]
    b_logprobs, b_adv, b_returns = (x.reshape(-1)[valid] for x in (batch.logprobs, advantages, returns))
    n = b_obs.shape[0]
    update_design = update_design and agent.learns_design
    design_adv = None
    if update_design:
        design_adv = batch.design_returns - agent.design.baseline.detach()
        design_adv = normalise(design_adv) if cfg.norm_adv else design_adv
    stats: dict[str, list[float]] = {k: [] for k in ("policy_loss", "value_loss", "entropy", "approx_kl",
                                                      "clipfrac", "design_loss", "design_kl")}
    control_params = [*agent.control.actor.parameters(), agent.control.log_std]
    for _ in range(cfg.update_epochs):
        order = torch.as_tensor(rng.permutation(n))
        for start in range(0, n, cfg.minibatch_size):
            idx = order[start:start + cfg.minibatch_size]
            new_logprob, entropy, new_value = agent.control.evaluate(b_obs[idx], b_actions[idx])
            adv = normalise(b_adv[idx]) if cfg.norm_adv else b_adv[idx]
            pg_loss, approx_kl = clipped_surrogate(new_logprob, b_logprobs[idx], adv, cfg.clip_coef)
            v_loss = 0.5 * ((new_value - b_returns[idx]) ** 2).mean()
            loss = pg_loss - cfg.ent_coef * entropy.mean() + v_loss if update_actor else v_loss
            if cloning is not None and update_actor:
                demo_idx = torch.as_tensor(rng.integers(0, len(cloning.actions), len(idx)))
                demo_mean = agent.control.actor(cloning.observations[demo_idx])
                bc_loss = ((demo_mean - cloning.actions[demo_idx]) ** 2).mean()
                loss = loss + cloning.weight * bc_loss
                stats.setdefault("bc_loss", []).append(bc_loss.item())
            optimizer.zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_(control_params, cfg.max_grad_norm)
            nn.utils.clip_grad_norm_(agent.control.critic.parameters(), cfg.max_grad_norm)
            optimizer.step()
            ratio = (new_logprob - b_logprobs[idx]).exp()
            stats["clipfrac"].append(float(((ratio - 1).abs() > cfg.clip_coef).float().mean()))
            stats["policy_loss"].append(pg_loss.item())
            stats["value_loss"].append(v_loss.item())
            stats["entropy"].append(entropy.mean().item())
            stats["approx_kl"].append(approx_kl.item())
        if update_design:  # one full-batch step per epoch: N samples of a one-step bandit
            new_logprob = agent.design.log_prob(batch.design_actions)
            d_loss, d_kl = clipped_surrogate(new_logprob, batch.design_logprobs, design_adv, cfg.clip_coef)
            b_loss = 0.5 * ((agent.design.baseline - batch.design_returns) ** 2).mean()
            optimizer.zero_grad()
            (d_loss + b_loss).backward()
            nn.utils.clip_grad_norm_([agent.design.mean, agent.design.log_std], cfg.max_grad_norm)
            optimizer.step()
            stats["design_loss"].append(d_loss.item())
            stats["design_kl"].append(d_kl.item())
        if cfg.target_kl is not None and stats["approx_kl"] and stats["approx_kl"][-1] > cfg.target_kl:
            break
    return {k: float(np.mean(v)) if v else 0.0 for k, v in stats.items()}


# ---------------------------------------------------------------------------------------- training
@dataclass
class TrainState:
    """Everything a checkpoint restores besides the weights and the optimiser."""

    iteration: int = 0
    env_steps: int = 0
    episodes: int = 0
    last_checkpoint_steps: int = 0
    metrics: list[dict] = field(default_factory=list)

    def log(self, run_dir: Path, row: dict, steps: int, bar, board) -> None:
        """Append an iteration's metrics row, rewrite metrics.csv, add the row to the `board`
        (TensorBoard, W&B: `learn.runs.metrics_board`) and move the progress bar on."""
        self.metrics.append(row)
        write_metrics(run_dir, self.metrics)
        board.add(row)
        bar.update(steps, row)

    def take_checkpoint(self, every_steps: int, total_steps: int) -> bool:
        """Is a checkpoint due (every `every_steps`, and at the end)? If so, it counts as taken."""
        if self.env_steps - self.last_checkpoint_steps < every_steps and self.env_steps < total_steps:
            return False
        self.last_checkpoint_steps = self.env_steps
        return True


def design_summary(agent: Agent, cfg: TrainConfig) -> tuple[np.ndarray, Params]:
    """The deterministic design of `agent`: its clipped action (d,) and its parameters."""
    space = get_design_space(cfg.env.design_space)
    decoded = space.decode(agent.design_mean()[: space.dim])
    return decoded.action, decoded.params


def budget_start(cfg: TrainConfig, start: np.ndarray) -> np.ndarray:
    """Where a budgeted design starts (see `learn.design.print_cost.start_within_objective`); ConfigError
    when no design of the space meets the budgets."""
    try:
        return start_within_objective(get_design_space(cfg.env.design_space), load_object(cfg.env.task).site,
                                      cfg.env.hand, cfg.env.cost, cfg.env.cost.max_print_min, cfg.env.mass, start)
    except ValueError as exc:
        raise ConfigError(f"the design budgets: {exc}") from None


def starts_in_budget(cfg: TrainConfig) -> bool:
    """Does this run's design start inside its budgets (a fixed budget; an annealed one starts loose)?"""
    cost = cfg.env.cost
    budgeted = cost.max_print_min > 0.0 or cost.max_grams > 0.0 or cost.min_safety_factor > 0.0
    return budgeted and cfg.ppo.design_start_in_budget and cost.budget_anneal_steps <= 0


def anneal_start_min(cfg: TrainConfig, agent: Agent) -> float:
    """The estimated print time of the design an annealed budget starts from (`agent`'s initial design
    mean: called before a checkpoint is loaded, so a resumed run anneals as it did); 0 without annealing."""
    if cfg.env.cost.budget_anneal_steps <= 0:
        return 0.0
    if not agent.learns_design:
        raise ConfigError("an annealed print budget needs a learned design (method ours, a design space)")
    _, params = design_summary(agent, cfg)
    return estimate(params, load_object(cfg.env.task).site.kind, version=cfg.env.cost.estimator).minutes


def cloning_term(cfg: TrainConfig, demos, env_steps: int) -> CloningTerm | None:
    """The demonstrations' cloning term at this point of training (`DemoStartConfig.bc_weight`)."""
    if demos is None or cfg.demo.bc_weight <= 0.0:
        return None
    weight = cfg.demo.bc_weight * 0.5 ** (env_steps / cfg.demo.bc_halflife_steps)
    return CloningTerm(torch.as_tensor(demos.observations), torch.as_tensor(demos.actions), weight)


def collect(agent: Agent, pool: EpisodePool, cfg: TrainConfig, state: TrainState, budget_min: float | None):
    generator = torch.Generator().manual_seed(derive_seed(cfg.seed, STREAM_DESIGN, state.iteration))
    design_actions, design_logprobs = agent.sample_designs(cfg.ppo.episodes_per_iter, generator)
    jobs = [EpisodeJob(design_actions[i], derive_seed(cfg.seed, STREAM_ENV, state.episodes + i),
                       derive_seed(cfg.seed, STREAM_NOISE, state.episodes + i), False, budget_min)
            for i in range(cfg.ppo.episodes_per_iter)]
    return pool.run(agent.control, jobs), design_actions, design_logprobs


def train(cfg: TrainConfig, run_dir: Path, resume: bool = False, progress: bool = False,
          processes: bool = True, on_checkpoint: Callable[[Path], None] | None = None,
          stop: Callable[[], bool] | None = None) -> dict:
    """Train (or continue training) the run in `run_dir`; returns its final metrics row.

    Without `resume` the folder must be new or empty; with it, the folder's config and its latest
    checkpoint are used and `cfg` must equal the saved config. Raises runs.RunError otherwise.
    `on_checkpoint(run_dir)` is called after each checkpoint; an exception it raises stops the run there.
    `stop()` is asked after each iteration; when true, a checkpoint is written and TrainingStopped
    raised (`learn.common.interrupt`). That checkpoint leaves the schedule of the others as it was, so a run
    stopped and resumed is the run that was never stopped.
    """
    cfg.validate()
    check_boards(cfg)  # a missing wandb package is said before any folder is written
    torch.set_num_threads(1)  # the workers use the cores; one thread also keeps updates reproducible
    run_dir = Path(run_dir)
    probe = AdaptationEnv(cfg.env)
    obs_dim, horizon = probe.obs_dim, cfg.env.control_steps
    probe.close()
    torch.manual_seed(derive_seed(cfg.seed, STREAM_INIT))  # the network initialisation
    agent = Agent(cfg, obs_dim)
    annealing = cfg.env.cost.budget_anneal_steps > 0
    if not resume and agent.learns_design and starts_in_budget(cfg):
        agent.start_design_at(budget_start(cfg, agent.design_mean()))
    state = TrainState()
    demos = None
    if cfg.demo.active and not resume:
        if progress:
            print(f"recording {cfg.demo.episodes} scripted demonstrations to clone ...", file=sys.stderr)
        demos = seed_from_demonstrations(cfg, agent)
        if progress:
            print(f"control actor cloned from {demos.episodes} demonstrations ({demos.successes} successful, "
                  f"{demos.steps} steps)", file=sys.stderr)
        state.env_steps = demos.steps  # the robot took them: they count
    elif cfg.demo.bc_weight > 0.0:  # resuming: the same demonstrations again (a pure function of the seed)
        demos = record_demonstrations(cfg, start_at_demo_design(cfg, agent))
    runs.prepare_run_dir(run_dir, cfg, resume)  # after the demonstrations: a run they cannot start leaves no folder
    start_min = anneal_start_min(cfg, agent)
    optimizer = agent.make_optimizer(cfg.ppo)
    if resume:
        state = TrainState(**runs.load_checkpoint(runs.latest_checkpoint(run_dir), agent, optimizer))
    bar = progress_bar(cfg.total_steps, state.env_steps, progress, cfg.ppo.episodes_per_iter * horizon,
                       f"{cfg.ppo.episodes_per_iter} episodes")
    board = metrics_board(run_dir, cfg, state.env_steps if resume else None)
    t_start = time.time() - (state.metrics[-1]["time/wall_s"] if state.metrics else 0.0)
    with EpisodePool(ConfigEnvFactory(cfg.env), agent.spec, cfg.num_envs, processes) as pool, closing(board), \
            closing(bar):
        while state.env_steps < cfg.total_steps:
            t_iter = time.time()
            budget_min = annealed_budget_min(cfg.env.cost, start_min, state.env_steps) if annealing else None
            records, design_actions, design_logprobs = collect(agent, pool, cfg, state, budget_min)
            batch = make_batch(records, design_actions, design_logprobs, horizon, obs_dim, cfg.ppo)
            rng = np.random.default_rng(derive_seed(cfg.seed, STREAM_MINIBATCH, state.iteration))
            losses = ppo_update(agent, optimizer, batch, cfg.ppo, rng,
                                update_design=state.env_steps >= cfg.demo.hold_design_steps,
                                cloning=cloning_term(cfg, demos, state.env_steps),
                                update_actor=state.env_steps >= cfg.demo.critic_warmup_steps)
            steps = int(batch.mask.sum())
            state.iteration += 1
            state.env_steps += steps
            state.episodes += len(records)
            row = metrics_row(agent, cfg, state, records, losses, steps / (time.time() - t_iter),
                              time.time() - t_start, budget_min)
            state.log(run_dir, row, steps, bar, board)
            due = state.take_checkpoint(cfg.ppo.checkpoint_every, cfg.total_steps)
            stopping = stop is not None and state.env_steps < cfg.total_steps and stop()
            if due or stopping:
                path = runs.save_checkpoint(run_dir, state.env_steps, agent, optimizer, dataclasses.asdict(state))
                action, params = design_summary(agent, cfg)
                write_design(run_dir, cfg.env.task, cfg.env.hand, params, action)
                plot_curve(run_dir, state.metrics)
                if on_checkpoint is not None:
                    on_checkpoint(run_dir)
                if stopping:
                    raise TrainingStopped(run_dir, state.env_steps, path)
                pool.rebuild()  # the next segment starts from fresh envs, as after a resume
    runs.save_policy(run_dir, agent, cfg)
    return state.metrics[-1] if state.metrics else {}


def metrics_row(agent: Agent, cfg: TrainConfig, state: TrainState, records: list[EpisodeRecord],
                losses: dict, sps: float, wall_s: float, budget_min: float | None = None) -> dict:
    action, params = design_summary(agent, cfg)
    row = {
        "iteration": state.iteration, "env_steps": state.env_steps, "episodes": state.episodes,
        "charts/episode_return": float(np.mean([r.rewards.sum() for r in records])),
        "charts/success_rate": float(np.mean([r.success for r in records])),
        "charts/holding_rate": float(np.mean([r.held for r in records])),
        "charts/episode_length": float(np.mean([len(r.rewards) for r in records])),
        "design/action": json.dumps([round(float(a), 6) for a in action]),
        **design_columns(params),
        "design/std": agent.design.log_std.exp().mean().item() if agent.learns_design else 0.0,
        "design/refused": int(sum(r.design_error is not None for r in records)),
        **({} if budget_min is None else {"cost/budget_min": round(budget_min, 3)}),
        "charts/control_std": agent.control.log_std.exp().mean().item(),
    }
    row.update({f"losses/{k}": v for k, v in losses.items()})
    row.update({"time/sps": round(sps, 2), "time/wall_s": round(wall_s, 2)})
    return row
