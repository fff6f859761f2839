"""`learn plot results/<sweep>`: the paper's figures from a sweep's run folders, as PNG files.

Runs are read from the run folders (`learn.experiments.groups`, as `learn report` reads them), so the two
commands draw the same figures. Only runs in the paper's setting are drawn; variants (a priced design
step, names ending -w<weight>-b<budget>; gripper hysteresis, -g<band>; a demonstration start, -d<n>;
PPO settings other than the preset's, -ppo.<key>=<value>) are in the table, not in the figures.

- `fig3_success.png`: one panel per environment (task x hand) at friction 1: ours and random per design
  space of the paper (primitive, handle, mesh), no adaptation and CMA-ES.
- `fig3_success_chain.png`: the chain design space (ours and random), in a figure of its own, drawn only
  when every one of its groups has at least `SEEDS_PER_CELL` seeds (and only the hands it ran on).
- `fig4_low_friction.png`: the Panda environments at friction 0.3, each curve beside the same method at
  friction 1 (dashed). Top row ours, random and Control UP, on their own budget; bottom row Control UP +
  CMA-ES, whose steps count its Control UP run's first (the paper's accounting), so its curve starts
  where that run ended.
- `fig5_designs_<space>.png`: `learn.experiments.design_gallery`.
- `results.md`: one row per group of seeds (environment, design space, method, friction, setting).

A curve is the mean over seeds of each seed's training success smoothed by a centred moving average of
`SMOOTH_ITERATIONS` iterations, with its standard error over seeds as a band; seeds are put on a common
step grid where all of them have data (from the latest first iteration to the earliest last), so a curve
starts where its data start and nothing is filled in. Each curve (method, design space) has one colour
in every panel and figure: a design space's hue for ours, a lighter shade of it for random, and a colour
of its own for each baseline.
"""

from __future__ import annotations

import math
from collections import defaultdict
from pathlib import Path

import numpy as np

from learn.common.atomic_files import write_text_atomic
from learn.common.figure_files import pyplot, save_figure
from learn.experiments.claims import LOW_FRICTION, NOMINAL_FRICTION, PAPER_SPACES, SEEDS_PER_CELL
from learn.experiments.design_gallery import GALLERY_SPACES, plot_gallery
from learn.experiments.groups import group_runs
from learn.methods.registry import METHODS, Method
from learn.objects.catalogue import TASKS
from learn.runs.records import RunRecord, load_results
from learn.sim.hands import HANDS

CHAIN_SPACE = "chain"
GRID_POINTS = 120
SMOOTH_ITERATIONS = 5
LEGEND_PT = 9
Y_LABEL = "training success\n(16 episodes per iteration)"
CMAES_Y_LABEL = "training success\n(a generation's episodes)"
SPACE_COLOURS = {"primitive": "tab:blue", "handle": "tab:orange", "mesh": "tab:green", "mesh_axes": "tab:olive",
                 "chain": "tab:red"}
# A method's colour, shade, line style, label and legend place are its `learn.methods.registry.Method`'s; these
# are the runs without an adaptation's, whichever method trained them.
NO_ADAPTATION_COLOUR = "tab:gray"
NO_ADAPTATION_LABEL = "no adaptation"
NO_ADAPTATION_RANK = 2
# The methods each paper figure shows (the figure's content, not the methods' behaviour).
FIG3_METHODS = ("ours", "random", "cmaes")
CHAIN_METHODS = ("ours", "random")
FIG4_ROWS = (("ours", "random", "control-up"), ("up-cmaes",))
NOT_DRAWN = {"fig3_success_chain.png": f"fewer than {SEEDS_PER_CELL} seeds in one of its groups, or no runs"}


def skip_reason(name: str) -> str:
    """Why the figure `name` was not drawn."""
    return NOT_DRAWN.get(name, "the results hold none of its runs")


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
    """Markdown: one row per group of seeds: evaluation success mean +- standard error, final training
    success, steps to 80 % training success, wall time."""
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


# ---------------------------------------------------------------------------------------- curves
def smoothed(success: np.ndarray, window: int = SMOOTH_ITERATIONS) -> np.ndarray:
    """Centred moving average over `window` iterations; the window shrinks at both ends (no padding, so
    the first and last values are means of real iterations only). (n,) -> (n,)."""
    success = np.asarray(success, dtype=float)
    n, half = success.size, window // 2
    sums = np.concatenate([[0.0], np.cumsum(success)])
    lo = np.clip(np.arange(n) - half, 0, n)
    hi = np.clip(np.arange(n) + half + 1, 0, n)
    return (sums[hi] - sums[lo]) / (hi - lo)


