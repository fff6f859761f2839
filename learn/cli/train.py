"""`learn train` and `learn eval` (click commands registered on `learn.cli.main.main`).

    learn train --task box --hand panda --design handle --seed 0 --steps 200000 --out runs/box_handle
    learn train --resume runs/box_handle
    learn train --like results/campaign/runs/box-panda-handle-ours-s0-f1 --out runs/again
    learn eval --run runs/box_handle --episodes 50 [--mesh part_m.obj [--frame-json frame.json]]

The project's typed errors (an unusable run folder, design, mesh or configuration) become a
one-line message and exit code 1, as in `fab`; bad options are click's usage errors, exit code 2.
Any other exception is a bug and keeps its traceback. The training stack (torch) and the simulator
(pybullet) are imported by the commands' bodies only, so `learn render` and `learn demo` start without
torch and every `--help` without either.
`python -m learn.cli.train train ...` runs the same commands without the `learn` group.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import math
import shlex
import signal
import sys
from pathlib import Path

import click

from learn.common.names import HANDS
from learn.design.params import DesignError
from learn.design.spaces import DESIGN_SPACES, get_design_space
from learn.methods.registry import METHODS
from learn.objects.folders import ObjectError
from learn.objects.task_options import object_option, task_option, task_or_object


def library_errors() -> tuple[type[Exception], ...]:
    """The typed errors a user's input can cause, shown as one line (exit code 1)."""
    from learn.design.mesh_file import MeshFileError
    from learn.runs.config import ConfigError
    from learn.runs.folder import RunError
    from learn.sim.hands import HandError
    from learn.training.rollouts import RolloutError  # with torch: only the commands that train or evaluate

    return (RunError, DesignError, HandError, ObjectError, RolloutError, MeshFileError, ConfigError)


RUN_OPTIONS = ("task", "object_dir", "hand", "design", "method", "seed", "steps", "preset", "num_envs", "friction",
               "up_run", "material_weight", "max_print_min", "max_grams", "min_safety_factor", "refusal_at_budget",
               "budget_anneal_steps", "no_print_budget", "gripper_deadband", "demo_episodes", "demo_noise",
               "demo_control_std", "demo_design_std", "checkpoint_every", "wandb")
COST_OPTIONS = {"material_weight": "material_weight_per_g", "max_print_min": "max_print_min", "max_grams": "max_grams",
                "min_safety_factor": "min_safety_factor", "refusal_at_budget": "refusal_at_budget",
                "budget_anneal_steps": "budget_anneal_steps"}


def _finite(ctx, param, value):
    """click's FloatRange lets NaN through (every comparison with it is false): refuse it here."""
    if value is not None and value != value:
        raise click.BadParameter("must be a number, not NaN")
    return value


@click.command("train")
@task_option(default="box")
@object_option()
@click.option("--hand", type=click.Choice(HANDS), help="end effector  [default: panda]")
@click.option("--design", type=click.Choice(sorted(DESIGN_SPACES)), help="design space  [default: primitive]")
@click.option("--method", type=click.Choice(list(METHODS)),
              help="; ".join(f"{m.name}: {m.summary}" for m in METHODS.values()) + "  [default: ours]")
@click.option("--up-run", type=click.Path(path_type=Path, file_okay=False),
              help="up-cmaes: the trained Control UP run folder")
@click.option("--no-print-budget", is_flag=True,
              help="the paper's free design step: no print-time, filament or strength budget (also what "
                   "--preset paper means); the options below still set single budgets")
@click.option("--material-weight", callback=_finite, type=click.FloatRange(min=0.0),
              help="design-step penalty per gram of PLA (estimated, learn.design.print_cost)  [default: 0]")
@click.option("--max-print-min", callback=_finite, type=click.FloatRange(min=0.0),
              help="refuse designs estimated to print longer than this on the Ender-3 (minutes; 0: no budget)"
                   "  [default: 90]")
