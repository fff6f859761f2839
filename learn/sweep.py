"""`learn sweep SPEC.toml`: a grid of training runs, resumable, with one summary row per run.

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
                                   # ends in -w<weight>-b<budget>[-m<grams>][-sf<floor>] beside the free ones

Order: seed-major, then friction, then method (every environment's "ours" before its baselines), then
task, hand, design; a sweep stopped early holds every environment's first seed. Control UP + CMA-ES
cells wait for their Control UP run: they start in a second wave of each seed. results/ keeps a
Control UP run's policy (up-cmaes starts from it); one kept without it is trained again under
runs/.rebuilt/ and its policy taken only if the curve is reproduced bit for bit.

Each cell becomes `results/<name>/runs/<task>-<hand>-<design>-<method>-s<seed>-f<friction>/`, a
normal run folder. A cell whose final policy exists is skipped (and evaluated if it has no
`eval.json`); one with checkpoints is resumed; others start. So a second invocation after a kill
completes the grid. Several specs may share one results folder (`--out`): each keeps the
others' rows of `summary.csv`. Sweeps may run side by side, of overlapping specs or of one spec: a
cell that another process is training (`learn.run_lock`, runs/.locks/) is passed over with a line
saying so, and the next invocation picks it up. `summary.csv` is rewritten (atomically) after every
finished run: config, final and best training success, steps to 80 % training success, evaluation
success and return, wall time.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import itertools
import json
import os
import shutil
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import tomllib

from learn import runs
from learn.atomic_files import write_text_atomic
from learn.curve_measures import final_mean, steps_to_mark, steps_to_sustained_mark
from learn.design_spaces import DESIGN_SPACES
from learn.hands import HANDS
from learn.methods import METHODS, WITHOUT_ADAPTATION
from learn.metrics import compare_metrics, read_metrics
from learn.objects import ObjectError, load_object, object_names, task_label, task_name
from learn.print_cost import OBJECTIVES, PrintCostConfig
from learn.run_lock import RunBusyError, hold_run
from learn.train_config import PRESETS, ConfigError, DemoStartConfig, ppo_config

SPEC_KEYS = {"name", "tasks", "objects", "hands", "designs", "methods", "seeds", "frictions", "steps", "eval_episodes",
             "preset", "steps_per_env", "ppo", "cost", "gripper_deadband", "demo", "objective"}
SUMMARY_FILE = "summary.csv"
REBUILT_DIR = ".rebuilt"  # runs/.rebuilt/<run>: a Control UP run trained again for its policy
SUMMARY_COLUMNS = ("run", "task", "hand", "design", "method", "seed", "friction", "steps", "final_success",
                   "best_success", "steps_to_80", "eval_success", "eval_return", "wall_s",
                   "steps_to_80_sustained", "final10_success")  # new columns go last: old readers keep working


class SweepError(ValueError):
    """A spec that cannot be run (unreadable, unknown keys or values)."""


def price_tag(cost: PrintCostConfig) -> str:
    """The run-name suffix of a priced design step, e.g. "w1-b0" (weight per gram, print-minute budget,
    then "-r0" if a refusal just over the budget is not a full invalid design, "-a80000" if the budget
    anneals over 80000 steps, "-m20" for a 20 g filament budget, "-sf3" for a strength floor of 3);
    "" when the print is free."""
    if not cost.active:
        return ""
    refusal = f"-r{cost.refusal_at_budget:g}" if cost.refusal_at_budget != 1.0 else ""
    anneal = f"-a{cost.budget_anneal_steps}" if cost.budget_anneal_steps else ""
    grams = f"-m{cost.max_grams:g}" if cost.max_grams else ""
    floor = f"-sf{cost.min_safety_factor:g}" if cost.min_safety_factor else ""
    return f"w{cost.material_weight_per_g:g}-b{cost.max_print_min:g}{refusal}{anneal}{grams}{floor}"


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


def run_cell(cell: Cell, run_dir: Path, spec: SweepSpec) -> dict:
    """Train (or resume, or skip) one cell, evaluate it, and return its summary row; a cell that another
    process is training (or whose Control UP run it is training) is passed over, as {"run", "busy"}."""
    try:
        with hold_run(run_dir):
            return _run_cell(cell, run_dir, spec)
    except RunBusyError as exc:
        return {"run": cell.name, "busy": str(exc)}


def _run_cell(cell: Cell, run_dir: Path, spec: SweepSpec) -> dict:
    from learn.evaluate import evaluate
    from learn.methods import train_run
    from learn.train_config import CmaesConfig, make_config

    # up-cmaes builds on the same cell's Control UP run (earlier in the grid's order).
    up_run = str(run_dir.parent / _up_cell(cell).name) if METHODS[cell.method].starts_from else ""
    try:
        cfg = make_config(cell.task, cell.hand, cell.design, method=cell.method, seed=cell.seed, steps=cell.steps,
                          preset=spec.preset, friction=cell.friction, cmaes=CmaesConfig(up_run=up_run),
                          cost=spec.cost_config, gripper_deadband=cell.gripper_deadband,
                          demo=spec.demo_config, **spec.ppo)
    except ConfigError as exc:
        raise SweepError(f"the spec's [ppo] table: {exc}") from None
    eval_path = run_dir / "eval.json"
    # A finished run kept without its policy and checkpoints is done as well: training it again would
    # overwrite its results.
    if not runs.is_finished(run_dir, cfg):
        if up_run:
            with hold_run(Path(up_run)):  # not while another sweep trains it
                restore_up_policy(Path(up_run))
        train_run(cfg, run_dir, resume=run_dir.is_dir() and bool(runs.list_checkpoints(run_dir)))
    elif runs.load_config(run_dir) != cfg:
        raise SweepError(f"{run_dir} holds another run than the spec's {cell.name}: move it away")
    result = json.loads(eval_path.read_text()) if eval_path.is_file() else None
    if result is None or result.get("episodes") != spec.eval_episodes:
        if not (run_dir / runs.POLICY_FILE).is_file():
            raise SweepError(f"{run_dir} is finished but its policy is not kept: it cannot be evaluated "
                             f"over the spec's {spec.eval_episodes} episodes")
        result = evaluate(run_dir, spec.eval_episodes)
    return summary_row(cell, run_dir, result)


def restore_up_policy(up_dir: Path) -> None:
    """Give a finished Control UP run kept without its policy (results/ from before Control UP
    policies were kept, or a machine lost with its ignored files) that policy back, for the up-cmaes run
    that starts from it: the run is trained again from its config.json under runs/.rebuilt/ (training
    is deterministic) and its policy moved in only if the curve matches the kept one bit for bit. The
    curve so far is compared at every checkpoint, so a retraining that parts from it stops there."""
    from learn.methods import train_run

    if (up_dir / runs.POLICY_FILE).is_file() or not runs.folder_is_finished(up_dir):
        return  # up-cmaes's own check names a missing or unfinished Control UP run
    cfg = runs.load_config(up_dir)
    rebuilt = up_dir.parent / REBUILT_DIR / up_dir.name

    def check_curve(run_dir: Path, whole: bool = False) -> None:
        """Raise unless `run_dir`'s curve so far (or, `whole`, all of it) is the kept one."""
        match = compare_metrics(run_dir, up_dir)
        if match.identical or (match.first_difference is None and not whole):
            return
        where = (f"iteration {match.first_difference + 1}, {match.column}" if match.first_difference is not None
                 else f"{match.rows} iterations against {match.reference_rows}")
        raise SweepError(f"{up_dir} has no policy, and training it again in {rebuilt} did not reproduce its curve "
                         f"({where}): compare the two, then move one of them away")

    if not runs.is_finished(rebuilt, cfg):
        resume = rebuilt.is_dir() and bool(runs.list_checkpoints(rebuilt))
        if resume:
            check_curve(rebuilt)
        print(f"{up_dir.name}: its policy is not kept; training it again for its up-cmaes run", flush=True)
        train_run(cfg, rebuilt, resume=resume, on_checkpoint=check_curve)
    check_curve(rebuilt, whole=True)
    os.replace(rebuilt / runs.POLICY_FILE, up_dir / runs.POLICY_FILE)
    shutil.rmtree(rebuilt)


