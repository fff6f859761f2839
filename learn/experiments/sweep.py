"""`learn sweep SPEC.toml`: a grid of training runs, resumable, with one summary row per run.

The spec's format and the grid's order: `learn.experiments.sweep_spec`. Its parts: `learn.runs.names` (the run
names), `learn.experiments.sweep_cells` (one run: train, evaluate, summarise), `learn.experiments.up_policy_rebuild` (a
Control UP policy not kept, trained again), `learn.experiments.sweep_summary` (summary.csv), `learn.experiments.sweep_progress`
(`--list`), `learn.experiments.sweep_backends` (local processes or Ray); this module runs the grid with them.

Each cell becomes `results/<name>/runs/<task>-<hand>-<design>-<method>-s<seed>-f<friction>/`, a
normal run folder. A cell whose final policy exists is skipped (and evaluated if it has no
`eval.json`); one with checkpoints is resumed; others start. So a second invocation after a kill
completes the grid. Several specs may share one results folder (`--out`): each keeps the
others' rows of `summary.csv`. Sweeps may run side by side, of overlapping specs or of one spec: a
cell that another process is training (`learn.runs.lock`, runs/.locks/) is passed over with a line
saying so, and the next invocation picks it up. `summary.csv` is rewritten (atomically) after every
finished run: config, final and best training success, steps to 80 % training success, evaluation
success and return, wall time.
"""

from __future__ import annotations

from pathlib import Path

from learn.experiments.sweep_backends import BACKENDS, run_local, run_ray
from learn.experiments.sweep_spec import SweepSpec
from learn.experiments.sweep_summary import SUMMARY_FILE, kept_rows, write_summary
from learn.runs.names import SweepError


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
        finished = run_ray(jobs_in, address) if backend == "ray" else run_local(jobs_in, jobs)
        for row in finished:
            if "busy" in row:
                report(f"[passed over] {row['busy']}: run the sweep again once it is done")
                continue
            rows.append(row)
            # Re-read just before writing: another spec's sweep may be writing the same folder.
            write_summary(out / SUMMARY_FILE, kept_rows(out, names, {r["run"] for r in rows}) + rows)
            to80 = "-" if row["steps_to_80"] is None else f"{row['steps_to_80']}"
            report(f"[{len(rows)}/{total}] {row['run']}: eval success {row['eval_success']:.2f}, "
                   f"train final {row['final_success']:.2f}, steps to 80 % {to80}, {row['wall_s'] / 60:.1f} min")
    return rows