@click.option("--max-grams", callback=_finite, type=click.FloatRange(min=0.0),
              help="refuse designs estimated to take more PLA than this (grams; 0: no budget)  [default: 20]")
@click.option("--min-safety-factor", callback=_finite, type=click.FloatRange(min=0.0),
              help="refuse designs estimated to hold the hand's load limit fewer times over than this "
                   "(learn.design.strength; 0: no floor)  [default: 3]")
@click.option("--refusal-at-budget", callback=_finite, type=click.FloatRange(min=0.0),
              help="a design just over a budget returns this many invalid-design returns, plus one "
                   "per budget further over; 0 scores it like a failed episode  [default: 0]")
@click.option("--budget-anneal-steps", type=click.IntRange(min=0),
              help="start --max-print-min loose (1.5 x the start design's estimate) and tighten it to its "
                   "value over this many steps  [default: 0, the budget from the first step]")
@click.option("--seed", type=int, help="run seed  [default: 0]")
@click.option("--steps", type=click.IntRange(min=1), help="environment steps  [default: 200000]")
@click.option("--out", type=click.Path(path_type=Path), help="run folder to create")
@click.option("--resume", type=click.Path(path_type=Path),
              help="continue this run folder from its last checkpoint")
@click.option("--like", type=click.Path(path_type=Path, file_okay=False),
              help="train the run of this folder's config.json again into --out (results/ keeps no policies: "
                   "this brings a committed run's policy back) and say whether its training curve is the "
                   "same, bit for bit")
@click.option("--preset", type=click.Choice(["default", "paper"]),
              help="PPO hyper-parameters  [default: default]")
@click.option("--workers", "--num-envs", "num_envs", type=click.IntRange(min=1),
              help="environment worker processes (config.json's num_envs)  [default: 2]")
@click.option("--config", "config_file", type=click.Path(path_type=Path, dir_okay=False),
              help="a TOML file of settings (learn/runs/settings.py: a sweep cell's keys, [ppo], [cost] and demo "
                   "tables included); the options given here override it")
@click.option("--friction", callback=_finite, type=click.FloatRange(0.0, 5.0),
              help="adaptation friction  [default: 1.0]")
@click.option("--gripper-deadband", type=click.FloatRange(0.0, 1.0, max_open=True),
              help="gripper hysteresis: close above +B, open below -B, keep the state between  [default: 0]")
@click.option("--demo-episodes", type=click.IntRange(min=0),
              help="start the control actor as a clone of this many scripted demonstrations (executed with "
                   "noise, learn.training.demo_start); they count as training steps  [default: 0, a random actor]")
@click.option("--demo-noise", callback=_finite, type=click.FloatRange(min=0.0),
              help="noise on the demonstrations' executed arm actions  [default: 0.6]")
@click.option("--demo-control-std", callback=_finite, type=click.FloatRange(min=0.0),
              help="the cloned actor's exploration std (0: the preset's)  [default: 0]")
@click.option("--demo-design-std", callback=_finite, type=click.FloatRange(min=0.0),
              help="the design Gaussian's std at the demonstrations' design (0: the preset's)  [default: 0]")
@click.option("--checkpoint-every", type=click.IntRange(min=1),
              help="environment steps between checkpoints; Ctrl-C also writes one, at the end of the iteration "
                   "it lands in  [default: 20000]")
@click.option("--wandb", is_flag=True,
              help="log the metrics rows and the config to Weights & Biases too, in <run>/wandb/ (the wandb "
                   "package: pip install wandb); offline, unless WANDB_MODE says otherwise (WANDB_MODE=online "
                   "after `wandb login`; `wandb sync <run>/wandb/offline-run-*` later); kept in config.json, so "
                   "--resume continues the same W&B run; with --like, the reproduced run logs too")
