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
    done = subprocess.run([sys.executable, "-m", "learn.cli", "plot", str(tmp_path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "skipped fig4_low_friction.png" in done.stdout and "skipped fig5_designs_mesh.png" in done.stdout
    fig3 = np.asarray(Image.open(tmp_path / "fig3_success.png").convert("RGB")).astype(int)
    orange = (np.abs(fig3 - [255, 127, 14]).sum(axis=2) < 40).sum()  # tab:orange, the handle curves
    assert orange > 500, orange
    gallery = np.asarray(Image.open(tmp_path / "fig5_designs_handle.png").convert("RGB")).astype(int)
    adaptation = (np.abs(gallery - [242, 191, 25]).sum(axis=2) < 60).sum()  # ADAPTATION_RGBA, rendered
    assert adaptation > 100, adaptation


def test_plot_without_a_sweep_is_a_clear_error(tmp_path):
    done = subprocess.run([sys.executable, "-m", "learn.cli", "plot", str(tmp_path)], capture_output=True, text=True)
    assert done.returncode != 0 and "no finished run" in done.stderr and "Traceback" not in done.stderr


def test_results_table_groups_seeds_and_keeps_priced_runs_apart(tmp_path):
    from learn.plots import results_table
    from learn.results_data import load_results

    _results(tmp_path, priced=True)
    table = results_table(list(load_results(tmp_path).runs)).splitlines()
    ours = [line for line in table if "| ours |" in line]
    assert len(ours) == 2 and len(table) == 2 + 3
    free = next(line for line in ours if "| - |" in line)
    assert "| 0, 1 |" in free and "| 0.10 +- 0.10 |" in free  # eval success 0.0 and 0.2 over two seeds
    assert any("| w1-b0 |" in line and "| 0 |" in line for line in ours)


def test_an_environment_without_runs_gets_an_empty_panel_on_the_figure_s_step_axis(tmp_path):
    """Figure 3 from box runs alone: the other five panels say so, on the same 0..1000-step axis."""
    from learn.plots import _panel, _pyplot
    from learn.results_data import load_results

    _results(tmp_path)
    runs = list(load_results(tmp_path).runs)
    fig, ax = _pyplot().subplots()
    assert _panel(ax, [], "panda / bucket", runs) == 0
    assert ax.get_xlim() == (0.0, 1000.0)
    assert [t.get_text() for t in ax.texts] == ["no finished runs yet"]
    _pyplot().close(fig)
