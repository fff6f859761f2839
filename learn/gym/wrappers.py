"""One Box action space over the dual MDP, for libraries that take no Dict actions (Stable-Baselines3).

`AdaptationEnv` acts through Dict(design, control): one design step, then the control steps. Two
wrappers give it a single Box action (both keep the observation space, `learn.sim.observations`):

`FixedDesignEnv(env, design=None)`: the design step is taken inside `reset`, with the given design
    action (normalised, [-1, 1]^d) or, for `design=None`, one drawn uniformly from [-1, 1]^d per
    episode (a universal control policy's training distribution, the paper's Control UP); the agent
    acts only in the control steps: action Box(-1, 1, (7,)) as `AdaptationEnv`'s control entry. The
    design step's reward (the print's price, if priced) is added to the first control step's.
`FlatActionEnv(env)`: action Box(-1, 1, (d + 7,)). An episode's first step is the design step and
    reads action[:d] (the rest is ignored), every later step a control step reading action[d:]. The
    episode is the unwrapped one step for step (41 steps, the same rewards).

A design the design step refuses (a `DesignError`: not mountable, over the print-time budget, no
collision-free start) ends the episode inside `step`: terminated, the return training gives it
(`PPOConfig.invalid_design_return`, scaled by `PrintBudgetError.refusal_scale` for a budget refusal,
as `learn.training.rollouts.episode_return` does) and the reason in `info["design_error"]`. With
`raise_invalid_design=True` the DesignError is raised instead (from `reset` for FixedDesignEnv, whose
design step is there). The design-phase observation (phase flag 1) is what such a step returns.

Randomness: the uniform designs come from a generator seeded by `reset(seed=...)` on a stream of
its own (`learn.common.seeds.STREAM_FIXED_DESIGN`), so a seed gives the same designs and the same episodes,
and the environment's own start noise is drawn as without the wrapper.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np

from learn.common.seeds import STREAM_FIXED_DESIGN, derive_seed
from learn.design.params import DesignError
from learn.runs.config import PPOConfig

CONTROL_DIM = 7  # AdaptationEnv's control entry: dx, dy, dz, drx, dry, drz, grip


def refused_return(error: DesignError, invalid_design_return: float) -> float:
    """The return training gives a refused design (see `learn.training.rollouts.episode_return`)."""
    return invalid_design_return * float(getattr(error, "refusal_scale", 1.0))


def _design_box(env: gym.Env) -> gym.spaces.Box:
    space = env.action_space
    if not (isinstance(space, gym.spaces.Dict) and {"design", "control"} <= set(space.spaces)):
        raise TypeError(f"expected an AdaptationEnv (Dict action with design and control), got {space}")
    return space["design"]


class FixedDesignEnv(gym.Wrapper, gym.utils.RecordConstructorArgs):
    """The control steps of `env` with the design step taken in `reset` (see the module docstring)."""

    def __init__(self, env: gym.Env, design: np.ndarray | list[float] | None = None,
                 invalid_design_return: float = PPOConfig.invalid_design_return, raise_invalid_design: bool = False):
        gym.utils.RecordConstructorArgs.__init__(self, design=design, invalid_design_return=invalid_design_return,
                                                 raise_invalid_design=raise_invalid_design)
        gym.Wrapper.__init__(self, env)
        box = _design_box(env)
        self._design = None if design is None else self._checked_design(design, box)
        self._design_box = box
        self.invalid_design_return = float(invalid_design_return)
        self.raise_invalid_design = raise_invalid_design
        self.action_space = env.action_space["control"]
        self._design_rng = np.random.default_rng()  # until the first seeded reset
        self._refusal: tuple[np.ndarray, float, str] | None = None
        self._design_reward = 0.0

    @staticmethod
    def _checked_design(design, box: gym.spaces.Box) -> np.ndarray:
        vector = np.asarray(design, dtype=np.float64).reshape(-1)
        if vector.size == 0 and box.shape == (1,):  # the "none" space's placeholder
            vector = np.zeros(1)
        if vector.shape != box.shape:
            raise ValueError(f"design must have {box.shape[0]} values for this design space, got {vector.size}")
        return vector

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        if seed is not None:
            self._design_rng = np.random.default_rng(derive_seed(seed, STREAM_FIXED_DESIGN))
        design = self._design
        if design is None:
            design = self._design_rng.uniform(-1.0, 1.0, self._design_box.shape)
        self._refusal, self._design_reward = None, 0.0
        try:
            control_obs, reward, _, _, step_info = self.env.step({"design": design})
        except DesignError as exc:
            if self.raise_invalid_design:
                raise
            self._refusal = (obs, refused_return(exc, self.invalid_design_return), str(exc))
            return obs, {**info, "design_action": design.copy(), "design_error": str(exc)}
        self._design_reward = float(reward)
        return control_obs, {**step_info, "design_action": design.copy()}

    def step(self, action):
        if self._refusal is not None:
            obs, reward, message = self._refusal
            self._refusal = None
            return obs.copy(), reward, True, False, {"design_error": message}  # a new array, as Gymnasium asks
        obs, reward, terminated, truncated, info = self.env.step({"control": action})
        reward, self._design_reward = float(reward) + self._design_reward, 0.0
        return obs, reward, terminated, truncated, info


class FlatActionEnv(gym.Wrapper, gym.utils.RecordConstructorArgs):
    """`env` with its design and control actions in one Box (see the module docstring)."""

    def __init__(self, env: gym.Env, invalid_design_return: float = PPOConfig.invalid_design_return,
                 raise_invalid_design: bool = False):
        gym.utils.RecordConstructorArgs.__init__(self, invalid_design_return=invalid_design_return,
                                                 raise_invalid_design=raise_invalid_design)
        gym.Wrapper.__init__(self, env)
        self.design_dim = _design_box(env).shape[0]
        self.invalid_design_return = float(invalid_design_return)
        self.raise_invalid_design = raise_invalid_design
        self.action_space = gym.spaces.Box(-1.0, 1.0, (self.design_dim + CONTROL_DIM,), dtype=np.float32)
        self._design_pending = True
        self._design_obs: np.ndarray | None = None

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        self._design_pending, self._design_obs = True, obs
        return obs, info

    def step(self, action):
        vector = np.asarray(action).reshape(-1)
        if vector.shape != self.action_space.shape:
            raise ValueError(f"action must have {self.action_space.shape[0]} values, got {vector.size}")
        if not self._design_pending:
            return self.env.step({"control": vector[self.design_dim:]})
        self._design_pending = False
        try:
            return self.env.step({"design": vector[: self.design_dim]})
        except DesignError as exc:
            if self.raise_invalid_design:
                raise
            return (self._design_obs.copy(), refused_return(exc, self.invalid_design_return), True, False,
                    {"design_error": str(exc)})
