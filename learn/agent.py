"""The two policies of the dual MDP and their value functions (paper III-A).

- `DesignPolicy`: a state-independent diagonal Gaussian over the normalised design vector
  a_D in [-1, 1]^d (learnable mean and log-std) and a learnable scalar baseline, the value of the
  single design state. One sample per episode; the env clips it to [-1, 1].
- `ControlPolicy`: an actor MLP (tanh) giving the mean of a diagonal Gaussian with a
  state-independent log-std over a_C in R^7 (the gripper is the 7th dimension; the env closes it
  when the sample is > 0), and a separate critic MLP (tanh). The observation already contains the
  design action used, so the control policy is conditioned on the design.

Both are plain `torch.nn.Module`s so their `state_dict` travels to the rollout workers as is.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch
from torch import nn
from torch.distributions import Normal

CONTROL_DIM = 7


@dataclass(frozen=True)
class NetSpec:
    """What a worker needs to rebuild the control policy: sizes only, no weights."""

    obs_dim: int
    policy_hidden: tuple[int, ...]
    value_hidden: tuple[int, ...]
    init_std: float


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


class DesignPolicy(nn.Module):
    """N(mean, exp(log_std)^2) over a_D, plus the baseline b = V(s_D) (a scalar, scaled reward units)."""

    def __init__(self, dim: int, init_std: float, init_mean: np.ndarray | None = None):
        super().__init__()
        self.dim = dim
        mean = torch.zeros(dim) if init_mean is None else torch.as_tensor(init_mean, dtype=torch.float32)
        self.mean = nn.Parameter(mean.clone())
        self.log_std = nn.Parameter(torch.full((dim,), math.log(init_std)))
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
