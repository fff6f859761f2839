"""The run-name language of a sweep: `Cell`, one run of the grid, and the tokens its name is made of.

A run folder is `<task>-<hand>-<design>-<method>-s<seed>-f<friction>[-<variant>]`, the variant tokens
in the order gripper hysteresis (`g<band>`), demonstrations (`demo_tag`), PPO settings (`ppo_tag`),
print cost (`price_tag`). The committed run folders carry these names, and results are read back by
them: a change here renames results.
"""

from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass

from learn.design.print_cost import PrintCostConfig
from learn.methods.registry import METHODS
from learn.objects.catalogue import task_label
from learn.runs.config import PRESETS, DemoStartConfig


class SweepError(ValueError):
    """A spec that cannot be run (unreadable, unknown keys or values). Defined with the names, the layer
    the rest of the sweep builds on, since a name token can refuse a spec (`ppo_tag`: an unknown preset)."""


def price_tag(cost: PrintCostConfig) -> str:
    """The run-name suffix of a priced design step, e.g. "w1-b0" (weight per gram, print-minute budget,
    then "-r0" if a refusal just over the budget is not a full invalid design, "-a80000" if the budget
    anneals over 80000 steps, "-m20" for a 20 g filament budget, "-sf3" for a strength floor of 3, "-e2"
    when print-cost estimator 2 or later prices it: runs priced by the first one keep the names they were
    written with, and a refit's runs sit beside them); "" when the print is free."""
    if not cost.active:
        return ""
    refusal = f"-r{cost.refusal_at_budget:g}" if cost.refusal_at_budget != 1.0 else ""
    anneal = f"-a{cost.budget_anneal_steps}" if cost.budget_anneal_steps else ""
    grams = f"-m{cost.max_grams:g}" if cost.max_grams else ""
    floor = f"-sf{cost.min_safety_factor:g}" if cost.min_safety_factor else ""
    estimator = f"-e{cost.estimator}" if cost.estimator != 1 else ""
    return f"w{cost.material_weight_per_g:g}-b{cost.max_print_min:g}{refusal}{anneal}{grams}{floor}{estimator}"


def demo_tag(demo: DemoStartConfig) -> str:
    """The run-name token of a demonstration-seeded start, e.g. "d48" (48 demonstrations at the default
    noise and epochs, the preset's control and design stds, the design learned from the start),
    "d48n0.2e200s0.1ds0.05h40000bc1" otherwise (ds: the design std, h: environment steps the design is
    held, bc: the cloning term's weight, then l<half-life> if not the default, cw: steps of critic-only
    updates); "" without one."""
    if not demo.active:
        return ""
    noise = f"n{demo.noise:g}" if demo.noise != DemoStartConfig.noise else ""
    epochs = f"e{demo.epochs}" if demo.epochs != DemoStartConfig.epochs else ""
    std = f"s{demo.control_std:g}" if demo.control_std else ""
    design_std = f"ds{demo.design_std:g}" if demo.design_std else ""
    hold = f"h{demo.hold_design_steps}" if demo.hold_design_steps else ""
    bc = f"bc{demo.bc_weight:g}" if demo.bc_weight else ""
    if bc and demo.bc_halflife_steps != DemoStartConfig.bc_halflife_steps:
        bc += f"l{demo.bc_halflife_steps}"
    warmup = f"cw{demo.critic_warmup_steps}" if demo.critic_warmup_steps else ""
    return f"d{demo.episodes}{noise}{epochs}{std}{design_std}{hold}{bc}{warmup}"


def ppo_tag(preset: str, ppo: dict) -> str:
    """The run-name token of PPO settings other than the preset's (a spec's [ppo] table), e.g.
    "ppo.policy_lr=0.0001" (sorted, comma-separated; safe in a shell without quotes); "" for none. Values
    equal to the preset's leave no token, so such a run keeps the preset's name."""
    if preset not in PRESETS:
        raise SweepError(f"unknown PPO preset {preset!r}; known: {sorted(PRESETS)}")
    defaults = json.loads(json.dumps(dataclasses.asdict(PRESETS[preset])))  # tuples as JSON lists
    normalised = json.loads(json.dumps(ppo))
    changed = [f"{k}={_token_value(v)}" for k, v in sorted(normalised.items()) if k in defaults and v != defaults[k]]
    return f"ppo.{','.join(changed)}" if changed else ""


def _token_value(value) -> str:
    if isinstance(value, list):  # layer sizes: 64x64
        return "x".join(str(v) for v in value)
    return f"{value:g}" if isinstance(value, float) else str(value)


@dataclass(frozen=True)
class Cell:
    """One run of the grid."""

    task: str
    """EnvConfig.task: a built-in object's name or an object folder's absolute path"""
    hand: str
    design: str
    method: str
    seed: int
    friction: float
    steps: int
    cost_tag: str = ""
    gripper_deadband: float = 0.0
    demo_tag: str = ""
    ppo_tag: str = ""

    @property
    def label(self) -> str:
        return task_label(self.task)

    @property
    def name(self) -> str:
        name = f"{self.label}-{self.hand}-{self.design}-{self.method}-s{self.seed}-f{self.friction:g}"
        return f"{name}-{self.variant}" if self.variant else name

    @property
    def variant(self) -> str:
        """How the run departs from the paper's setting: "g<band>" for gripper hysteresis, "d<n>" for a
        start cloned from n demonstrations, the PPO settings other than the preset's
        ("ppo.policy_lr=0.0001"), then the cost tag ("w0-b90-r0"); "" for none."""
        deadband = f"g{self.gripper_deadband:g}" if self.gripper_deadband else ""
        return "-".join(t for t in (deadband, self.demo_tag, self.ppo_tag, self.cost_tag) if t)



def up_cell(cell: Cell) -> Cell:
    """The run a cell of a method that builds on another starts from (an up-cmaes cell's Control UP run)."""
    return dataclasses.replace(cell, method=METHODS[cell.method].starts_from)
