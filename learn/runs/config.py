"""What defines a training run: `TrainConfig` (environment, method, seed, steps, PPO settings) and
the PPO presets. This is `config.json` of a run folder (`learn.runs.folder`), read by training, evaluation
and `fab verify`; it imports neither torch nor the training code.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

from learn.design.params import DesignError
from learn.design.print_cost import PRACTICAL, PrintCostConfig
from learn.methods.registry import METHODS
from learn.objects.catalogue import ObjectError
from learn.sim.demos import TASK_MOTIONS, has_demonstration
from learn.sim.envs import EnvConfig
from learn.sim.hands import HandError


class ConfigError(ValueError):
    """A configuration value out of its range or not one of its choices."""


@dataclass(frozen=True)
class PPOConfig:
    policy_hidden: tuple[int, ...] = (128, 128)
    """hidden layer sizes of the control actor (tanh)"""
    value_hidden: tuple[int, ...] = (128, 128)
    """hidden layer sizes of the control critic (tanh)"""
    init_std: float = 0.3
    """initial standard deviation of the control Gaussian (state-independent, learned)"""
    design_init_std: float = 0.3
    """initial standard deviation of the design Gaussian, in normalised design units (times the
    design space's `initial_spread` per entry)"""
    design_init_centre: bool = False
    """start the design Gaussian at the centre of [-1, 1]^d with `design_init_std` on every entry,
    instead of at the design space's `initial_action` and `initial_spread` (they differ for meshes
    only); mesh run folders written before the mesh space had a start of its own load with it on"""
    design_start_in_budget: bool = True
    """under a print-time budget, start the design Gaussian at the design nearest to its usual start
    that is estimated to fit well inside the budget (`learn.design.print_cost.start_within_budget`); run
    folders with a budget written before this start at the usual start"""
    gamma: float = 0.99
    """discount factor"""
    gae_lambda: float = 0.95
    """GAE lambda"""
    policy_lr: float = 3e-4
    """Adam learning rate of the control actor and its log-std"""
    value_lr: float = 1e-3
    """Adam learning rate of the control critic and the design baseline"""
    design_lr: float = 3e-3
    """Adam learning rate of the design Gaussian's mean and log-std"""
    clip_coef: float = 0.2
    """PPO clipping range of the probability ratio (control and design)"""
    episodes_per_iter: int = 16
    """whole episodes collected per iteration (one design sample each; ~40 control steps each)"""
    minibatch_size: int = 160
    """control steps per minibatch"""
    update_epochs: int = 10
    """passes over the iteration's rollouts"""
    ent_coef: float = 0.0
    """entropy bonus weight (control)"""
    max_grad_norm: float = 0.5
    """gradient norm clip, per network"""
    reward_scale: float = 0.01
    """rewards are multiplied by this for values and advantages (success +100 -> 1)"""
    norm_adv: bool = True
    """normalise advantages per minibatch (control) and per iteration (design)"""
    target_kl: float | None = None
    """stop the epochs of an iteration early once the approximate KL exceeds this (None: never)"""
    invalid_design_return: float = -50.0
    """return given to a design the environment refuses (unscaled reward units)"""
    checkpoint_every: int = 20_000
    """environment (control) steps between checkpoints"""

    def validate(self) -> None:
        """Sizes a 2-core machine can hold and rates that mean something (a config may come from elsewhere)."""
        for name in ("policy_hidden", "value_hidden"):
            sizes = getattr(self, name)
            if not (1 <= len(sizes) <= 8 and all(1 <= n <= 4096 for n in sizes)):
                raise ConfigError(f"{name} must be 1-8 layers of 1-4096 units, got {list(sizes)}")
        counts = {"episodes_per_iter": 100_000, "minibatch_size": 10_000_000, "update_epochs": 10_000,
                  "checkpoint_every": 10**12}
        for name, most in counts.items():
            if not 1 <= getattr(self, name) <= most:
                raise ConfigError(f"{name} must be in [1, {most}], got {getattr(self, name)}")
        for name in ("init_std", "design_init_std", "policy_lr", "value_lr", "design_lr", "clip_coef"):
            if not 0.0 < getattr(self, name) <= 10.0:
                raise ConfigError(f"{name} must be in (0, 10], got {getattr(self, name)}")
        if not (0.0 <= self.gamma <= 1.0 and 0.0 <= self.gae_lambda <= 1.0):
            raise ConfigError(f"gamma and gae_lambda must be in [0, 1], got {self.gamma}, {self.gae_lambda}")


PRESETS: dict[str, PPOConfig] = {
    # Faster learner for a 2-core machine: small nets, larger learning rates, wider exploration.
    "default": PPOConfig(),
    # Table II of the paper. "Batch size 160" is read as the minibatch; the paper gives no
    # rollout length, design learning rate or epoch count, which keep the default values
    # except that the design learns at the policy's rate and its std starts at the paper's.
    "paper": PPOConfig(policy_hidden=(1024, 1024), value_hidden=(128, 128), init_std=0.08208,
                       design_init_std=0.08208, gamma=0.99, gae_lambda=0.95, policy_lr=1e-5,
                       value_lr=1e-4, design_lr=1e-5, clip_coef=0.2, minibatch_size=160),
}


@dataclass(frozen=True)
class CmaesConfig:
    """The CMA-ES baseline (`learn.training.cmaes`): design and open-loop actions searched together."""

    sigma0: float = 0.3
    """initial step size, in normalised units (every coordinate lives in [-1, 1])"""
    popsize: int = 0
    """candidates per generation (0: cma's default, 4 + 3 ln n)"""
    episodes_per_candidate: int = 2
    """episode seeds averaged into a candidate's fitness (its mean return)"""
    up_run: str = ""
    """method "up-cmaes": the Control UP run folder whose policy scores the candidate designs"""


@dataclass(frozen=True)
class DemoStartConfig:
    """A control actor cloned from scripted demonstrations before PPO starts (`learn.training.demo_start`).

    The demonstrations (`learn.sim.demos`) execute their arm actions with Gaussian noise and record the
    script's clean action at every state they reach, so the clone has seen how the script recovers
    from the errors its own actions will make (DART, Laskey et al. 2017). `benchmarks/demo_clone.py`
    measures a clone before PPO (docs/notes/demonstration-clones.md)."""

    episodes: int = 0
    """scripted demonstrations to clone from (0: PPO starts from a random control actor)"""
    noise: float = 0.6
    """standard deviation of the noise on the demonstrations' executed arm actions (normalised units)"""
    epochs: int = 400
    """passes of the cloning regression over the demonstrations"""
    control_std: float = 0.0
    """the cloned actor's exploration std (0: the preset's `init_std`); a clone explored with more noise
    than its demonstrations recovered from rarely succeeds (box chain, noise 0.2: 0 of 20 stochastic
    episodes at std 0.3, 8 of 20 at 0.1, 18 of 20 deterministic)"""
    design_std: float = 0.0
    """the design Gaussian's std at the script's design (0: the preset's `design_init_std`, 0.3); the
    clone knows the script's design only (Barrett bucket, 96 demonstrations: 14 of 20 deterministic
    episodes with it, 6 of 20 with designs drawn at std 0.1 around it, 3 of 20 at 0.3)"""
    bc_weight: float = 0.0
    """weight of a behaviour-cloning term on the demonstrations in PPO's actor loss, halving every
    `bc_halflife_steps` (demonstration-augmented policy gradient, Rajeswaran et al. 2018): PPO's first
    updates, from a critic that has not seen the clone's own episodes, otherwise wear the clone down
    (Barrett bucket: 50 % training success at the start, 19-31 % after 15k steps). 0: no such term"""
    bc_halflife_steps: int = 40_000
    critic_warmup_steps: int = 0
    """environment steps (the demonstrations' included) during which PPO fits only the critic, the clone's
    actor unchanged: the critic starts from the demonstrations' returns, not the clone's own, and
    advantages from it would move the actor at random (0: the actor learns from the start)"""
    hold_design_steps: int = 0
    """environment steps (the demonstrations' included) before the design Gaussian is first updated:
    the control improves on the design the clone knows before the design moves (0: from the start)"""

    @property
    def active(self) -> bool:
        return self.episodes > 0

    def validate(self) -> None:
        if isinstance(self.episodes, bool) or not isinstance(self.episodes, int) or self.episodes < 0:
            raise ConfigError(f"demonstration episodes must be a whole number >= 0, got {self.episodes!r}")
        hold = self.hold_design_steps
        if isinstance(hold, bool) or not isinstance(hold, int) or hold < 0:
            raise ConfigError(f"hold_design_steps must be a whole number >= 0, got {hold!r}")
        warmup = self.critic_warmup_steps
        if isinstance(warmup, bool) or not isinstance(warmup, int) or warmup < 0:
            raise ConfigError(f"critic_warmup_steps must be a whole number >= 0, got {warmup!r}")
        if not (0.0 <= self.bc_weight <= 100.0) or self.bc_halflife_steps < 1:
            raise ConfigError(f"bc_weight must be in [0, 100] and bc_halflife_steps >= 1, got {self.bc_weight}, "
                              f"{self.bc_halflife_steps}")
        if (not (0.0 <= self.noise <= 1.0) or self.epochs < 1 or not (0.0 <= self.control_std <= 1.0)
                or not (0.0 <= self.design_std <= 1.0)):
            raise ConfigError("demonstration noise, control_std and design_std must be in [0, 1] and epochs "
                              f">= 1, got {self.noise}, {self.control_std}, {self.design_std}, {self.epochs}")


@dataclass(frozen=True)
class TrainConfig:
    """Everything that defines a run; `config.json` of the run folder."""

    env: EnvConfig = field(default_factory=EnvConfig)
    method: str = "ours"
    """a name of `learn.methods.registry.METHODS`: ours | random | control-up | cmaes | up-cmaes"""
    random_draw: str = "environment"
    """method random: "environment" draws the fixed design from the seed and the environment (task,
    hand, design space, friction), among the designs the objective accepts (mountable, within the
    budgets); "shared": from the seed alone, uniform over the space, the same action in every
    environment (run folders written before the setting)"""
    seed: int = 0
    total_steps: int = 200_000
    """environment (control) steps to train for"""
    num_envs: int = 2
    """environments, each in its own worker process"""
    preset: str = "default"
    ppo: PPOConfig = field(default_factory=PPOConfig)
    cmaes: CmaesConfig = field(default_factory=CmaesConfig)
    """method "cmaes" only"""
    demo: DemoStartConfig = field(default_factory=DemoStartConfig)
    """methods trained by PPO with a fixed or learned design: a demonstration-seeded control actor"""
    wandb: bool = False
    """log the metrics rows and this config to Weights & Biases too (`learn.runs.wandb_board`, the wandb
    package), as TensorBoard's event files are written when its package is installed; changes nothing
    in training. Run folders written before the setting load with it off"""

    def validate(self) -> None:
        """Raises ConfigError (or the DesignError / ObjectError / HandError of an unknown name)."""
        validate_env_config(self.env)
        if self.method not in METHODS:
            raise ConfigError(f"unknown method {self.method!r}; choose one of {list(METHODS)}")
        if self.random_draw not in ("environment", "shared"):
            raise ConfigError(f"random_draw must be 'environment' or 'shared', got {self.random_draw!r}")
        if self.preset not in PRESETS:
            raise ConfigError(f"unknown preset {self.preset!r}; choose one of {list(PRESETS)}")
        method = METHODS[self.method]
        if method.starts_from and not self.cmaes.up_run:
            raise ConfigError(f"method {method.name} needs the {METHODS[method.starts_from].label} run (--up-run)")
        if self.cmaes.up_run and not method.starts_from:
            raise ConfigError(f"method {method.name} builds on no other run: it takes no --up-run")
        if not (1 <= self.total_steps <= 10**12 and 1 <= self.num_envs <= 256):
            raise ConfigError(f"total_steps must be in [1, 1e12] and num_envs in [1, 256], got {self.total_steps}, "
                              f"{self.num_envs}")
        self.ppo.validate()
        self.demo.validate()
        if self.demo.active and (not method.demo_start or self.env.design_space == "none"):
            starters = " or ".join(m.name for m in METHODS.values() if m.demo_start)
            raise ConfigError(f"a demonstration-seeded start needs an adaptation and method {starters} "
                              "(the script holds the adaptation; other methods draw or search their designs)")
        if self.demo.active and not has_demonstration(self.env.task):
            raise ConfigError(f"a demonstration-seeded start needs a scripted demonstration: {', '.join(TASK_MOTIONS)} "
                              f"have their own, an object whose task is a joint's position the generic one; "
                              f"{self.env.task} can use every other start")


def validate_env_config(config: EnvConfig) -> None:
    """`EnvConfig.validate`, with its plain ValueErrors (friction, start noise) as ConfigError.

    Unknown names keep their own typed errors; only the range checks raise a bare ValueError there.
    """
    try:
        config.validate()
    except (DesignError, ObjectError, HandError):
        raise
    except ValueError as exc:
        raise ConfigError(str(exc)) from None


def ppo_config(preset: str, overrides: dict) -> PPOConfig:
    """The preset with `overrides` (a sweep's [ppo] table); ConfigError for an unknown preset or key, or
    a value of another kind than the preset's (a string for a learning rate, a float for a count)."""
    if preset not in PRESETS:
        raise ConfigError(f"unknown preset {preset!r}; choose one of {list(PRESETS)}")
    kinds = {f.name: str(f.type) for f in dataclasses.fields(PPOConfig)}  # e.g. "float | None"
    unknown = sorted(set(overrides) - set(kinds))
    if unknown:
        raise ConfigError(f"unknown PPO setting(s) {unknown}; known: {sorted(kinds)}")
    checked = {}
    for key, value in overrides.items():
        checked[key] = _as_kind(value, kinds[key])
        if checked[key] is _WRONG_KIND:
            raise ConfigError(f"PPO setting {key} = {value!r} is not of type {kinds[key]}")
    return dataclasses.replace(PRESETS[preset], **checked)


_WRONG_KIND = object()


def _as_kind(value, kind: str):
    """`value` as a PPOConfig field of type `kind` (an int for a float, a list for a tuple of ints), or
    _WRONG_KIND. bool is not taken for a number: TOML's `true` is no learning rate."""
    is_number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if value is None:
        return None if "None" in kind else _WRONG_KIND
    if kind.startswith("bool"):
        return value if isinstance(value, bool) else _WRONG_KIND
    if kind.startswith("int"):
        return value if is_number and isinstance(value, int) else _WRONG_KIND
    if kind.startswith("float"):
        return float(value) if is_number else _WRONG_KIND
    if kind.startswith("tuple"):
        ok = isinstance(value, (list, tuple)) and value and all(
            isinstance(v, int) and not isinstance(v, bool) and v > 0 for v in value)
        return tuple(value) if ok else _WRONG_KIND
    return _WRONG_KIND


def same_run(a: TrainConfig, b: TrainConfig) -> bool:
    """Do `a` and `b` train the same run? Equality, except that the print-cost estimator of a design step
    that prices nothing (no weight, budget or floor: the paper's free step) is not compared: it never
    prices a design, so a folder written before a newer estimator is still the run a spec asks for."""
    return _as_run(a) == _as_run(b)


def same_environment(a: EnvConfig, b: EnvConfig) -> bool:
    """`same_run` for two environments (a Control UP run and the CMA-ES run that starts from it)."""
    return _unpriced_estimator_dropped(a) == _unpriced_estimator_dropped(b)


def _as_run(cfg: TrainConfig) -> TrainConfig:
    return dataclasses.replace(cfg, env=_unpriced_estimator_dropped(cfg.env))


def _unpriced_estimator_dropped(env: EnvConfig) -> EnvConfig:
    if env.cost.active:
        return env
    return dataclasses.replace(env, cost=dataclasses.replace(env.cost, estimator=PrintCostConfig.estimator))


def make_config(task: str, hand: str, design: str, method: str = "ours", seed: int = 0,
                steps: int = 200_000, preset: str = "default", num_envs: int = 2,
                friction: float = 1.0, cmaes: CmaesConfig | None = None, cost: PrintCostConfig | None = None,
                gripper_deadband: float = 0.0, demo: DemoStartConfig | None = None, wandb: bool = False,
                **ppo_overrides) -> TrainConfig:
    ppo = ppo_config(preset, ppo_overrides)
    env = EnvConfig(task=task, hand=hand, design_space=design, friction=friction,
                    cost=PRACTICAL if cost is None else cost, gripper_deadband=gripper_deadband)
    cfg = TrainConfig(env=env,
                      method=method, seed=seed, total_steps=steps, num_envs=num_envs, preset=preset, ppo=ppo,
                      cmaes=CmaesConfig() if cmaes is None else cmaes,
                      demo=DemoStartConfig() if demo is None else demo, wandb=wandb)
    cfg.validate()
    return cfg