def train_command(task, object_dir, hand, design, method, seed, steps, out, resume, like, preset, num_envs, friction,
                  up_run, no_print_budget, material_weight, max_print_min, max_grams, min_safety_factor,
                  refusal_at_budget, budget_anneal_steps, gripper_deadband, demo_episodes, demo_noise, demo_control_std,
                  demo_design_std, checkpoint_every, wandb, config_file):
    """Train the design and control policies jointly (PPO) and write a run folder."""
    from learn.common.interrupt import StopRequest, TrainingStopped
    from learn.methods.registry import train_run
    from learn.runs import folder as runs
    from learn.training.ppo import budget_start, starts_in_budget

    errors = library_errors()
    given = {k: v for k, v in locals().items() if k in RUN_OPTIONS and v not in (None, False)}
    task = task_or_object(task, object_dir)
    run_dir = resume if resume is not None else out  # what a Ctrl-C before training names
    try:
        if resume is not None:
            if out is not None or given or like is not None or config_file is not None:
                raise click.UsageError("--resume takes the run from its config.json; pass no other options")
            cfg, run_dir = runs.load_config(resume), resume
        elif like is not None:
            # W&B changes nothing in training: the curve stays comparable
            if out is None or set(given) - {"wandb"} or config_file is not None:
                raise click.UsageError("--like takes the run from its config.json; give --out and no other options "
                                       "but --wandb")
            cfg, run_dir = runs.load_config(like), out
            cfg = dataclasses.replace(cfg, wandb=cfg.wandb or wandb)
        else:
            if out is None:
                raise click.UsageError("give --out (a new run folder) or --resume (an existing one)")
            cfg = _settings(config_file, given, task, no_print_budget).to_config()
            run_dir = out
            # a budget below what any committed run of this cell needed rarely solves anything: say so
            from learn.runs.steps_advice import steps_warning

            advice = steps_warning(cfg.env.task, cfg.env.hand, cfg.env.design_space, cfg.total_steps)
            if advice is not None:
                click.echo(advice, err=True)
            # a budget no design meets: say so before any folder
            if starts_in_budget(cfg) and METHODS[cfg.method].learns_design:
                budget_start(cfg, get_design_space(cfg.env.design_space).initial_action())
        with StopRequest(lambda: click.echo("\nstopping at the end of this iteration to write a checkpoint "
                                            "(Ctrl-C again: stop now, without it)", err=True)) as stop:
            final = train_run(cfg, run_dir, resume=resume is not None, progress=True, stop=stop.requested)
    except errors as exc:
        raise click.ClickException(str(exc)) from None
    except (TrainingStopped, KeyboardInterrupt) as exc:
        click.echo(_stopped_text(run_dir, exc if isinstance(exc, TrainingStopped) else None), err=True)
        sys.exit(130)
    design = {k.removeprefix("design/"): v for k, v in final.items()
              if k.startswith("design/") and k not in ("design/action", "design/std", "design/refused")}
    click.echo(f"{run_dir}: {final.get('env_steps', 0)} steps, success rate "
               f"{float(final.get('charts/success_rate', 0.0)):.2f}, design {_design_text(design)}")
    if like is not None:
        click.echo(_curve_match_text(run_dir, like))


# learn train's options as RunSettings fields (the rest are named alike); grouped ones go into a table
_SETTING_OF = {"object_dir": None, "num_envs": "workers", "no_print_budget": None}
_TABLE_OF = {**{option: ("cost", name) for option, name in COST_OPTIONS.items()},
             "demo_episodes": ("demo", "episodes"), "demo_noise": ("demo", "noise"),
             "demo_control_std": ("demo", "control_std"), "demo_design_std": ("demo", "design_std"),
             "checkpoint_every": ("ppo", "checkpoint_every")}