def summary_row(cell: Cell, run_dir: Path, result: dict) -> dict:
    metrics = read_metrics(run_dir)
    success = [float(r["charts/success_rate"]) for r in metrics]
    steps = [int(r["env_steps"]) for r in metrics]
    return {"run": cell.name, "task": cell.label, "hand": cell.hand, "design": cell.design, "method": cell.method,
            "seed": cell.seed, "friction": cell.friction, "steps": steps[-1],
            "final_success": success[-1], "best_success": max(success), "steps_to_80": steps_to_mark(steps, success),
            "eval_success": result["success_rate"], "eval_return": round(result["mean_return"], 3),
            "wall_s": float(metrics[-1]["time/wall_s"]),
            "steps_to_80_sustained": steps_to_sustained_mark(steps, success),
            # a mean of sixteenths over 10 iterations needs 5 decimals; rounding drops float noise only
            "final10_success": round(final_mean(success), 6)}


def write_summary(path: Path, rows: list[dict]) -> Path:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=SUMMARY_COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(sorted(rows, key=lambda r: r["run"]))
    return write_text_atomic(path, buffer.getvalue())


BACKENDS = ("local", "ray")


def run_sweep(spec: SweepSpec, out: Path, report=print, backend: str = "local", jobs: int = 1,
              address: str | None = None) -> list[dict]:
    """Run every cell of the grid; `report(line)` gets a progress line per finished run.

    local: `jobs` runs at a time in this machine's processes (each run has its own `num_envs`
    environment workers, so 1 fits a 2-core machine). ray: every run is a Ray task needing `num_envs`
    CPUs, on a local Ray (`address=None`) or a cluster (`address`; `out` must then be a folder all
    nodes share). Runs are deterministic, so both backends give the same results for the same spec."""
    if backend not in BACKENDS:
        raise SweepError(f"unknown backend {backend!r}; choose one of {list(BACKENDS)}")
    if jobs < 1:
        raise SweepError("jobs must be >= 1")
    total = len(spec.cells())
    rows, names = [], {c.name for c in spec.cells()}
    for wave in spec.waves():
        jobs_in = [(cell, out / "runs" / cell.name, spec) for cell in wave]
        finished = _run_ray(jobs_in, address) if backend == "ray" else _run_local(jobs_in, jobs)
        for row in finished:
            if "busy" in row:
                report(f"[passed over] {row['busy']}: run the sweep again once it is done")
                continue
            rows.append(row)
            # Re-read just before writing: another spec's sweep may be writing the same folder.
            write_summary(out / SUMMARY_FILE, _kept_rows(out, names, {r["run"] for r in rows}) + rows)
            to80 = "-" if row["steps_to_80"] is None else f"{row['steps_to_80']}"
            report(f"[{len(rows)}/{total}] {row['run']}: eval success {row['eval_success']:.2f}, "
                   f"train final {row['final_success']:.2f}, steps to 80 % {to80}, {row['wall_s'] / 60:.1f} min")
    return rows


