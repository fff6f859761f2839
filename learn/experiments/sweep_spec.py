"""The sweep spec: a TOML file read and checked into a `SweepSpec`, and its grid of cells in a fixed order.

Spec (TOML; every key but `name` and `tasks` or `objects` has a default):

    name = "fig3"                  # results/<name>/ (or --out)
    tasks = ["box", "drawer", "bucket"]
    objects = ["my_objects/cabinet"]   # optional: object folders (`learn object init`), beside or instead of
                                   # tasks; runs, design tables and [steps_per_env] name them by their name
    hands = ["panda", "barrett"]
    designs = ["primitive", "handle", "mesh", "none"]   # or a table per task:
                                   # designs = { box = ["handle", "none"], drawer = ["primitive"] }
    methods = ["ours", "random"]   # design "none" runs once per seed, whatever the methods
    seeds = [0, 1, 2]
    frictions = [1.0]
    steps = 160000                 # environment steps per run
    eval_episodes = 50
    preset = "default"
    gripper_deadband = 0.5         # optional: EnvConfig.gripper_deadband; run names then gain -g0.5
    demo = { episodes = 48 }       # optional: a control actor cloned from scripted demonstrations
                                   # (DemoStartConfig: episodes, noise, epochs, control_std,
                                   # design_std, hold_design_steps, bc_weight, bc_halflife_steps,
                                   # critic_warmup_steps);
                                   # run names gain -d48
                                   # (-d48n0.2s0.1ds0.05h40000 for settings other than the defaults)
    [steps_per_env]                # optional: per "task-hand" budgets, e.g. "bucket-panda" = 240000
    [ppo]                          # optional: PPOConfig overrides of the preset, e.g. policy_lr = 1e-4;
                                   # run names gain -ppo.policy_lr=0.0001 (the settings that differ)
    objective = "practical"        # the design step's objective: "practical" (the default: 90 min, 20 g,
                                   # a safety factor of 3) or "paper" (the paper's free design step)
    [cost]                         # optional: PrintCostConfig fields over the objective's, e.g.
                                   # material_weight_per_g = 0.5, max_print_min = 120; a priced run's name
                                   # ends in -w<weight>-b<budget>[-m<grams>][-sf<floor>][-e<estimator>]

Order: seed-major, then friction, then method (every environment's "ours" before its baselines), then
task, hand, design; a sweep stopped early holds every environment's first seed. Control UP + CMA-ES
cells wait for their Control UP run: they start in a second wave of each seed.
"""

from __future__ import annotations

import dataclasses
import itertools
from dataclasses import dataclass, field
from pathlib import Path

import tomllib

from learn.design.print_cost import OBJECTIVES, PrintCostConfig
from learn.design.spaces import DESIGN_SPACES
from learn.methods.registry import METHODS, WITHOUT_ADAPTATION
from learn.objects.catalogue import ObjectError, load_object, object_names, task_label, task_name
from learn.runs.config import ConfigError, DemoStartConfig, ppo_config
from learn.runs.names import Cell, SweepError, demo_tag, ppo_tag, price_tag
from learn.sim.hands import HANDS

SPEC_KEYS = {"name", "tasks", "objects", "hands", "designs", "methods", "seeds", "frictions", "steps", "eval_episodes",
             "preset", "steps_per_env", "ppo", "cost", "gripper_deadband", "demo", "objective"}


