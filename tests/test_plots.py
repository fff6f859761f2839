"""`learn plot`: figures from a tiny results folder, and they show what they should."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
from PIL import Image

from learn.design_file import write_design
from learn.design_spaces import get_design_space
from learn.sweep import Cell, write_summary


def _results(root, priced: bool = False):
    rows = []
    cells = [(Cell("box", "panda", "handle", method, seed, 1.0, 1000), offset)
             for seed, offset in ((0, 0.0), (1, 0.2)) for method in ("ours", "random")]
    if priced:
        cells.append((Cell("box", "panda", "handle", "ours", 0, 1.0, 1000, cost_tag="w1-b0"), 0.0))
    for cell, offset in cells:
        method, seed = cell.method, cell.seed
        run = root / "runs" / cell.name
        run.mkdir(parents=True)
        success = np.clip(np.linspace(0, 1, 5) * (1.0 if method == "ours" else 0.3) + offset, 0, 1)
        lines = ["env_steps,charts/success_rate"] + [f"{200 * (k + 1)},{s}" for k, s in enumerate(success)]
        (run / "metrics.csv").write_text("\n".join(lines) + "\n")
        write_design(run, "box", "panda", get_design_space("handle").decode(np.array([0.5, 0.2])).params)
        rows.append({"run": cell.name, "task": "box", "hand": "panda", "design": "handle", "method": method,
                     "seed": seed, "friction": 1.0, "steps": 1000, "final_success": success[-1],
                     "best_success": success.max(), "steps_to_80": None, "eval_success": offset,
                     "eval_return": 0.0, "wall_s": 1.0})
    write_summary(root / "summary.csv", rows)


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
    assert done.returncode != 0 and "summary.csv" in done.stderr and "Traceback" not in done.stderr


def test_results_table_groups_seeds_and_keeps_priced_runs_apart(tmp_path):
    from learn.plots import load_curves, results_table

    _results(tmp_path, priced=True)
    table = results_table(load_curves(tmp_path)).splitlines()
    ours = [line for line in table if "| ours |" in line]
    assert len(ours) == 2 and len(table) == 2 + 3
    free = next(line for line in ours if "| - |" in line)
    assert "| 0, 1 |" in free and "| 0.10 +- 0.10 |" in free  # eval success 0.0 and 0.2 over two seeds
    assert any("| w1-b0 |" in line and "| 0 |" in line for line in ours)
