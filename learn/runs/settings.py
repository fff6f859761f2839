"""One run's settings as a user gives them: `learn train`'s options and its `--config FILE`.

`RunSettings` holds the defaults of `learn train` (taken from the configuration dataclasses, so they are
written once) and builds the run's `TrainConfig`. A settings file is TOML with the keys of one sweep cell,
every one optional; command-line options override it:

    task = "drawer"                 # or object = "my_objects/cabinet" (an object folder)
    hand = "panda"
    design = "primitive"
    method = "ours"
    seed = 0
    steps = 40000
    workers = 2                     # environment worker processes (TrainConfig.num_envs)
    friction = 1.0
    gripper_deadband = 0.0
    preset = "default"
    objective = "practical"         # or "paper": the paper's free design step
    demo = { episodes = 32 }        # DemoStartConfig fields
    [cost]                          # PrintCostConfig fields over the objective's, e.g. max_print_min = 60
    [ppo]                           # PPOConfig fields over the preset's, e.g. checkpoint_every = 10000

The keys are a sweep spec's (learn/experiments/sweep_spec.py) in the singular, so a run a sweep trained
can be trained alone with the same settings.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

import tomllib

from learn.design.print_cost import OBJECTIVES
from learn.objects.folders import task_name
from learn.runs.config import CmaesConfig, ConfigError, DemoStartConfig, TrainConfig, make_config
from learn.sim.envs import EnvConfig

SETTINGS_KEYS = ("task", "object", "hand", "design", "method", "seed", "steps", "workers", "friction",
                 "gripper_deadband", "preset", "objective", "cost", "demo", "ppo", "up_run", "wandb")


@dataclass(frozen=True)
class RunSettings:
    """What defines a new run, as `learn train` takes it; the defaults are the configuration classes'."""

    task: str = EnvConfig.task
    object: str = ""
    """an object folder instead of a built-in task ("": none)"""
    hand: str = EnvConfig.hand
    design: str = EnvConfig.design_space
    method: str = TrainConfig.method
    seed: int = TrainConfig.seed
    steps: int = TrainConfig.total_steps
    workers: int = TrainConfig.num_envs
    friction: float = EnvConfig.friction
    gripper_deadband: float = EnvConfig.gripper_deadband
    preset: str = TrainConfig.preset
    objective: str = ""
    """a name of `learn.design.print_cost.OBJECTIVES` ("": the preset's, "paper" for the paper's preset and
    "practical" for every other)"""
    cost: dict = field(default_factory=dict)
    demo: dict = field(default_factory=dict)
    ppo: dict = field(default_factory=dict)
    up_run: str = CmaesConfig.up_run
    wandb: bool = TrainConfig.wandb

    def to_config(self) -> TrainConfig:
        """The run's TrainConfig; ConfigError (or a name's typed error) for settings that do not make one."""
        objective = self.objective or ("paper" if self.preset == "paper" else "practical")
        if objective not in OBJECTIVES:
            raise ConfigError(f"objective must be one of {sorted(OBJECTIVES)}, got {self.objective!r}")
        for name in ("cost", "demo", "ppo"):
            if not isinstance(getattr(self, name), dict):
                raise ConfigError(f"{name} must be a table of settings, got {getattr(self, name)!r}")
        try:
            cost = dataclasses.replace(OBJECTIVES[objective], **self.cost)
            demo = DemoStartConfig(**self.demo)
        except TypeError as exc:  # an unknown field
            raise ConfigError(f"the cost or demo settings: {exc}") from None
        return make_config(self.object or self.task, self.hand, self.design, method=self.method, seed=self.seed,
                           steps=self.steps, preset=self.preset, num_envs=self.workers, friction=self.friction,
                           cmaes=CmaesConfig(up_run=self.up_run), cost=cost, gripper_deadband=self.gripper_deadband,
                           demo=demo, wandb=self.wandb, **self.ppo)


DEFAULTS = RunSettings()
"""`learn train`'s defaults, which its help shows"""


def load_settings(path: Path) -> dict:
    """The settings a TOML file sets (a dict of `RunSettings` fields); ConfigError for a file that cannot
    be read, is not TOML, or names a key that is no setting."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise ConfigError(f"cannot read the settings file {path}: {exc}") from None
    unknown = sorted(set(data) - set(SETTINGS_KEYS))
    if unknown:
        raise ConfigError(f"{path}: unknown setting(s) {unknown}; known: {list(SETTINGS_KEYS)}")
    if "task" in data and "object" in data:
        raise ConfigError(f"{path}: give task or object, not both")
    kinds = {f.name: type(getattr(DEFAULTS, f.name)) for f in dataclasses.fields(RunSettings)}
    for key, value in data.items():
        kind = kinds[key]
        fits = isinstance(value, kind) and not (kind is int and isinstance(value, bool))
        if kind is float and isinstance(value, int) and not isinstance(value, bool):
            data[key], fits = float(value), True
        if not fits:
            raise ConfigError(f"{path}: {key} = {value!r} is not a {kind.__name__}")
    if "object" in data:
        data["object"] = task_name(Path(data["object"]))  # as `--object` names it: the folder's absolute path
    return data


def settings_from(file_settings: dict, given: dict) -> RunSettings:
    """The defaults, under the file's settings, under the options given on the command line. A task or
    object on the command line replaces the file's either; a cost, demo or ppo table is merged key by key."""
    merged = dict(file_settings)
    if "task" in given or "object" in given:
        merged.pop("task", None)
        merged.pop("object", None)
    for key, value in given.items():
        merged[key] = {**merged.get(key, {}), **value} if key in ("cost", "demo", "ppo") else value
    return dataclasses.replace(DEFAULTS, **merged)
