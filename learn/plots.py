"""`learn plot results/<sweep>`: the paper's figures from a sweep's run folders, as PNG files.

Runs are read from the run folders (`learn.results_data`, as `learn report` reads them), so the two
commands draw the same figures.

- `fig3_success.png`: one panel per environment (task x hand), training success against
  environment steps, ours and random per design space, no adaptation and CMA-ES; mean +- standard
  error over seeds (friction 1.0 runs).
- `fig4_low_friction.png`: the Panda environments at friction 0.3: ours, random, Control UP and
  Control UP + CMA-ES.
- `fig5_designs_<space>.png`: a 2 x 3 gallery per design space, the learned design of the first
  seed of method "ours" in each environment, rendered from its `design.json`.
- `results.md`: one row per group of seeds (environment, design space, method, friction, setting):
  evaluation success mean +- standard error, final training success, steps to 80 % training
  success, wall time.
Variants of the paper's setting (a priced design step, names ending -w<weight>-b<budget>; gripper
hysteresis, -g<band>; a demonstration start, -d<n>; PPO settings other than the preset's, -ppo.<key>=<value>)
are in the table, not in the figures. A figure
whose runs are not in the results is skipped (and said so); curves are interpolated on a common step
grid up to the shortest run of their group.
"""

from __future__ import annotations

import io
import json
from collections import defaultdict
from pathlib import Path

import numpy as np

from learn.atomic_files import write_bytes_atomic, write_text_atomic
from learn.hands import HANDS
from learn.objects import TASKS
from learn.results_data import RunRecord, group_runs, load_results

LOW_FRICTION = 0.3
GALLERY_SPACES = ("primitive", "handle", "mesh", "mesh_axes", "chain")
GRID_POINTS = 60
GALLERY_PX = (480, 360)
STYLES = {  # (method, design) -> colour per design space family, line style per method
    "ours": "-", "random": "--", "cmaes": ":", "control-up": "-.", "up-cmaes": (0, (1, 1)),
}
SPACE_COLOURS = {"primitive": "tab:blue", "handle": "tab:orange", "mesh": "tab:green", "mesh_axes": "tab:olive",
                 "chain": "tab:red", "none": "tab:gray"}


def _free(runs: list[RunRecord]) -> list[RunRecord]:
    """The runs in the paper's setting (`RunRecord.variant`: no priced design step, hysteresis,
    demonstration start or PPO settings of their own)."""
    return [r for r in runs if not r.variant]


def _mean_se(values: list[float]) -> str:
    values = np.asarray(values, dtype=float)
    if len(values) < 2:
        return f"{values.mean():.2f}"
    return f"{values.mean():.2f} +- {values.std(ddof=1) / np.sqrt(len(values)):.2f}"


