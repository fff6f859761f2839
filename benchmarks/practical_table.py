"""Does learning the design pay under the default objective? Ours against random and CMA-ES.

    python benchmarks/practical_table.py [--results results/practical] [--check-export]

For every (task, hand, design space) of the results folder's runs under the default objective's
budgets (run names ending in its price tag, -w0-b90-r0-m20-sf3-e2 today; `--tag` another, e.g. the first
estimator's -w0-b90-r0-m20-sf3) started without demonstrations,
one row per method: the seeds, evaluation success (50 deterministic episodes per seed in the sweep;
mean +- standard error over seeds), the learned part's print minutes and grams as the design step
estimates them (`learn.design.print_cost`), and steps to a sustained 80 % (5 consecutive iterations averaging
>= 80 % training success; a seed that never gets there counts its whole budget, marked >=). Then,
per environment, ours minus random and ours minus CMA-ES in evaluation success with Welch's 95 %
interval (`learn.experiments.seed_stats`), against the target: ours >= random + 0.2.

`--check-export` builds each run's part with `fab export --no-verify` (CAD and printability checks,
seconds per run) and counts a run whose export fails a check as success 0, as a user would.
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
from collections import defaultdict
from pathlib import Path

import numpy as np

from learn.design.design_file import load_design
from learn.design.print_cost import PRACTICAL
from learn.design.print_estimate import estimate
from learn.experiments.seed_stats import welch_test
from learn.runs.names import price_tag
from learn.runs.records import load_results, print_estimator

METHODS = ("ours", "random", "cmaes")
TARGET_GAIN = 0.2


def part_cost(run_dir: Path) -> tuple[float, float]:
    design = load_design(run_dir)
    cost = estimate(design.params, design.spec.site.kind, version=print_estimator(run_dir))  # as the run priced it
    return cost.minutes, cost.grams


def export_passes(run_dir: Path) -> bool:
    from fab.errors import FabError
    from fab.export import export_run

    with tempfile.TemporaryDirectory() as out:
        try:
            export_run(run_dir, Path(out))
        except FabError:
            return False
    return True


def mean_se(values) -> str:
    values = np.asarray(values, float)
    if values.size == 1:
        return f"{values[0]:.2f}"
    return f"{values.mean():.2f} +- {values.std(ddof=1) / math.sqrt(values.size):.2f}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=Path("results/practical"))
    parser.add_argument("--check-export", action="store_true")
    parser.add_argument("--tag", default=price_tag(PRACTICAL),
                        help="the runs' price tag (default: the default objective's, %(default)s)")
    args = parser.parse_args()
    folder = load_results(args.results)
    groups: dict[tuple, dict[str, list]] = defaultdict(lambda: defaultdict(list))
    for run in folder.runs:
        cell = run.cell
        if cell.cost_tag != args.tag or cell.demo_tag or cell.method not in METHODS:
            continue
        success = run.eval_success
        if args.check_export and not export_passes(run.run_dir):
            success = 0.0
        minutes, grams = part_cost(run.run_dir)
        sustained = run.steps_to_80_sustained
        groups[(cell.label, cell.hand, cell.design)][cell.method].append(
            (success, minutes, grams, sustained if sustained is not None else run.trained_steps, sustained is None))
    if not groups:
        print(f"{args.results}: no finished run priced {args.tag} without demonstrations", file=sys.stderr)
        return 1
    print(f"{args.results}: {sum(len(m) for g in groups.values() for m in g.values())} runs"
          + (" (a failed export counts 0)" if args.check_export else ""))
    print("| environment | space | method | seeds | evaluation success | print min | grams | steps to sustained 80 % |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for (task, hand, design), methods in sorted(groups.items()):
        for method in METHODS:
            rows = methods.get(method)
            if not rows:
                continue
            success, minutes, grams, steps, never = zip(*rows, strict=True)
            bound = ">= " if all(never) else ""
            print(f"| {task}-{hand} | {design} | {method} | {len(rows)} | {mean_se(success)} | "
                  f"{np.mean(minutes):.0f} | {np.mean(grams):.1f} | {bound}{np.mean(steps) / 1000:.0f}k |")
    print()
    for (task, hand, design), methods in sorted(groups.items()):
        ours = [r[0] for r in methods.get("ours", [])]
        for other in ("random", "cmaes"):
            theirs = [r[0] for r in methods.get(other, [])]
            if not ours or not theirs:
                continue
            gain = float(np.mean(ours) - np.mean(theirs))
            test = welch_test([ours, theirs], [1.0, -1.0])
            interval = f" [{test.low:+.2f}, {test.high:+.2f}]" if test is not None else " (too few seeds)"
            verdict = "" if other != "random" else (
                f"  mean gain {'meets' if gain >= TARGET_GAIN else 'below'} +{TARGET_GAIN:g}"
                + ("" if test is None else ", interval above 0" if test.low > 0 else ", interval includes 0"))
            print(f"{task}-{hand} {design}: ours - {other} = {gain:+.2f}{interval} "
                  f"(n = {len(ours)}, {len(theirs)}){verdict}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
