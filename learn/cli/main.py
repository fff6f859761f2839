"""`learn ...`: the simulation side's command line (render a design, run a scripted demonstration;
`train` and `eval` come from `learn.cli.train`).

Exit codes, as in `fab`: 0 success, 1 unusable input (a library error: unknown names, a bad design
vector; the message names the problem), 2 a usage error (click). This module and the commands' options
import no torch, pybullet, trimesh or scipy (each command imports what it runs), so `--help` is quick.
"""

from __future__ import annotations

import json
from pathlib import Path

import click
import numpy as np

from learn.common.atomic_files import replace_into
from learn.common.names import HANDS
from learn.common.package_version import package_version
from learn.design.params import DesignError
from learn.design.spaces import DESIGN_SPACES
from learn.objects.folders import ObjectError
from learn.objects.task_options import object_option, task_option, task_or_object


def _save_png(image: np.ndarray, out: Path) -> None:
    """Write atomically so a failed render never leaves a truncated PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    try:
        replace_into(out, lambda tmp: plt.imsave(tmp, image, format="png"))
    except OSError as exc:
        raise click.ClickException(f"cannot write {out}: {exc}") from None


def _parse_vector(text: str) -> list[float]:
    try:
        values = json.loads(text)
    except json.JSONDecodeError as exc:
        raise DesignError(f"--params must be a JSON list of numbers, e.g. '[0.1, -0.3]': {exc}") from None
    if not isinstance(values, list) or not all(isinstance(v, (int, float)) for v in values):
        raise DesignError("--params must be a JSON list of numbers, e.g. '[0.1, -0.3]'")
    return [float(v) for v in values]


@click.group()
@click.version_option(package_version(), prog_name="learn", message="%(prog)s %(version)s")
def main() -> None:
    """Learn adaptations and their use in simulation."""


@main.command()
@task_option(default="box")
@object_option()
@click.option("--hand", type=click.Choice(HANDS), default="panda", show_default=True)
@click.option("--design", "design_space", type=click.Choice(sorted(DESIGN_SPACES)), default="handle",
              show_default=True)
@click.option("--params", "params_text", default=None,
              help="Normalised design vector in [-1, 1]^d as JSON (default: the space's centre).")
@click.option("--out", type=click.Path(dir_okay=False, path_type=Path), required=True)
def render(task, object_dir, hand, design_space, params_text, out):
    """Render the scene with an adaptation to a PNG (headless TinyRenderer)."""
    task = task_or_object(task, object_dir) or "box"
    from learn.design.print_cost import PAPER
    from learn.sim.envs import AdaptationEnv, EnvConfig
    from learn.sim.hands import HandError

    try:
        # any design is drawn as given: the objective's budgets are training's, not the picture's
        env = AdaptationEnv(EnvConfig(task=task, hand=hand, design_space=design_space, init_noise_m=0.0,
                                      cost=PAPER))
        dim = env.space.dim
        action = _parse_vector(params_text) if params_text is not None else [0.0] * dim
        env.reset(seed=0)
        _, _, _, _, info = env.step({"design": np.asarray(action) if dim else np.zeros(1)})
        image = env.render(width=640, height=480)
        env.close()
    except (DesignError, ObjectError, HandError) as exc:
        raise click.ClickException(str(exc)) from None
    _save_png(image, out)
    if info["clipped"]:
        click.echo(f"note: design entries {info['clipped']} were outside [-1, 1] and were clipped")
    click.echo(f"{task}/{hand}/{design_space}: {json.dumps(info['design'])}")
    click.echo(f"wrote {out}")


@main.command()
@task_option(default="drawer, or the run's task")
@object_option()
@click.option("--hand", type=click.Choice(HANDS), default=None, help="[default: panda, or the run's hand]")
@click.option("--no-adaptation", is_flag=True, help="Run the same script on the bare object.")
@click.option("--run", "run_dir", type=click.Path(path_type=Path, file_okay=False), default=None,
              help="Script the task with this run folder's learned design (its design.json) instead, under "
                   "the conditions it trained in (its config.json: friction, start noise): can the "
                   "part do the task, whatever its policy learned?")
@click.option("--episodes", type=click.IntRange(1, 100), default=3, show_default=True)
@click.option("--out", type=click.Path(dir_okay=False, path_type=Path), default=None,
              help="Also write a PNG of the last episode's final state.")
def demo(task, object_dir, hand, no_adaptation, run_dir, episodes, out):
    """Run the scripted demonstration with its hand-picked adaptation (or a run's design) and report
    success."""
    task = task_or_object(task, object_dir)
    from learn.design.print_cost import PAPER
    from learn.sim.demos import DemoError, run_demo
    from learn.sim.envs import AdaptationEnv, EnvConfig
    from learn.sim.hands import HandError

    space_name, action, task, hand = _demo_design(task, hand, no_adaptation, run_dir)
    config = EnvConfig(task=task, hand=hand, design_space=space_name, cost=PAPER)  # the script's part as given
    if run_dir is not None:
        from learn.runs.folder import RunError, trained_conditions

        try:
            config = trained_conditions(run_dir, config)
        except RunError as exc:
            raise click.ClickException(str(exc)) from None
    wins = 0
    try:
        env = AdaptationEnv(config)
        for seed in range(episodes):
            result = run_demo(env, action, seed=seed)
            wins += result.success
            click.echo(f"episode {seed}: success={result.success} steps={result.steps} "
                       f"return={result.episode_return:.1f} state={result.final_state:.3f}")
    except (DemoError, ObjectError, DesignError, HandError) as exc:
        raise click.ClickException(str(exc)) from None
    if out is not None:
        _save_png(env.render(width=640, height=480), out)
        click.echo(f"wrote {out}")
    env.close()
    setting = "" if config.friction == EnvConfig.friction else f", friction {config.friction:g}"
    click.echo(f"{task} {hand} ({space_name}{setting}): {wins}/{episodes} successful")


def _demo_design(task, hand, no_adaptation: bool, run_dir: Path | None):
    """(design space, design action, task, hand) that `demo` scripts."""
    from learn.design.design_file import DesignFileError, load_design
    from learn.design.spaces import get_design_space
    from learn.objects.catalogue import task_label
    from learn.sim.demos import DEMO_DESIGNS

    if run_dir is None:
        task, hand = task or "drawer", hand or "panda"
        try:
            label = task_label(task)  # a broken object folder says so first
        except ObjectError as exc:
            raise click.ClickException(str(exc)) from None
        if task not in DEMO_DESIGNS:
            raise click.ClickException(f"{label} has no scripted demonstration; only {', '.join(DEMO_DESIGNS)} have one")
        space_name, params = ("none", None) if no_adaptation else DEMO_DESIGNS[task]
        return space_name, (get_design_space(space_name).encode(params) if params else []), task, hand
    if no_adaptation:
        raise click.UsageError("--run scripts the run's design; --no-adaptation the bare object: pick one")
    try:
        design = load_design(run_dir)
    except DesignFileError as exc:
        raise click.ClickException(str(exc)) from None
    for name, given, learned in (("task", task, design.task), ("hand", hand, design.hand)):
        if given is not None and given != learned:
            raise click.ClickException(f"--{name} {given}, but {run_dir} learned its design for {learned}")
    return design.design_space, list(design.action), design.task, design.hand


@main.command()
@click.argument("results", type=click.Path(path_type=Path, file_okay=False))
@click.option("--out", type=click.Path(path_type=Path, file_okay=False), default=None,
              help="where the PNGs go [default: the results folder]")
def plot(results, out):
    """Figures 3-5 of the paper from a sweep's results folder (PNG)."""
    from learn.experiments.plots import plot_results, skip_reason
    from learn.runs.records import ResultsError

    try:
        written = plot_results(results, out)
    except (ResultsError, OSError) as exc:
        raise click.ClickException(f"cannot plot {results}: {exc}") from None
    for name, path in written.items():
        click.echo(f"wrote {path}" if path is not None else f"skipped {name}: {skip_reason(name)}")


@main.command()
@click.argument("results", nargs=-1, required=True, type=click.Path(path_type=Path, file_okay=False))
@click.option("--out", type=click.Path(path_type=Path, file_okay=False), required=True,
              help="where RESULTS.md and its figures go, e.g. docs/")
@click.option("--spec", "specs", multiple=True, type=click.Path(path_type=Path, dir_okay=False, exists=True),
              help="a sweep spec the grid's completeness is counted against (repeatable) [default: sweeps/*.toml]")
def report(results, out, specs):
    """RESULTS.md from one or more results folders: the paper's claims with verdicts from the runs, tables,
    figures."""
    from learn.experiments.plots import skip_reason
    from learn.experiments.report import write_report
    from learn.runs.records import ResultsError

    try:
        written = write_report(list(results), out, list(specs) or None)
    except (ResultsError, OSError) as exc:
        raise click.ClickException(f"cannot report on {' '.join(map(str, results))}: {exc}") from None
    for name, path in written.items():
        click.echo(f"wrote {path}" if path is not None else f"skipped {name}: {skip_reason(name)}")


def _register_training_commands() -> None:
    from learn.cli.objects import object_group
    from learn.cli.train import eval_command, sweep_command, train_command

    main.add_command(train_command)
    main.add_command(eval_command)
    main.add_command(sweep_command)
    main.add_command(object_group)


_register_training_commands()


if __name__ == "__main__":
    main()
