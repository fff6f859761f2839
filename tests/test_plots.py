"""`learn plot`: figures from a tiny results folder, and they show what they should."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
from PIL import Image
from results_helpers import write_run


def _results(root, priced: bool = False):
    """box-panda handle, seeds 0-1: ours rising to 1.0, random to 0.3 (seed 1 shifted up by 0.2)."""
    for seed, offset in ((0, 0.0), (1, 0.2)):
        for method, scale in (("ours", 1.0), ("random", 0.3)):
            success = np.clip(np.linspace(0, 1, 5) * scale + offset, 0, 1)
            write_run(root, "box", "panda", "handle", method, seed, offset, list(success))
    if priced:
        write_run(root, "box", "panda", "handle", "ours", 0, 0.0, list(np.linspace(0, 1, 5)), price=1.0)


def test_plot_writes_figures_that_show_curves_and_designs(tmp_path):
    _results(tmp_path)
    done = subprocess.run([sys.executable, "-m", "learn.cli.main", "plot", str(tmp_path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "skipped fig4_low_friction.png" in done.stdout and "skipped fig5_designs_mesh.png" in done.stdout
    fig3 = np.asarray(Image.open(tmp_path / "fig3_success.png").convert("RGB")).astype(int)
    orange = (np.abs(fig3 - [255, 127, 14]).sum(axis=2) < 40).sum()  # tab:orange, the handle curves
    assert orange > 500, orange
    gallery = np.asarray(Image.open(tmp_path / "fig5_designs_handle.png").convert("RGB")).astype(int)
    adaptation = (np.abs(gallery - [242, 191, 25]).sum(axis=2) < 60).sum()  # ADAPTATION_RGBA, rendered
    assert adaptation > 100, adaptation


def test_plot_without_a_sweep_is_a_clear_error(tmp_path):
    done = subprocess.run([sys.executable, "-m", "learn.cli.main", "plot", str(tmp_path)], capture_output=True, text=True)
    assert done.returncode != 0 and "no finished run" in done.stderr and "Traceback" not in done.stderr


def test_results_table_groups_seeds_and_keeps_priced_runs_apart(tmp_path):
    from learn.experiments.plots import results_table
    from learn.runs.records import load_results

    _results(tmp_path, priced=True)
    table = results_table(list(load_results(tmp_path).runs)).splitlines()
    ours = [line for line in table if "| ours |" in line]
    assert len(ours) == 2 and len(table) == 2 + 3
    free = next(line for line in ours if "| - |" in line)
    assert "| 0, 1 |" in free and "| 0.10 +- 0.10 |" in free  # eval success 0.0 and 0.2 over two seeds
    assert any("| w1-b0-e2 |" in line and "| 0 |" in line for line in ours)


def test_an_environment_without_runs_gets_an_empty_panel_on_the_figure_s_step_axis(tmp_path):
    """Figure 3 from box runs alone: the other five panels say so, on the same 0..1000-step axis."""
    from learn.common.figure_files import pyplot
    from learn.experiments.plots import Legend, curve_panel
    from learn.runs.records import load_results

    _results(tmp_path)
    runs = list(load_results(tmp_path).runs)
    fig, ax = pyplot().subplots()
    assert curve_panel(ax, [], "panda / bucket", max(r.trained_steps for r in runs), Legend()) == 0
    assert ax.get_xlim() == (0.0, 1000.0)
    assert [t.get_text() for t in ax.texts] == ["no finished runs yet"]
    pyplot().close(fig)


def test_smoothing_is_a_centred_moving_average_that_shrinks_at_the_ends():
    from learn.experiments.plots import smoothed

    assert np.allclose(smoothed([0, 0, 1, 0, 0, 1, 1], window=5), [1 / 3, 1 / 4, 1 / 5, 2 / 5, 3 / 5, 2 / 4, 2 / 3])
    assert np.allclose(smoothed(np.full(8, 0.25)), 0.25)  # a flat curve stays flat, ends included


def test_a_curve_starts_where_its_data_start_and_nothing_is_filled_in(tmp_path):
    """An up-cmaes run counts its Control UP run's steps first: its curve starts there, not at 0."""
    from learn.experiments.plots import mean_and_error
    from learn.runs.records import load_results

    for seed in (0, 1):
        run = write_run(tmp_path, "box", "panda", "handle", "ours", seed, 0.5, [0.5, 0.6, 0.7, 0.8, 0.9])
        lines = (run / "metrics.csv").read_text().splitlines()
        shifted = [lines[0]] + [",".join([f.split(",")[0], str(5000 + 100 * seed + 200 * k)] + f.split(",")[2:])
                                for k, f in enumerate(lines[1:])]
        (run / "metrics.csv").write_text("\n".join(shifted) + "\n")
    grid, mean, error = mean_and_error(list(load_results(tmp_path).runs))
    assert grid[0] == 5100 and grid[-1] == 5800  # where both seeds have data
    assert mean.min() > 0.45 and np.all(error >= 0)  # no zeros filled in before the data