def mean_and_error(curves: list[RunRecord]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Steps grid, mean smoothed success and its standard error over the curves (0 for a single seed).
    The grid spans the steps every curve has data for: no seed is extrapolated."""
    start, end = max(c.steps[0] for c in curves), min(c.steps[-1] for c in curves)
    grid = np.linspace(start, end, GRID_POINTS) if end > start else np.array([start])
    values = np.array([np.interp(grid, c.steps, smoothed(c.success)) for c in curves])
    error = values.std(axis=0, ddof=1) / np.sqrt(len(curves)) if len(curves) > 1 else np.zeros(len(grid))
    return grid, values.mean(axis=0), error


def curve_colour(method: str, design: str) -> str:
    """One colour per curve, the same in every panel and figure (see the module docstring)."""
    from matplotlib.colors import to_hex, to_rgb

    if design == "none":
        return to_hex(NO_ADAPTATION_COLOUR)
    entry = METHODS.get(method)
    if _has_one_colour(method):
        return to_hex(entry.colour)
    hue = np.array(to_rgb(SPACE_COLOURS.get(design, "black")))
    return to_hex(hue + (1.0 - hue) * entry.lighten if entry is not None and entry.lighten else hue)


def curve_label(method: str, design: str) -> str:
    if design == "none":
        return NO_ADAPTATION_LABEL
    if _has_one_colour(method):  # one colour whatever the space: the panel title names the space
        return METHODS[method].label
    entry = METHODS.get(method)
    return f"{method if entry is None else entry.label} / {design}"


def _has_one_colour(method: str) -> bool:
    """Is `method` drawn in one colour whatever its design space (a baseline, with one legend entry)?"""
    entry: Method | None = METHODS.get(method)
    return entry is not None and bool(entry.colour)


def _line_style(method: str) -> str:
    entry = METHODS.get(method)
    return "-" if entry is None else entry.line_style


def _thousands(steps: float, _position=None) -> str:
    return f"{steps / 1000:g}k" if steps else "0"


def _draw(ax, members: list[RunRecord], ls: str = "-", reference: bool = False):
    """One group's mean curve with its standard-error band; a `reference` (the same method at friction
    1 beside a low-friction curve) is thinner and has no band, so it reads as context."""
    colour = curve_colour(members[0].cell.method, members[0].cell.design)
    grid, mean, error = mean_and_error(members)
    (line,) = ax.plot(grid, mean, color=colour, ls=ls, lw=1.1 if reference else 1.7)
    if not reference:
        ax.fill_between(grid, mean - error, mean + error, color=colour, alpha=0.18, lw=0)
    return line


def _groups(curves: list[RunRecord]) -> dict[tuple[str, str], list[RunRecord]]:
    groups: dict[tuple[str, str], list[RunRecord]] = defaultdict(list)
    for c in sorted(curves, key=lambda c: c.cell.seed):
        groups[(c.cell.method, c.cell.design)].append(c)
    return dict(sorted(groups.items(), key=lambda kv: _legend_order(*kv[0])))


def _legend_order(method: str, design: str) -> tuple[int, int]:
    spaces = list(SPACE_COLOURS)
    entry = METHODS.get(method)
    rank = NO_ADAPTATION_RANK if design == "none" else Method.legend_rank if entry is None else entry.legend_rank
    return (rank, spaces.index(design) if design in spaces else len(spaces))


def _style_axes(ax, title: str, xlabel: str = "environment steps") -> None:
    ax.set(title=title, xlabel=xlabel, ylabel=Y_LABEL, ylim=(-0.02, 1.02))
    ax.title.set_fontsize(10)
    ax.xaxis.set_major_formatter(_thousands)  # six-digit step counts run into each other


def _empty_panel(ax, xmax: float) -> None:
    ax.set_xlim(0, xmax)  # without a curve the axis would default to [0, 1] steps
    ax.text(0.5, 0.5, "no finished runs yet", transform=ax.transAxes, ha="center", va="center", color="grey")


class Legend:
    """The figure's legend entries, one per curve over all panels, with the seed counts seen."""

    def __init__(self):
        self.lines: dict[tuple[str, str], object] = {}
        self.seeds: dict[tuple[str, str], set[int]] = defaultdict(set)

    def add(self, key: tuple[str, str], line, n_seeds: int) -> None:
        # a baseline has one colour and one entry whatever the space it ran in (the panel titles say)
        method, design = key
        key = (method, "any") if _has_one_colour(method) and design != "none" else key
        self.lines.setdefault(key, line)
        self.seeds[key].add(n_seeds)

    def entries(self) -> tuple[list, list[str]]:
        keys = sorted(self.lines, key=lambda k: _legend_order(*k))
        labels = []
        for key in keys:
            n = sorted(self.seeds[key])
            count = f"{n[0]}" if len(n) == 1 else f"{n[0]}-{n[-1]}"
            labels.append(f"{curve_label(*key)} ({count} seeds)")
        return [self.lines[k] for k in keys], labels