def summarize_sweep(spec: SweepSpec, out: Path) -> list[dict]:
    """Rebuild the spec's rows of `summary.csv` from its finished, evaluated runs; train nothing."""
    rows = []
    for cell in spec.cells():
        run_dir = out / "runs" / cell.name
        eval_path = run_dir / "eval.json"
        if runs.folder_is_finished(run_dir) and eval_path.is_file():
            result = json.loads(eval_path.read_text())
            if result.get("episodes") == spec.eval_episodes:
                rows.append(summary_row(cell, run_dir, result))
    names = {c.name for c in spec.cells()}
    write_summary(out / SUMMARY_FILE, _kept_rows(out, names, rewritten=names) + rows)
    return rows


@dataclass(frozen=True)
class CellState:
    cell: Cell
    state: str  # "done", "started" or "to do"
    resumable_steps: int  # steps of its own budget trained at its latest checkpoint (0 unless started)
    wall_s: float | None  # training wall time of a done run (its metrics.csv), None otherwise
    rebuild_steps: int = 0  # up-cmaes: steps of its Control UP run to train again first (policy not kept)

    @property
    def steps_left(self) -> int:
        if self.state == "done":
            return 0
        return max(self.cell.steps - self.resumable_steps, 0) + self.rebuild_steps


@dataclass(frozen=True)
class GridProgress:
    """Where a spec's grid stands in a results folder, and how much training it still needs."""

    cells: tuple[CellState, ...]

    def count(self, state: str) -> int:
        return sum(c.state == state for c in self.cells)

    @property
    def steps_left(self) -> int:
        return sum(c.steps_left for c in self.cells)

    @property
    def seconds_per_step(self) -> float | None:
        """The median over the done runs with a recorded wall time (under whatever load they ran)."""
        rates = sorted(c.wall_s / c.cell.steps for c in self.cells if c.state == "done" and c.wall_s)
        return rates[len(rates) // 2] if rates else None

    def summary(self) -> str:
        text = (f"{len(self.cells)} runs: {self.count('done')} done, {self.count('started')} started, "
                f"{self.count('to do')} to do; {self.steps_left / 1e6:.2f}M environment steps left")
        rate = self.seconds_per_step
        if self.steps_left and rate:
            text += (f"; about {self.steps_left * rate / 3600:.1f} h of training at {rate * 1000:.1f} s per 1k steps "
                     f"(the median of its done runs, at the load they ran under)")
        return text


def grid_progress(spec: SweepSpec, out: Path) -> GridProgress:
    states = []
    for cell in spec.cells():
        run_dir = out / "runs" / cell.name
        if runs.folder_is_finished(run_dir):
            states.append(CellState(cell, "done", cell.steps, _wall_s(run_dir)))
        elif run_dir.is_dir():
            states.append(CellState(cell, "started", _trained_steps(cell, run_dir), None, _rebuild_steps(cell, out)))
        else:
            states.append(CellState(cell, "to do", 0, None, _rebuild_steps(cell, out)))
    return GridProgress(tuple(states))


def _trained_steps(cell: Cell, run_dir: Path) -> int:
    """Steps of the run's own budget at its latest checkpoint: an up-cmaes run's step count starts at
    its Control UP run's (read from the sibling folder, not the config's path: a sweep run with a
    relative --out stored one relative to where it ran)."""
    checkpoints = runs.list_checkpoints(run_dir)
    if not checkpoints:
        return 0
    start = 0
    if METHODS[cell.method].starts_from:
        start = runs.last_logged_steps(run_dir.parent / _up_cell(cell).name) or 0
    return max(checkpoints[-1][0] - start, 0)


def _up_cell(cell: Cell) -> Cell:
    """The run a cell of a method that builds on another starts from (an up-cmaes cell's Control UP run)."""
    return dataclasses.replace(cell, method=METHODS[cell.method].starts_from)


def _rebuild_steps(cell: Cell, out: Path) -> int:
    """An up-cmaes cell's Control UP run finished but kept without its policy is trained again before
    the cell starts (`restore_up_policy`): those steps, less a retraining's latest checkpoint."""
    if not METHODS[cell.method].starts_from:
        return 0
    up_cell = _up_cell(cell)
    up_dir = out / "runs" / up_cell.name
    if not runs.folder_is_finished(up_dir) or (up_dir / runs.POLICY_FILE).is_file():
        return 0
    rebuilt = up_dir.parent / REBUILT_DIR / up_dir.name
    checkpoints = runs.list_checkpoints(rebuilt) if rebuilt.is_dir() else []
    return max(up_cell.steps - (checkpoints[-1][0] if checkpoints else 0), 0)


def _wall_s(run_dir: Path) -> float | None:
    try:
        rows = read_metrics(run_dir)
        return float(rows[-1]["time/wall_s"]) if rows else None
    except (OSError, KeyError, ValueError):
        return None


def _kept_rows(out: Path, names: set[str], rewritten: set[str]) -> list[dict]:
    """Rows of the existing summary kept beside the ones being written (`rewritten`): other specs' runs
    (several specs may share a results folder, a campaign run in phases) and this spec's (`names`)
    runs still finished there: a restarted sweep reaches its done runs one by one, and until it does
    their rows stay."""
    path = out / SUMMARY_FILE
    if not path.is_file():
        return []
    with path.open(newline="") as handle:
        return [row for row in csv.DictReader(handle) if row["run"] not in rewritten
                and (row["run"] not in names or runs.folder_is_finished(out / "runs" / row["run"]))]


def _run_cell_args(args) -> dict:
    return run_cell(*args)


def _exit_with_parent(parent_pid: int) -> None:
    """Pool worker initializer: stop when the sweep that started this worker is gone (killed even
    with SIGKILL), instead of training on unseen as an orphan. The run resumes from its last
    checkpoint next time; its environment workers stop when their pipes close."""

    def watch():
        while os.getppid() == parent_pid:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch, daemon=True, name="exit-with-sweep").start()


