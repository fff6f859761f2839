"""The versions of a run folder's config.json and the migrations from each to the next.

config.json carries `"format": "robot-adaptations/run@<version>"`. When a setting is added to
`TrainConfig`, the version goes up by one and a migration is appended to `MIGRATIONS`: a pure function
from the previous version's dict (as read from JSON, "format" removed) to the next, filling the setting
with the value that reproduces what runs written before it did. `learn.runs.load_config` applies every
migration from the file's version on, in order, then builds the dataclass; `learn.runs.save_config`
writes `RUN_VERSION`. So an old folder loads as the run it was, and a sweep resumes it rather than
counting it as another run.

Version 1 was written while the settings of versions 2 to 17 were added one by one without a new tag:
a version-1 file may already hold any of them. The migrations up to version 17 therefore fill a key only
where it is missing, and are numbered in the order the loader has always applied them (the later ones
read what the earlier ones filled); no file was written with versions 2 to 16. From version 17 on, one
version is one change.

A whole section missing from an old file (`demo`, `cmaes`) is not a migration: `learn.runs.from_jsonable`
builds it at its dataclass's defaults, which are what runs without it did. Every value a migration
writes is spelt out here rather than read from today's defaults, so a later change of a default cannot
change what an old folder loads as.
"""

from __future__ import annotations

from collections.abc import Callable

Migration = Callable[[dict], dict]


def _filled(data: dict, path: tuple[str, ...], **defaults) -> dict:
    """A copy of `data` with `defaults` added where the section at `path` lacks them (a section that
    is missing or not an object stays as it is, for the loader to refuse)."""
    if not path:
        return {**defaults, **data}
    section = data.get(path[0])
    if not isinstance(section, dict):
        return data
    return {**data, path[0]: _filled(section, path[1:], **defaults)}


def _design_space(data: dict):
    env = data.get("env")
    return env.get("design_space") if isinstance(env, dict) else None


def _to_2(data: dict) -> dict:
    """env.mass, the printed part's shell and infill: folders from before it trained with a solid part."""
    return _filled(data, ("env",), mass={"shell_mm": 0.0, "infill_fraction": 1.0})


def _to_3(data: dict) -> dict:
    """env.gripper_deadband: 0 is the binary gripper command that folders from before it used."""
    return _filled(data, ("env",), gripper_deadband=0.0)


def _to_4(data: dict) -> dict:
    """env.refuse_unmountable, the design step's mount check: it can only refuse a hull (mesh spaces),
    so the other spaces' folders load as today's configs (a sweep compares them, and their episodes are
    the same either way), and the mesh spaces' folders, trained without it, load with it off."""
    return _filled(data, ("env",), refuse_unmountable=_design_space(data) in ("none", "primitive", "handle"))


def _to_5(data: dict) -> dict:
    """ppo.design_init_centre: before the mesh space had a start of its own every design started at the
    centre; only the mesh space starts elsewhere now, so the other spaces' folders load as today's
    configs (a sweep compares them)."""
    return _filled(data, ("ppo",), design_init_centre=_design_space(data) == "mesh")


def _to_6(data: dict) -> dict:
    """env.cost, the design step's price of a print: folders from before it had a free design step (the
    paper's, `learn.print_cost.PAPER`; its later fields are the migrations after this one)."""
    return _filled(data, ("env",), cost={"material_weight_per_g": 0.0, "max_print_min": 0.0})


def _to_7(data: dict) -> dict:
    """env.cost.max_grams and min_safety_factor, the filament budget and the strength floor: 0 is
    neither, as in folders from before them."""
    return _filled(data, ("env", "cost"), max_grams=0.0, min_safety_factor=0.0)


def _to_8(data: dict) -> dict:
    """env.cost.refusal_at_budget: 1, a refusal cost 1 + the excess, as before the setting."""
    return _filled(data, ("env", "cost"), refusal_at_budget=1.0)


def _to_9(data: dict) -> dict:
    """env.cost.budget_anneal_steps: 0, the budget held throughout, as before annealed budgets."""
    return _filled(data, ("env", "cost"), budget_anneal_steps=0)


def _to_10(data: dict) -> dict:
    """ppo.design_start_in_budget: budgeted designs used to start at the usual start (off); without a
    budget the setting changes nothing, so those folders load as today's configs (on)."""
    env = data.get("env")
    cost = env.get("cost") if isinstance(env, dict) else None
    budgeted = isinstance(cost, dict) and cost.get("max_print_min", 0.0) > 0.0
    return _filled(data, ("ppo",), design_start_in_budget=not budgeted)


def _to_11(data: dict) -> dict:
    """random_draw: a random run drew one action for every environment before the per-environment draw
    ("shared"); the other methods do not read it and load with today's default."""
    return _filled(data, (), random_draw="shared" if data.get("method") == "random" else "environment")


def _to_12(data: dict) -> dict:
    """demo.control_std: 0, the clone explored with the preset's std, as before the setting."""
    return _filled(data, ("demo",), control_std=0.0)


def _to_13(data: dict) -> dict:
    """demo.design_std: 0, the preset's design spread, as before the setting."""
    return _filled(data, ("demo",), design_std=0.0)


def _to_14(data: dict) -> dict:
    """demo.bc_weight and bc_halflife_steps: weight 0, no cloning term, as before the setting (the
    half-life, added with it, is then unused)."""
    demo = data.get("demo")
    if not isinstance(demo, dict) or "bc_weight" in demo:
        return data
    return {**data, "demo": {**demo, "bc_weight": 0.0, "bc_halflife_steps": 40_000}}


def _to_15(data: dict) -> dict:
    """demo.critic_warmup_steps: 0, the actor learned from the start, as before the setting."""
    return _filled(data, ("demo",), critic_warmup_steps=0)


def _to_16(data: dict) -> dict:
    """demo.hold_design_steps: 0, the design learned from the start, as before the setting."""
    return _filled(data, ("demo",), hold_design_steps=0)


def _to_17(data: dict) -> dict:
    """wandb: off, no W&B run, as before the setting."""
    return _filled(data, (), wandb=False)


MIGRATIONS: tuple[Migration, ...] = (
    _to_2, _to_3, _to_4, _to_5, _to_6, _to_7, _to_8, _to_9, _to_10, _to_11, _to_12, _to_13, _to_14, _to_15,
    _to_16, _to_17,
)
"""`MIGRATIONS[i]` turns a version i + 1 config into a version i + 2 one"""
RUN_VERSION = 1 + len(MIGRATIONS)
"""the version `learn.runs.save_config` writes"""


def migrate(data: dict, version: int) -> dict:
    """The config `data` of format version `version` (1 to RUN_VERSION) as a RUN_VERSION config (a new
    dict; `data` is left as it is)."""
    if not 1 <= version <= RUN_VERSION:
        raise ValueError(f"run format version {version} is not one of 1 to {RUN_VERSION}")
    for migration in MIGRATIONS[version - 1:]:
        data = migration(data)
    return data