def _legend_below(fig, handles: list, labels: list[str], columns: int = 4) -> None:
    """The legend under the panels, outside every axes, so it never covers a curve."""
    fig.legend(handles, labels, loc="lower center", ncol=columns, fontsize=LEGEND_PT, frameon=False,
               bbox_to_anchor=(0.5, 0.0))
    rows = math.ceil(len(labels) / columns)
    legend_in = 0.1 + rows * LEGEND_PT * 1.9 / 72  # a legend row is about twice its font's height
    fig.tight_layout(rect=(0, legend_in / fig.get_figheight(), 1, 0.96))


# ---------------------------------------------------------------------------------------- figure 3
def _space_title(curves: list[RunRecord]) -> str:
    """A baseline drawn in one colour whatever its space (CMA-ES) names its spaces in the panel's title."""
    methods = sorted({c.cell.method for c in curves if _has_one_colour(c.cell.method) and c.cell.design != "none"},
                     key=lambda m: METHODS[m].legend_rank)
    return "".join(f" ({METHODS[m].label}: "
                   f"{', '.join(sorted({c.cell.design for c in curves if c.cell.method == m}))})" for m in methods)


def curve_panel(ax, panel: list[RunRecord], title: str, xmax: float, legend: Legend) -> int:
    """One environment's curves (random dashed, to tell it from ours' darker shade); a panel without
    runs says so on the figure's step axis, 0..`xmax`. Returns the number of curves."""
    groups = _groups(panel)
    for key, members in groups.items():
        legend.add(key, _draw(ax, members, _line_style(key[0])), len(members))
    _style_axes(ax, f"{title}{_space_title(panel)}")
    if not panel:
        _empty_panel(ax, xmax)
    return len(groups)


def _success_grid(chosen: list[RunRecord], hands, title: str, path: Path, figsize) -> Path:
    """One panel per hand (rows) and task (columns), one legend under them all."""
    plt = pyplot()
    fig, axes = plt.subplots(len(hands), len(TASKS), figsize=figsize, squeeze=False)
    legend, xmax = Legend(), max(c.trained_steps for c in chosen)
    for i, hand in enumerate(hands):
        for j, task in enumerate(TASKS):
            ax = axes[i][j]
            panel = [c for c in chosen if (c.cell.task, c.cell.hand) == (task, hand)]
            curve_panel(ax, panel, f"{hand} / {task}", xmax, legend)
    fig.suptitle(title)
    handles, labels = legend.entries()
    _legend_below(fig, handles, labels)
    return save_figure(fig, path)


def plot_figure3(curves: list[RunRecord], path: Path) -> Path | None:
    """The paper's design spaces at friction 1 (see the module docstring); None without runs."""
    chosen = [c for c in curves if c.cell.friction == NOMINAL_FRICTION
              and (c.cell.design == "none" or c.cell.design in PAPER_SPACES)
              and c.cell.method in FIG3_METHODS]
    if not chosen:
        return None
    return _success_grid(chosen, HANDS, "Figure 3: training success, mean over seeds of a 5-iteration moving "
                                        "average, +- s.e. (friction 1)", path, (15, 9))


def has_enough_seeds(curves: list[RunRecord]) -> bool:
    """Every group of seeds among `curves` has at least SEEDS_PER_CELL seeds (and there is one)."""
    groups = group_runs(curves)
    return bool(groups) and all(len(m) >= SEEDS_PER_CELL for m in groups.values())