def _settings(config_file: Path | None, given: dict, task: str | None, no_print_budget: bool):
    """The new run's RunSettings: the defaults, under `config_file`'s, under the options given."""
    from learn.runs.settings import load_settings, settings_from

    chosen: dict = {}
    for option, value in given.items():
        if option in _TABLE_OF:
            table, name = _TABLE_OF[option]
            chosen.setdefault(table, {})[name] = value
        elif _SETTING_OF.get(option, option):
            chosen[_SETTING_OF.get(option, option)] = str(value) if option == "up_run" else value
    if task is not None:
        chosen["task"] = task  # a built-in task, or the object folder --object named
    if no_print_budget:
        chosen["objective"] = "paper"
    return settings_from(load_settings(config_file) if config_file is not None else {}, chosen)


def _design_text(design: dict) -> str:
    """The learned design as a user reads it: lengths in mm to 0.1, angles labelled, names as they are
    ("shape cylinder, width 19.3 mm, length 45.6 mm"); the run's design.json keeps the exact values."""
    if not design:
        return "none"
    words = []
    for key, value in design.items():
        if isinstance(value, str) or not isinstance(value, int | float):
            words.append(f"{key} {value}")
        elif key.endswith("_m"):
            words.append(f"{key.removesuffix('_m').replace('_', ' ')} {value * 1000:.1f} mm")
        elif key.endswith("_rad"):
            words.append(f"{key.removesuffix('_rad').replace('_', ' ')} {math.degrees(value):.1f} deg")
        else:
            words.append(f"{key.replace('_', ' ')} {value:.3g}")
    return ", ".join(words)


def _stopped_text(run_dir: Path, stopped) -> str:
    """What a stopped `learn train` says: where it stopped and the command that goes on from there."""
    from learn.runs.folder import list_checkpoints

    if run_dir is None:
        return "stopped"
    again = f"learn train --resume {shlex.quote(str(run_dir))}"
    if stopped is not None:
        return f"stopped at {stopped.steps} steps with a checkpoint ({stopped.checkpoint}); continue with: {again}"
    if run_dir.is_dir() and list_checkpoints(run_dir):
        return f"stopped without a checkpoint of this iteration; continue from the last one with: {again}"
    return "stopped before the first checkpoint: nothing to continue; the same command starts the run again"


def _curve_match_text(run_dir: Path, reference: Path) -> str:
    from learn.runs.metrics import METRICS_FILE, compare_metrics

    if not (reference / METRICS_FILE).is_file():
        return f"{reference} has no {METRICS_FILE} to compare with"
    try:
        match = compare_metrics(run_dir, reference)
    except (OSError, UnicodeDecodeError, csv.Error) as exc:  # the run is trained: say so, not a traceback
        return f"cannot compare with {reference / METRICS_FILE}: {exc}"
    if match.identical:
        return f"the same training curve as {reference}, bit for bit ({match.rows} iterations; wall times aside)"
    if match.first_difference is None:
        return (f"the same as {reference} for the {min(match.rows, match.reference_rows)} iterations both have "
                f"({match.rows} here, {match.reference_rows} there)")
    return (f"differs from {reference} from iteration {match.first_difference + 1} on ({match.column}; the "
            "code, library versions or machine differ from the ones it was trained with)")


@click.command("eval")
@click.option("--run", "run_dir", required=True, type=click.Path(path_type=Path), help="trained run folder")
@click.option("--episodes", default=50, show_default=True, type=click.IntRange(min=1))
@click.option("--mesh", type=click.Path(path_type=Path, exists=True, dir_okay=False),
              help="use this adaptation mesh (metres) instead of the learned one")
@click.option("--frame-json", type=click.Path(path_type=Path, exists=True, dir_okay=False),
              help="the mesh's frame relative to the attach link, {xyz_m, rpy_rad} or a design.json "
                   "[default: the object's attachment frame]")
@click.option("--num-envs", type=click.IntRange(min=1), help="worker processes [default: the run's]")
@click.option("--checkpoints", is_flag=True,
              help="evaluate every checkpoint (its design mean and policy) instead of the final policy; "
                   "writes eval_curve.json and eval_curve.png")
