"""The two policies of the dual MDP and their value functions (paper III-A).

- `DesignPolicy`: a state-independent diagonal Gaussian over the normalised design vector
  a_D in [-1, 1]^d (learnable mean and log-std) and a learnable scalar baseline, the value of the
  single design state. One sample per episode; the env clips it to [-1, 1].
- `ControlPolicy`: an actor MLP (tanh) giving the mean of a diagonal Gaussian with a
  state-independent log-std over a_C in R^7 (the gripper is the 7th dimension; the env closes it
  when the sample is > 0), and a separate critic MLP (tanh). The observation already contains the
  design action used, so the control policy is conditioned on the design.

Both are plain `torch.nn.Module`s so their `state_dict` travels to the rollout workers as is.
`Agent` holds both for a run (what `policy.pt` stores): training updates it, evaluation and
`fab verify` load it.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import torch
from torch import nn
from torch.distributions import Normal

from learn.common.seeds import STREAM_RANDOM_DESIGN, derive_seed
from learn.design.print_cost import random_design_within
from learn.design.spaces import get_design_space
from learn.methods.registry import METHODS
from learn.objects.catalogue import load_object, task_label
from learn.sim.observations import TIME_INDEX

if TYPE_CHECKING:  # annotations only: the configuration module pulls in the simulator
    from learn.runs.config import PPOConfig, TrainConfig

CONTROL_DIM = 7


@dataclass(frozen=True)
class NetSpec:
    """What a worker needs to rebuild the control policy: sizes only, no weights."""

    obs_dim: int
    policy_hidden: tuple[int, ...]
    value_hidden: tuple[int, ...]
    init_std: float

    def build(self) -> ControlPolicy:
        return ControlPolicy(self)


@dataclass(frozen=True)
class OpenLoopSpec:
    """An open-loop control sequence of `steps` actions (the CMA-ES baseline's policy)."""

    steps: int

    def build(self) -> OpenLoopPolicy:
        return OpenLoopPolicy(self)


def mlp(sizes: list[int], out_gain: float) -> nn.Sequential:
    """tanh MLP with orthogonal init (gain sqrt(2) inside, `out_gain` on the output layer)."""
    layers: list[nn.Module] = []
    for i in range(len(sizes) - 1):
        linear = nn.Linear(sizes[i], sizes[i + 1])
        last = i == len(sizes) - 2
        nn.init.orthogonal_(linear.weight, out_gain if last else math.sqrt(2.0))
        nn.init.zeros_(linear.bias)
        layers.append(linear)
        if not last:
            layers.append(nn.Tanh())
    return nn.Sequential(*layers)


class ControlPolicy(nn.Module):
    def __init__(self, spec: NetSpec):
        super().__init__()
        self.spec = spec
        self.actor = mlp([spec.obs_dim, *spec.policy_hidden, CONTROL_DIM], out_gain=0.01)
        self.critic = mlp([spec.obs_dim, *spec.value_hidden, 1], out_gain=1.0)
        self.log_std = nn.Parameter(torch.full((CONTROL_DIM,), math.log(spec.init_std)))

    def value(self, obs: torch.Tensor) -> torch.Tensor:
        return self.critic(obs).squeeze(-1)

    def distribution(self, obs: torch.Tensor) -> Normal:
        mean = self.actor(obs)
        return Normal(mean, self.log_std.expand_as(mean).exp())

    def evaluate(self, obs: torch.Tensor, actions: torch.Tensor):
        """Log-probabilities (n,), entropies (n,) and values (n,) of a batch of (obs, action) pairs."""
        dist = self.distribution(obs)
        return dist.log_prob(actions).sum(-1), dist.entropy().sum(-1), self.value(obs)

    @torch.no_grad()
    def act(self, obs: np.ndarray, generator: torch.Generator | None, deterministic: bool):
        """One action for one observation: (action (7,), log-prob, value) as numpy / floats."""
        x = torch.as_tensor(obs, dtype=torch.float32).unsqueeze(0)
        dist = self.distribution(x)
        if deterministic:
            action = dist.mean
        else:
            action = dist.mean + dist.stddev * torch.randn(dist.mean.shape, generator=generator)
        return action[0].numpy(), float(dist.log_prob(action).sum()), float(self.value(x)[0])


class OpenLoopPolicy(nn.Module):
    """The same `act` as `ControlPolicy`, but the action is a fixed sequence indexed by the episode's
    time, read from the observation (`learn.sim.observations.TIME_INDEX`): no feedback at all."""

    def __init__(self, spec: OpenLoopSpec):
        super().__init__()
        self.spec = spec
        self.register_buffer("actions", torch.zeros((spec.steps, CONTROL_DIM), dtype=torch.float64))

    @torch.no_grad()
    def act(self, obs: np.ndarray, generator: torch.Generator | None, deterministic: bool):
        step = min(int(round(float(obs[TIME_INDEX]) * self.spec.steps)), self.spec.steps - 1)
        return self.actions[step].numpy().astype(np.float32), 0.0, 0.0


class DesignPolicy(nn.Module):
    """N(mean, exp(log_std)^2) over a_D, plus the baseline b = V(s_D) (a scalar, scaled reward units)."""

    def __init__(self, dim: int, init_std: float | np.ndarray, init_mean: np.ndarray | None = None):
        """`init_std`: one standard deviation for every entry, or (dim,) of them."""
        super().__init__()
        self.dim = dim
        mean = torch.zeros(dim) if init_mean is None else torch.as_tensor(init_mean, dtype=torch.float32)
        self.mean = nn.Parameter(mean.clone())
        std = torch.as_tensor(np.broadcast_to(np.asarray(init_std, dtype=np.float64), (dim,)).copy())
        self.log_std = nn.Parameter(std.log().to(torch.float32))
        self.baseline = nn.Parameter(torch.zeros(()))

    def distribution(self) -> Normal:
        return Normal(self.mean, self.log_std.exp())

    def log_prob(self, actions: torch.Tensor) -> torch.Tensor:
        """(n,) log-probabilities of (n, d) design actions."""
        return self.distribution().log_prob(actions).sum(-1)

    @torch.no_grad()
    def sample(self, n: int, generator: torch.Generator) -> tuple[np.ndarray, np.ndarray]:
        """(n, d) design actions and their (n,) log-probabilities."""
        dist = self.distribution()
        actions = self.mean + dist.stddev * torch.randn((n, self.dim), generator=generator)
        return actions.numpy().astype(np.float64), self.log_prob(actions).numpy().astype(np.float64)


def random_fixed_design(cfg: TrainConfig) -> np.ndarray:
    """The random baseline's fixed design action (`TrainConfig.random_draw`)."""
    space = get_design_space(cfg.env.design_space)
    if cfg.random_draw == "shared":
        return np.random.default_rng(derive_seed(cfg.seed, STREAM_RANDOM_DESIGN)).uniform(-1.0, 1.0, space.dim)
    env = cfg.env
    key = zlib.crc32(f"{task_label(env.task)}/{env.hand}/{env.design_space}/{env.friction:g}".encode())
    rng = np.random.default_rng(derive_seed(cfg.seed, STREAM_RANDOM_DESIGN, key))
    try:
        return random_design_within(space, load_object(env.task).site, env.hand, env.cost, env.mass, rng)
    except ValueError as exc:
        from learn.runs.config import ConfigError

        raise ConfigError(f"the random baseline: {exc}") from None


class Agent(nn.Module):
    """The control actor-critic and, for a method that learns the design (ours) in a design space, the
    design Gaussian (the method's attributes, `learn.methods.registry`, choose).

    A random design (random) is one uniform design drawn from the seed; a universal method
    (control-up) draws a new uniform design for every episode (its `design_mean` is the space's
    centre); an open-loop method (cmaes) holds the design and the actions CMA-ES found, the other
    search (up-cmaes) the design CMA-ES found for a Control UP policy (`learn.training.cmaes`)."""

    def __init__(self, cfg: TrainConfig, obs_dim: int):
        super().__init__()
        dim = get_design_space(cfg.env.design_space).dim
        method = METHODS[cfg.method]
        if method.open_loop:  # CMA-ES searches a design and an open-loop action sequence
            # (up-cmaes searches a design only, for a pre-trained Control UP policy: a NetSpec)
            self.spec = OpenLoopSpec(cfg.env.control_steps)
        else:
            self.spec = NetSpec(obs_dim, tuple(cfg.ppo.policy_hidden), tuple(cfg.ppo.value_hidden),
                                cfg.ppo.init_std)
        self.control = self.spec.build()
        self.learns_design = method.learns_design and dim > 0
        # Control UP (the paper's universal policy): a new uniform design every episode, none learned.
        self.universal = method.universal and dim > 0
        self.design_dim = dim
        self.design = None
        if self.learns_design:
            space = get_design_space(cfg.env.design_space)
            if cfg.ppo.design_init_centre:  # mesh run folders from before the mesh space had its own start
                self.design = DesignPolicy(dim, cfg.ppo.design_init_std)
            else:
                self.design = DesignPolicy(dim, cfg.ppo.design_init_std * space.initial_spread(),
                                           space.initial_action())
        fixed = np.zeros(max(dim, 1))
        if method.random_design and dim > 0:
            fixed = random_fixed_design(cfg)
        self.register_buffer("fixed_design", torch.as_tensor(fixed, dtype=torch.float64))

    def start_design_at(self, action: np.ndarray, std: float | None = None) -> None:
        """Move the design Gaussian's mean before training starts (and set its spread, if `std` is given)."""
        with torch.no_grad():
            self.design.mean.copy_(torch.as_tensor(action, dtype=torch.float32))
            if std is not None:
                self.design.log_std.fill_(math.log(std))

    def design_mean(self) -> np.ndarray:
        """The deterministic design action (unclipped; the design space clips)."""
        if self.learns_design:
            return self.design.mean.detach().numpy().astype(np.float64)
        return self.fixed_design.numpy().copy()

    def sample_designs(self, n: int, generator: torch.Generator) -> tuple[np.ndarray, np.ndarray]:
        if self.learns_design:
            return self.design.sample(n, generator)
        if self.universal:
            uniform = 2.0 * torch.rand((n, self.design_dim), generator=generator, dtype=torch.float64) - 1.0
            return uniform.numpy(), np.zeros(n)
        return np.repeat(self.fixed_design.numpy()[None], n, axis=0), np.zeros(n)

    def make_optimizer(self, cfg: PPOConfig) -> torch.optim.Adam:
        groups = [
            {"params": [*self.control.actor.parameters(), self.control.log_std], "lr": cfg.policy_lr},
            {"params": list(self.control.critic.parameters()), "lr": cfg.value_lr},
        ]
        if self.learns_design:
            groups.append({"params": [self.design.mean, self.design.log_std], "lr": cfg.design_lr})
            groups.append({"params": [self.design.baseline], "lr": cfg.value_lr})
        return torch.optim.Adam(groups, eps=1e-5)
