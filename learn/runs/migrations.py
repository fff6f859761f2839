"""The versions of a run folder's config.json and the migrations from each to the next.

config.json carries `"format": "robot-adaptations/run@<version>"`. When a setting is added to
`TrainConfig`, the version goes up by one and a migration is appended to `MIGRATIONS`: a pure function
from the previous version's dict (as read from JSON, "format" removed) to the next, filling the setting
with the value that reproduces what runs written before it did. `learn.runs.folder.load_config` applies every
migration from the file's version on, in order, then builds the dataclass; `learn.runs.folder.save_config`
writes `RUN_VERSION`. So an old folder loads as the run it was, and a sweep resumes it rather than
counting it as another run.

Version 1 was written while the settings of the first 18 migrations were added one by one without a
new tag: a version-1 file may already hold any of them. Those migrations therefore fill a key only
where it is missing, and are in the order the loader has always applied them (a later one reads what
an earlier one filled); no file was written with versions 2 to 18. From version 19 on, one version is
one change, and a file of it holds every key (a missing one is refused, as an unknown one is).

Every value a migration writes is spelt out here rather than read from today's defaults, so a later
change of a default cannot change what an old folder loads as.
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


def _add_cmaes_section(data: dict) -> dict:
    """cmaes, the CMA-ES method's settings: read by that method only, which folders from before it did
    not use; they load at the section's defaults."""
    return _filled(data, (), cmaes={"sigma0": 0.3, "popsize": 0, "episodes_per_candidate": 2, "up_run": ""})


def _add_printed_mass(data: dict) -> dict:
    """env.mass, the printed part's shell and infill: folders from before it trained with a solid part."""
    return _filled(data, ("env",), mass={"shell_mm": 0.0, "infill_fraction": 1.0})


def _add_gripper_deadband(data: dict) -> dict:
    """env.gripper_deadband: 0 is the binary gripper command that folders from before it used."""
    return _filled(data, ("env",), gripper_deadband=0.0)


def _add_mount_check(data: dict) -> dict:
    """env.refuse_unmountable, the design step's mount check: it can only refuse a hull (mesh spaces),
    so the other spaces' folders load as today's configs (a sweep compares them, and their episodes are
    the same either way), and the mesh spaces' folders, trained without it, load with it off."""
    return _filled(data, ("env",), refuse_unmountable=_design_space(data) in ("none", "primitive", "handle"))


def _add_design_init_centre(data: dict) -> dict:
    """ppo.design_init_centre: before the mesh space had a start of its own every design started at the
    centre; only the mesh space starts elsewhere now, so the other spaces' folders load as today's
    configs (a sweep compares them)."""
    return _filled(data, ("ppo",), design_init_centre=_design_space(data) == "mesh")


def _add_print_cost(data: dict) -> dict:
    """env.cost, the design step's price of a print: folders from before it had a free design step (the
    paper's, `learn.design.print_cost.PAPER`; its later fields are the migrations after this one)."""
    return _filled(data, ("env",), cost={"material_weight_per_g": 0.0, "max_print_min": 0.0})


def _add_grams_and_strength_floor(data: dict) -> dict:
    """env.cost.max_grams and min_safety_factor, the filament budget and the strength floor: 0 is
    neither, as in folders from before them."""
    return _filled(data, ("env", "cost"), max_grams=0.0, min_safety_factor=0.0)


def _add_refusal_at_budget(data: dict) -> dict:
    """env.cost.refusal_at_budget: 1, a refusal cost 1 + the excess, as before the setting."""
    return _filled(data, ("env", "cost"), refusal_at_budget=1.0)


def _add_budget_anneal(data: dict) -> dict:
    """env.cost.budget_anneal_steps: 0, the budget held throughout, as before annealed budgets."""
    return _filled(data, ("env", "cost"), budget_anneal_steps=0)


def _add_start_in_budget(data: dict) -> dict:
    """ppo.design_start_in_budget: budgeted designs used to start at the usual start (off); without a
    budget the setting changes nothing, so those folders load as today's configs (on)."""
    env = data.get("env")
    cost = env.get("cost") if isinstance(env, dict) else None
    budgeted = isinstance(cost, dict) and cost.get("max_print_min", 0.0) > 0.0
    return _filled(data, ("ppo",), design_start_in_budget=not budgeted)


def _add_random_draw(data: dict) -> dict:
    """random_draw: a random run drew one action for every environment before the per-environment draw
    ("shared"); the other methods do not read it and load with today's default."""
    return _filled(data, (), random_draw="shared" if data.get("method") == "random" else "environment")


def _add_demo_section(data: dict) -> dict:
    """demo, the demonstration start: 0 episodes, none, as before demonstration starts (the next
    migrations fill its later settings)."""
    return _filled(data, (), demo={"episodes": 0, "noise": 0.6, "epochs": 400})


def _add_demo_control_std(data: dict) -> dict:
    """demo.control_std: 0, the clone explored with the preset's std, as before the setting."""
    return _filled(data, ("demo",), control_std=0.0)


def _add_demo_design_std(data: dict) -> dict:
    """demo.design_std: 0, the preset's design spread, as before the setting."""
    return _filled(data, ("demo",), design_std=0.0)


def _add_demo_cloning_term(data: dict) -> dict:
    """demo.bc_weight and bc_halflife_steps: weight 0, no cloning term, as before the setting (the
    half-life, added with it, is then unused)."""
    demo = data.get("demo")
    if not isinstance(demo, dict) or "bc_weight" in demo:
        return data
    return {**data, "demo": {**demo, "bc_weight": 0.0, "bc_halflife_steps": 40_000}}


def _add_demo_critic_warmup(data: dict) -> dict:
    """demo.critic_warmup_steps: 0, the actor learned from the start, as before the setting."""
    return _filled(data, ("demo",), critic_warmup_steps=0)


def _add_demo_design_hold(data: dict) -> dict:
    """demo.hold_design_steps: 0, the design learned from the start, as before the setting."""
    return _filled(data, ("demo",), hold_design_steps=0)


def _add_wandb(data: dict) -> dict:
    """wandb: off, no W&B run, as before the setting."""
    return _filled(data, (), wandb=False)


def _add_print_estimator(data: dict) -> dict:
    """env.cost.estimator: 1, the first fitted print-cost estimate (`learn.design.print_estimate.ESTIMATORS`),
    which every folder from before the setting priced its designs with."""
    return _filled(data, ("env", "cost"), estimator=1)


MIGRATIONS: tuple[Migration, ...] = (
    _add_cmaes_section, _add_printed_mass, _add_gripper_deadband, _add_mount_check, _add_design_init_centre,
    _add_print_cost, _add_grams_and_strength_floor, _add_refusal_at_budget, _add_budget_anneal,
    _add_start_in_budget, _add_random_draw, _add_demo_section, _add_demo_control_std, _add_demo_design_std,
    _add_demo_cloning_term, _add_demo_critic_warmup, _add_demo_design_hold, _add_wandb, _add_print_estimator,
)
"""`MIGRATIONS[i]` turns a version i + 1 config into a version i + 2 one"""
RUN_VERSION = 1 + len(MIGRATIONS)
"""the version `learn.runs.folder.save_config` writes"""


def migrate(data: dict, version: int) -> dict:
    """The config `data` of format version `version` (1 to RUN_VERSION) as a RUN_VERSION config (a new
    dict; `data` is left as it is)."""
    if not 1 <= version <= RUN_VERSION:
        raise ValueError(f"run format version {version} is not one of 1 to {RUN_VERSION}")
    for migration in MIGRATIONS[version - 1:]:
        data = migration(data)
    return data