@dataclass(frozen=True)
class SweepSpec:
    name: str
    tasks: tuple[str, ...] = ()
    objects: tuple[str, ...] = ()
    """object folders; `load_spec` makes each path absolute"""
    hands: tuple[str, ...] = ("panda",)
    designs: tuple[str, ...] | dict = ("primitive",)  # a dict: task -> its design spaces
    methods: tuple[str, ...] = ("ours",)
    seeds: tuple[int, ...] = (0,)
    frictions: tuple[float, ...] = (1.0,)
    steps: int = 160_000
    eval_episodes: int = 50
    preset: str = "default"
    steps_per_env: dict = field(default_factory=dict)
    gripper_deadband: float = 0.0
    demo: dict = field(default_factory=dict)
    ppo: dict = field(default_factory=dict)
    cost: dict = field(default_factory=dict)
    objective: str = "practical"

    @property
    def cost_config(self) -> PrintCostConfig:
        if self.objective not in OBJECTIVES:
            raise SweepError(f"objective must be one of {sorted(OBJECTIVES)}, got {self.objective!r}")
        return dataclasses.replace(OBJECTIVES[self.objective], **self.cost)

    @property
    def demo_config(self) -> DemoStartConfig:
        if not isinstance(self.demo, dict):
            raise TypeError(f"demo must be a table, got {self.demo!r}")
        return DemoStartConfig(**self.demo)

    @property
    def cost_tag(self) -> str:
        return price_tag(self.cost_config)

    def designs_of(self, task: str) -> tuple[str, ...]:
        return tuple(self.designs.get(task, ())) if isinstance(self.designs, dict) else self.designs

    def cells(self) -> list[Cell]:
        """The grid in its fixed order (module docstring); design "none" has no design to learn, so it
        runs once, with method WITHOUT_ADAPTATION ("ours"), in the place of that method or, when the
        spec does not list it, of its first method."""
        out = []
        once = WITHOUT_ADAPTATION if WITHOUT_ADAPTATION in self.methods else next(iter(self.methods), None)
        for seed, friction, method, task, hand in itertools.product(self.seeds, self.frictions, self.methods,
                                                                    self.tasks + self.objects, self.hands):
            label = task_label(task)
            steps = int(self.steps_per_env.get(f"{label}-{hand}", self.steps))
            for design in self.designs_of(label):
                if design != "none" or method == once:
                    out.append(Cell(task, hand, design, WITHOUT_ADAPTATION if design == "none" else method, seed,
                                    float(friction), steps, self.cost_tag, float(self.gripper_deadband),
                                    demo_tag(self.demo_config), ppo_tag(self.preset, self.ppo)))
        return out

    def waves(self) -> list[list[Cell]]:
        """The cells in groups that may run in parallel: per seed, everything but the methods that build on
        another run (Control UP + CMA-ES), then those (each needs its Control UP run's policy)."""
        waves = []
        for seed in self.seeds:
            cells = [c for c in self.cells() if c.seed == seed]
            later = [c for c in cells if METHODS[c.method].starts_from]
            waves += [[c for c in cells if c not in later], later]
        return [w for w in waves if w]


def load_spec(path: Path) -> SweepSpec:
    try:
        data = tomllib.loads(Path(path).read_text())
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise SweepError(f"cannot read the sweep spec {path}: {exc}") from None
    unknown = set(data) - SPEC_KEYS
    if unknown or "name" not in data or not ("tasks" in data or "objects" in data):
        raise SweepError(f"{path}: needs 'name' and 'tasks' or 'objects'; unknown keys {sorted(unknown)}")
    listed = {k: tuple(v) for k, v in data.items() if isinstance(v, list)}
    spec = SweepSpec(**{**data, **listed})
    try:
        spec = dataclasses.replace(spec, objects=tuple(task_name(folder) for folder in spec.objects))
        labels = [task_label(t) for t in spec.objects]
        for folder in spec.objects:
            load_object(folder)
    except (ObjectError, TypeError) as exc:
        raise SweepError(f"{path}: objects: {exc}") from None
    clashes = sorted(set(labels) & set(spec.tasks)) + sorted({x for x in labels if labels.count(x) > 1})
    if clashes:
        raise SweepError(f"{path}: objects: two objects are named {clashes[0]!r}; run names need one name per object")
    if isinstance(spec.designs, dict):
        extra = set(spec.designs) - set(spec.tasks) - set(labels)
        if extra or not all(isinstance(v, list) for v in spec.designs.values()):
            raise SweepError(f"{path}: the designs table maps tasks of `tasks` to lists; check {sorted(extra)}")
    all_designs = tuple(d for t in (*spec.tasks, *labels) for d in spec.designs_of(t))
    for values, allowed, what in ((spec.tasks, object_names(), "task"), (spec.hands, HANDS, "hand"),
                                  (all_designs, tuple(DESIGN_SPACES), "design"),
                                  (spec.methods, METHODS, "method")):
        bad = [v for v in values if v not in allowed]
        if bad:
            raise SweepError(f"{path}: unknown {what} {bad}; choose from {list(allowed)}")
    for i, method in enumerate(spec.methods):
        base = METHODS[method].starts_from
        if base and base not in spec.methods[:i]:
            raise SweepError(f"{path}: method {method} needs {base} listed before it (it uses that run's policy)")
    try:
        spec.cost_config.validate()
    except (TypeError, ValueError) as exc:
        raise SweepError(f"{path}: the [cost] table: {exc}") from None
    if not (isinstance(spec.gripper_deadband, (int, float)) and 0.0 <= spec.gripper_deadband < 1.0):
        raise SweepError(f"{path}: gripper_deadband must be in [0, 1), got {spec.gripper_deadband!r}")
    try:
        spec.demo_config.validate()
    except (TypeError, ValueError) as exc:
        raise SweepError(f"{path}: the demo table: {exc}") from None
    try:
        ppo_config(spec.preset, spec.ppo)
    except ConfigError as exc:
        raise SweepError(f"{path}: the [ppo] table or preset: {exc}") from None
    if spec.steps < 1 or spec.eval_episodes < 1 or not spec.seeds:
        raise SweepError(f"{path}: steps and eval_episodes must be positive and seeds non-empty")
    return spec
