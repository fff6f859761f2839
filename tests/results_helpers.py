"""Tiny results folders for the report and printouts tests: run folders as a sweep leaves them."""

from __future__ import annotations

import json

import numpy as np

from learn.design.design_file import write_design
from learn.design.print_cost import PAPER, PrintCostConfig
from learn.design.spaces import get_design_space
from learn.runs import folder as runs
from learn.runs.config import make_config
from learn.runs.names import Cell, price_tag

RISING, FLAT = [0.1, 0.5, 0.9, 1.0, 1.0], [0.0, 0.1, 0.2, 0.2, 0.3]  # training success per 200-step iteration


def write_run(root, task, hand, design, method, seed, eval_success, success_curve, friction=1.0, price=None,
              finished=True, action=0.3):
    """A run folder as a sweep leaves it: config, design (every entry of its action `action`), metrics,
    evaluation (unless not `finished`). The paper's free design step unless `price` (reward per gram)."""
    cost = PrintCostConfig(material_weight_per_g=price) if price else PAPER
    cell = Cell(task, hand, design, method, seed, friction, 1000, price_tag(cost))
    run = root / "runs" / cell.name
    run.mkdir(parents=True)
    runs.save_config(run, make_config(task, hand, design, method=method, seed=seed, steps=1000, friction=friction,
                                      cost=cost))
    lines = ["iteration,env_steps,charts/success_rate,time/wall_s"]
    lines += [f"{k + 1},{200 * (k + 1)},{s},{10.0 * (k + 1)}" for k, s in enumerate(success_curve)]
    (run / "metrics.csv").write_text("\n".join(lines) + "\n")
    space = get_design_space(design)
    write_design(run, task, hand, space.decode(np.full(space.dim, action)).params)
    if finished:
        (run / "eval.json").write_text(json.dumps({"success_rate": eval_success, "episodes": 50}))
    return run