def _run_local(jobs_in: list, jobs: int):
    if jobs == 1:
        for args in jobs_in:
            yield run_cell(*args)
        return
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from multiprocessing import active_children, get_context

    pool = ProcessPoolExecutor(max_workers=jobs, mp_context=get_context("spawn"),
                               initializer=_exit_with_parent, initargs=(os.getpid(),))
    try:
        futures = [pool.submit(_run_cell_args, args) for args in jobs_in]
        for future in as_completed(futures):
            yield future.result()
    except BaseException:
        # Stopped (Ctrl-C, SIGTERM, a failed run): do not wait for the other runs to finish.
        pool.shutdown(wait=False, cancel_futures=True)
        for process in active_children():
            process.terminate()
        raise
    pool.shutdown(wait=True)


def _run_ray(jobs_in: list, address: str | None):
    try:
        import ray
    except ImportError:
        raise SweepError("the ray backend needs Ray: pip install 'ray>=2.9'") from None
    ray.init(address=address, include_dashboard=False, log_to_driver=False, ignore_reinit_error=True,
             configure_logging=False)
    try:
        cpus = 2  # the default num_envs of a run: its environment workers
        task = ray.remote(num_cpus=min(cpus, int(ray.cluster_resources().get("CPU", 1))))(run_cell)
        pending = [task.remote(*args) for args in jobs_in]
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            yield ray.get(done[0])
    finally:
        ray.shutdown()