def test_each_curve_has_one_colour_and_no_baseline_shares_its_space_s():
    from matplotlib.colors import to_hex

    from learn.experiments.plots import SPACE_COLOURS, curve_colour

    assert curve_colour("ours", "handle") == to_hex(SPACE_COLOURS["handle"])
    assert curve_colour("random", "handle") != curve_colour("ours", "handle")
    assert curve_colour("cmaes", "handle") == curve_colour("cmaes", "primitive")  # one colour per method
    assert curve_colour("cmaes", "handle") not in {to_hex(c) for c in SPACE_COLOURS.values()}
    assert curve_colour("ours", "none") == curve_colour("random", "none")  # no adaptation, whoever trains it


def test_the_chain_figure_waits_for_enough_seeds(tmp_path):
    from learn.experiments.plots import plot_chain_figure
    from learn.runs.records import load_results

    for seed in (0, 1):
        write_run(tmp_path, "box", "panda", "chain", "ours", seed, 0.5, [0.1, 0.5, 0.9, 1.0, 1.0])
    runs = list(load_results(tmp_path).runs)
    assert plot_chain_figure(runs, tmp_path / "chain.png") is None  # two seeds: not drawn
    write_run(tmp_path, "box", "panda", "chain", "ours", 2, 0.5, [0.1, 0.5, 0.9, 1.0, 1.0])
    assert plot_chain_figure(list(load_results(tmp_path).runs), tmp_path / "chain.png").is_file()


def test_the_gallery_shows_the_best_seed_and_marks_failed_designs(tmp_path):
    from learn.experiments.design_gallery import _panel_title, best_runs
    from learn.runs.records import load_results

    for seed, success in ((0, 0.2), (1, 0.9), (2, 0.9)):
        write_run(tmp_path, "box", "barrett", "handle", "ours", seed, success, [0.1, 0.5])
    write_run(tmp_path, "drawer", "barrett", "handle", "ours", 0, 0.3, [0.1, 0.2])
    chosen = best_runs(list(load_results(tmp_path).runs), "handle")
    (box, n_box), (drawer, _) = chosen[("barrett", "box")], chosen[("barrett", "drawer")]
    assert (box.cell.seed, n_box) == (1, 3)  # the best evaluation, the lower seed on a tie
    assert _panel_title(box, n_box) == ("barrett / box: eval 0.90\n(seed 1, best of 3)", "black")
    assert "FAILED, eval 0.30" in _panel_title(drawer, 1)[0]


def test_the_gallery_frames_the_barrett_hand(tmp_path):
    """The Barrett hand (dark grey) is in the frame, not cut at its edge: the camera holds hand and site."""
    from learn.experiments.design_gallery import render_design
    from learn.runs.records import load_results

    write_run(tmp_path, "drawer", "barrett", "handle", "ours", 0, 1.0, [0.1, 0.5])
    (run,) = load_results(tmp_path).runs
    image = render_design(run).astype(int)
    dark = np.flatnonzero((image.max(axis=2) < 80).any(axis=1))  # rows holding the hand's dark links
    assert dark.size > 40, dark.size
    assert dark.min() > 0  # the hand starts inside the frame, not above its top edge