def results_table(runs: list[RunRecord]) -> str:
    """Markdown: one row per group of seeds (see the module docstring)."""
    lines = ["| environment | design | method | friction | setting | seeds | eval success | final train success "
             "| steps to 80 % (median of those reaching it) | wall min |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for key, members in group_runs(runs).items():
        reached = [m.steps_to_80 for m in members if m.steps_to_80 is not None]
        to80 = f"{int(np.median(reached))} ({len(reached)}/{len(members)})" if reached else f"- (0/{len(members)})"
        wall = np.nanmean([m.wall_s for m in members]) if any(np.isfinite(m.wall_s) for m in members) else np.nan
        lines.append(
            f"| {key.env} | {key.design} | {key.method} | {key.friction:g} | {key.variant or '-'} | "
            f"{', '.join(str(m.cell.seed) for m in members)} | "
            f"{_mean_se([m.eval_success for m in members])} | "
            f"{_mean_se([m.final_success for m in members])} | {to80} | "
            f"{'-' if np.isnan(wall) else f'{wall / 60:.0f}'} |")
    return "\n".join(lines) + "\n"


def mean_and_error(curves: list[RunRecord]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Steps grid, mean success and its standard error over the curves (0 for a single seed)."""
    end = min(c.steps[-1] for c in curves)
    grid = np.linspace(0.0, end, GRID_POINTS)
    values = np.array([np.interp(grid, c.steps, c.success, left=0.0) for c in curves])
    error = values.std(axis=0, ddof=1) / np.sqrt(len(curves)) if len(curves) > 1 else np.zeros(len(grid))
    return grid, values.mean(axis=0), error


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path) -> Path:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=100)
    _pyplot().close(fig)
    return write_bytes_atomic(path, buffer.getvalue())


def _thousands(steps: float, _position=None) -> str:
    return f"{steps / 1000:g}k" if steps else "0"


def _panel(ax, curves: list[RunRecord], title: str, all_curves: list[RunRecord]) -> int:
    """One environment's curves; `all_curves` (the whole figure's) sets an empty panel's step axis."""
    groups: dict[tuple[str, str], list[RunRecord]] = defaultdict(list)
    for c in curves:
        groups[(c.cell.method, c.cell.design)].append(c)
    for (method, design), members in sorted(groups.items()):
        grid, mean, error = mean_and_error(members)
        label = "no adaptation" if design == "none" else f"{method} / {design}"
        colour = SPACE_COLOURS.get(design, "black")
        ax.plot(grid, mean, color=colour, ls=STYLES.get(method, "-"), label=f"{label} (n={len(members)})")
        ax.fill_between(grid, mean - error, mean + error, color=colour, alpha=0.15)
    ax.set(title=title, xlabel="environment steps", ylabel="success rate", ylim=(-0.02, 1.02))
    ax.xaxis.set_major_formatter(_thousands)  # six-digit step counts run into each other
    if groups:
        ax.legend(fontsize=6)
    else:  # without a curve the axis would default to [0, 1] steps
        ax.set_xlim(0, max((c.trained_steps for c in all_curves), default=1))
        ax.text(0.5, 0.5, "no finished runs yet", transform=ax.transAxes, ha="center", va="center", color="grey")
    return len(groups)


def plot_figure3(curves: list[RunRecord], path: Path) -> Path | None:
    chosen = [c for c in curves if c.cell.friction != LOW_FRICTION and c.cell.method in ("ours", "random", "cmaes")]
    return _success_grid(chosen, HANDS, "", "Figure 3: success over training (mean +- s.e. over seeds)",
                         (15, 8), path)


def plot_figure4(curves: list[RunRecord], path: Path) -> Path | None:
    chosen = [c for c in curves if c.cell.friction == LOW_FRICTION and c.cell.hand == "panda"]
    return _success_grid(chosen, ("panda",), f", friction {LOW_FRICTION}",
                         "Figure 4: low friction (mean +- s.e. over seeds)", (15, 4.2), path)


def _success_grid(chosen: list[RunRecord], hands, panel_suffix: str, title: str, figsize, path: Path) -> Path | None:
    """One success-over-training panel per hand (rows) and task (columns); None if nothing is chosen."""
    if not chosen:
        return None
    plt = _pyplot()
    fig, axes = plt.subplots(len(hands), len(TASKS), figsize=figsize, squeeze=False)
    for i, hand in enumerate(hands):
        for j, task in enumerate(TASKS):
            _panel(axes[i][j], [c for c in chosen if c.cell.task == task and c.cell.hand == hand],
                   f"{hand} / {task}{panel_suffix}", chosen)
    fig.suptitle(title)
    fig.tight_layout()
    return _save(fig, path)


def plot_gallery(curves: list[RunRecord], space: str, path: Path) -> Path | None:
    """The learned design of the first seed of "ours" per environment, rendered (TinyRenderer)."""
    from learn.envs import AdaptationEnv, EnvConfig
    from learn.print_cost import PAPER

    chosen = {}
    for c in sorted(curves, key=lambda c: c.cell.seed):
        if c.cell.design == space and c.cell.method == "ours" and c.cell.friction != LOW_FRICTION:
            chosen.setdefault((c.cell.hand, c.cell.task), c)
    if not chosen:
        return None
    plt = _pyplot()
    fig, axes = plt.subplots(len(HANDS), len(TASKS), figsize=(12, 6.4), squeeze=False)
    for i, hand in enumerate(HANDS):
        for j, task in enumerate(TASKS):
            ax = axes[i][j]
            ax.set_axis_off()
            run = chosen.get((hand, task))
            if run is None:
                ax.set_title(f"{hand} / {task}: no run", fontsize=9)
                continue
            action = json.loads((run.run_dir / "design.json").read_text())["action"]
            # The paper's free design step, as these runs trained: the default budget would refuse their designs.
            env = AdaptationEnv(EnvConfig(task=task, hand=hand, design_space=space, init_noise_m=0.0, cost=PAPER))
            try:
                env.reset(seed=0)
                env.step({"design": np.asarray(action, float) if action else np.zeros(1)})
                image = env.render(width=2 * GALLERY_PX[0], height=2 * GALLERY_PX[1])
                top, left = GALLERY_PX[1] // 2, GALLERY_PX[0] // 2  # the object sits mid-frame: zoom 2x
                ax.imshow(image[top:top + GALLERY_PX[1], left:left + GALLERY_PX[0]])
            finally:
                env.close()
            ax.set_title(f"{hand} / {task} (seed {run.cell.seed})", fontsize=9)
    fig.suptitle(f"Figure 5: learned {space} designs")
    fig.tight_layout()
    return _save(fig, path)


def write_figures(runs: list[RunRecord], out: Path) -> dict[str, Path | None]:
    """Figures 3-5 of the runs in the paper's setting into `out`; None for a figure none of the runs
    belongs to (and its file from an earlier call is removed, so a folder never shows stale figures)."""
    runs = _free(runs)
    written = {"fig3_success.png": plot_figure3(runs, out / "fig3_success.png"),
               "fig4_low_friction.png": plot_figure4(runs, out / "fig4_low_friction.png")}
    for space in GALLERY_SPACES:
        name = f"fig5_designs_{space}.png"
        written[name] = plot_gallery(runs, space, out / name)
    for name, path in written.items():
        if path is None:
            (out / name).unlink(missing_ok=True)
    return written


def plot_results(results: Path, out: Path | None = None) -> dict[str, Path | None]:
    """`results.md` and every figure into `out` (default: the results folder); values are None for
    skipped figures. Raises ResultsError for a folder without finished runs."""
    results = Path(results)
    out = results if out is None else Path(out)
    runs = list(load_results(results).runs)
    return {"results.md": write_text_atomic(out / "results.md", results_table(runs))} | write_figures(runs, out)