def plot_chain_figure(curves: list[RunRecord], path: Path) -> Path | None:
    """The chain design space's curves (ours, random), only once every group has enough seeds."""
    chosen = [c for c in curves if c.cell.friction == NOMINAL_FRICTION and c.cell.design == CHAIN_SPACE
              and c.cell.method in CHAIN_METHODS]
    if not has_enough_seeds(chosen):
        return None
    hands = [h for h in HANDS if any(c.cell.hand == h for c in chosen)]
    return _success_grid(chosen, hands, "Figure 3 (chain design space): training success, 5-iteration moving "
                                        "average, mean +- s.e. over seeds", path, (15, 4.5 * len(hands) + 0.5))


# ---------------------------------------------------------------------------------------- figure 4


def _low_friction_panel(ax, panel: list[RunRecord], references: list[RunRecord], legend: Legend) -> None:
    for key, members in _groups(panel).items():
        legend.add(key, _draw(ax, members), len(members))
        twins = [r for r in references if (r.cell.method, r.cell.design) == key]
        if twins:
            _draw(ax, twins, "--", reference=True)


def plot_figure4(curves: list[RunRecord], path: Path) -> Path | None:
    """The Panda at low friction (see the module docstring); None without runs."""
    low = [c for c in curves if c.cell.friction == LOW_FRICTION and c.cell.hand == "panda"]
    if not low:
        return None
    rows = [methods for methods in FIG4_ROWS if any(c.cell.method in methods for c in low)]
    nominal = [c for c in curves if c.cell.friction == NOMINAL_FRICTION and c.cell.hand == "panda"]
    plt = pyplot()
    fig, axes = plt.subplots(len(rows), len(TASKS), figsize=(15, 4.3 * len(rows) + 0.8), squeeze=False)
    legend = Legend()
    for i, methods in enumerate(rows):
        for j, task in enumerate(TASKS):
            ax = axes[i][j]
            panel = [c for c in low if c.cell.task == task and c.cell.method in methods]
            spaces = sorted({c.cell.design for c in panel})
            refs = [c for c in nominal if c.cell.task == task and c.cell.design in spaces and c.cell.method in methods]
            _low_friction_panel(ax, panel, refs, legend)
            bases = [METHODS[METHODS[m].starts_from].label for m in methods if METHODS[m].starts_from]
            counted_before = bool(bases)  # a row of methods that build on another run
            title = f"panda / {task} ({', '.join(spaces) or 'no runs'}), friction {LOW_FRICTION:g}"
            if counted_before:
                _style_axes(ax, f"{title}: {', '.join(METHODS[m].label for m in methods)}",
                            f"environment steps, the {bases[0]} run's counted first")
                ax.set_ylabel(CMAES_Y_LABEL)
            else:
                _style_axes(ax, title)
            drawn = panel + refs
            if drawn:
                ax.set_xlim(0 if not counted_before else min(c.steps[0] for c in drawn),
                            max(c.trained_steps for c in drawn))
            else:
                _empty_panel(ax, max(c.trained_steps for c in low))
    fig.suptitle(f"Figure 4: the Panda at friction {LOW_FRICTION:g} (solid, mean +- s.e. over seeds of a "
                 f"5-iteration moving average) and the same method at friction 1 (dashed)")
    handles, labels = legend.entries()
    _legend_below(fig, handles + [_style_key(plt, "-"), _style_key(plt, "--")],
                  labels + [f"friction {LOW_FRICTION:g}", "friction 1 (reference)"])
    return save_figure(fig, path)


def _style_key(plt, ls: str):
    return plt.Line2D([], [], color="black", ls=ls, lw=1.4)


# ---------------------------------------------------------------------------------------- all figures
def write_figures(runs: list[RunRecord], out: Path) -> dict[str, Path | None]:
    """Figures 3-5 of the runs in the paper's setting into `out`; None for a figure none of the runs
    belongs to (and its file from an earlier call is removed, so a folder never shows stale figures)."""
    out = Path(out)
    runs = _free(runs)
    written = {"fig3_success.png": plot_figure3(runs, out / "fig3_success.png"),
               "fig3_success_chain.png": plot_chain_figure(runs, out / "fig3_success_chain.png"),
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