def eval_command(run_dir, episodes, mesh, frame_json, num_envs, checkpoints):
    """Success rate and mean return of the deterministic policy with the learned design."""
    from learn.design.mesh_file import load_frame
    from learn.training.evaluate import evaluate

    errors = library_errors()
    if frame_json is not None and mesh is None:
        raise click.UsageError("--frame-json only applies with --mesh")
    if checkpoints:
        if mesh is not None:
            raise click.UsageError("--checkpoints evaluates the learned designs; it takes no --mesh")
        from learn.training.eval_curve import evaluate_checkpoints

        def report(point):
            click.echo(f"{point['env_steps']:>8} steps: success {point['success_rate']:.2f}, "
                       f"mean return {point['mean_return']:.1f}")
        try:
            evaluate_checkpoints(run_dir, episodes, num_envs=num_envs, report=report, progress=True)
        except errors as exc:
            raise click.ClickException(str(exc)) from None
        click.echo(f"{run_dir / 'eval_curve.json'}, {run_dir / 'eval_curve.png'}")
        return
    try:
        frame = load_frame(frame_json) if frame_json is not None else None
        result = evaluate(run_dir, episodes, mesh=mesh, frame=frame, num_envs=num_envs, progress=True)
    except errors as exc:
        raise click.ClickException(str(exc)) from None
    click.echo(json.dumps({k: result[k] for k in ("run", "episodes", "success_rate", "mean_return")}))


@click.command("sweep")
@click.argument("spec_path", type=click.Path(path_type=Path, exists=True, dir_okay=False))
@click.option("--out", type=click.Path(path_type=Path), default=None,
              help="results folder [default: results/<spec name>]")
@click.option("--list", "list_only", is_flag=True, help="print the grid's runs and their state, train nothing")
@click.option("--backend", type=click.Choice(["local", "ray"]), default="local", show_default=True)
@click.option("--jobs", type=click.IntRange(min=1), default=1, show_default=True,
              help="runs at a time (local backend)")
@click.option("--address", default=None, help="Ray cluster address (ray backend) [default: a local Ray]")
@click.option("--summary-only", is_flag=True, help="rebuild summary.csv from the finished runs, train nothing")
def sweep_command(spec_path, out, list_only, backend, jobs, address, summary_only):
    """Run a grid of training runs from a TOML spec; resumable (see learn/experiments/sweep_spec.py for the format)."""
    from learn.experiments.sweep import run_sweep
    from learn.experiments.sweep_progress import grid_progress
    from learn.experiments.sweep_spec import load_spec
    from learn.experiments.sweep_summary import summarize_sweep
    from learn.runs.names import SweepError

    # `kill` (SIGTERM) stops a sweep as Ctrl-C does: its runs stop too and resume next time.
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    try:
        spec = load_spec(spec_path)
        out = out or Path("results") / spec.name
        if list_only:
            progress = grid_progress(spec, out)
            for c in progress.cells:
                at = f" ({c.resumable_steps} trained at its checkpoint)" if c.state == "started" else ""
                if c.rebuild_steps:
                    at += f" (and {c.rebuild_steps} to train its Control UP run again: its policy is not kept)"
                click.echo(f"{c.cell.name:<48} {c.cell.steps:>8} steps  {c.state}{at}")
            click.echo(progress.summary())
            return
        if summary_only:
            rows = summarize_sweep(spec, out)
        else:
            rows = run_sweep(spec, out, report=click.echo, backend=backend, jobs=jobs, address=address)
    except (*library_errors(), SweepError) as exc:
        raise click.ClickException(str(exc)) from None
    except KeyboardInterrupt:
        click.echo("stopped: the same command resumes the unfinished runs from their checkpoints", err=True)
        sys.exit(130)
    click.echo(f"{len(rows)} runs; summary: {out / 'summary.csv'}")


@click.group()
def _standalone():
    """train and eval without the `learn` group."""


_standalone.add_command(train_command)
_standalone.add_command(eval_command)
_standalone.add_command(sweep_command)

if __name__ == "__main__":
    _standalone()
