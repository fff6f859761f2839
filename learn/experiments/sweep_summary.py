"""`summary.csv`: one row per finished run of a results folder, rewritten (atomically) after every run.

Columns (`SUMMARY_COLUMNS`): config, final and best training success, steps to 80 % training success,
evaluation success and return, wall time, then steps to 80 % sustained and training success over the
last 10 iterations. Several specs may share one results folder (`--out`): each keeps the others' rows.
"""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

from learn.common.atomic_files import write_text_atomic
from learn.experiments.sweep_spec import SweepSpec
from learn.runs import folder as runs
from learn.runs.curve_measures import final_mean, steps_to_mark, steps_to_sustained_mark
from learn.runs.metrics import read_metrics
from learn.runs.names import Cell

SUMMARY_FILE = "summary.csv"
SUMMARY_COLUMNS = ("run", "task", "hand", "design", "method", "seed", "friction", "steps", "final_success",
                   "best_success", "steps_to_80", "eval_success", "eval_return", "wall_s",
                   "steps_to_80_sustained", "final10_success")  # new columns go last: old readers keep working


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
    write_summary(out / SUMMARY_FILE, kept_rows(out, names, rewritten=names) + rows)
    return rows



def kept_rows(out: Path, names: set[str], rewritten: set[str]) -> list[dict]:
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

