"""Print-aware design against free design on the same seeds: what each learned part costs to print.

    python benchmarks/print_cost.py [--results results/campaign] [--tag w1-b0] [--episodes 20]
                                    [--out printouts/print_cost_benchmark]

For every run of the results folder whose name ends in `-<tag>` (a sweep with a `[cost]` table, e.g.
sweeps/studies/print_aware.toml) and its free counterpart (the same name without the tag), this exports the
learned part (Ender-3 defaults, which runs `fab verify` with --episodes), slices it with PrusaSlicer
and prints one row per run: the design, PrusaSlicer's grams and print time, the design step's estimate
(learn.design.print_cost), evaluation success (the run's eval.json, 50 deterministic episodes in a sweep),
parity ratio, robust success and the strength margin (the smallest safety factor of fab's strength
checks under the verification rollouts' load, required 3). A finished run kept without its policy
(as results/ keeps them in git) is exported and sliced, but cannot be verified: no parity, no strength.
Targets of the print-aware design (docs/notes/print-budget.md says where they stand): the priced designs
print in <= 90 min and <= 20 g with evaluation success >= 0.95 and parity unchanged. A run that is not
finished is listed as skipped.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from machine import describe  # benchmarks/machine.py (the script folder is on sys.path)

from fab.export import export_run
from fab.handoff import verify_export
from fab.slice import slice_export
from fab.verify import VerifyOptions
from learn.design.design_file import load_design
from learn.design.params import params_to_json
from learn.design.print_estimate import estimate
from learn.runs import folder as runs
from learn.runs.records import print_estimator

MAX_MINUTES, MAX_GRAMS, MIN_SUCCESS = 90.0, 20.0, 0.95


def measure(run_dir: Path, out: Path, episodes: int) -> dict:
    design = load_design(run_dir)
    folder = export_run(run_dir, out).out_dir
    parity, strength = None, None
    if (run_dir / runs.POLICY_FILE).is_file():
        verified = verify_export(folder, run_dir, VerifyOptions(episodes=episodes), gif=False)
        parity, strength = verified.parity, verified.report["strength"]
    sliced = slice_export(folder, "ender3")
    predicted = estimate(design.params, design.spec.site.kind, version=print_estimator(run_dir))  # the run's own
    eval_path = run_dir / "eval.json"
    return {
        "run": run_dir.name,
        "design": {k: (round(v, 4) if isinstance(v, float) else v) for k, v in params_to_json(design.params).items()
                   if k != "space"},
        "grams": round(sum(s.filament_g for s in sliced.jobs), 1),
        "minutes": round(sum(s.print_time_s for s in sliced.jobs) / 60.0, 1),
        "estimate_g": round(predicted.grams, 1),
        "estimate_min": round(predicted.minutes, 1),
        "eval_success": json.loads(eval_path.read_text())["success_rate"] if eval_path.is_file() else None,
        "parity_ratio": None if parity is None else parity.ratio,
        "robust_success": None if parity is None else parity.robust_success,
        "strength_margin": strength_margin(strength),
    }


def strength_margin(strength: dict | None) -> dict | None:
    """The weakest strength check: its safety factor, name and load (None: no load case)."""
    checks = [] if strength is None else strength.get("checks", [])
    if not checks:
        return None
    weakest = min(checks, key=lambda c: c["value"])
    return {"safety_factor": weakest["value"], "check": weakest["name"],
            "load_n": strength["load"]["magnitude_n"] if strength.get("load") else None}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", type=Path, default=Path("results/campaign"))
    parser.add_argument("--tag", default="w1-b0", help="the priced runs' name suffix")
    parser.add_argument("--episodes", type=int, default=20, help="verification episodes per condition")
    parser.add_argument("--out", type=Path, default=Path("printouts/print_cost_benchmark"))
    args = parser.parse_args()

    print(f"machine: {describe()}")
    priced = sorted(p for p in (args.results / "runs").glob(f"*-{args.tag}") if p.is_dir())
    rows = []
    for run_dir in priced:
        free_dir = run_dir.with_name(run_dir.name[: -len(args.tag) - 1])
        for which, folder in (("free", free_dir), (args.tag, run_dir)):
            if not ((folder / runs.POLICY_FILE).is_file() or (folder / "eval.json").is_file()):
                print(f"{folder.name}: not finished, skipped")
                continue
            row = {"price": which, **measure(folder, args.out, args.episodes)}
            rows.append(row)
            print(json.dumps(row))
    print("\n| run | price | design | PrusaSlicer g | min | estimate g | min | eval success | parity | robust "
          "| strength (safety factor) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        verified = r["robust_success"] is not None
        ratio = ("undefined" if r["parity_ratio"] is None else f"{r['parity_ratio']:.2f}") if verified else "-"
        robust = f"{r['robust_success']:.2f}" if verified else "-"
        margin = r["strength_margin"]
        strong = "-" if margin is None else \
            f"{margin['safety_factor']:.2f} ({margin['check']}, {margin['load_n']:.0f} N)"
        success = "-" if r["eval_success"] is None else f"{r['eval_success']:.2f}"
        print(f"| {r['run']} | {r['price']} | {r['design']} | {r['grams']} | {r['minutes']} | {r['estimate_g']} | "
              f"{r['estimate_min']} | {success} | {ratio} | {robust} | {strong} |")
    for r in rows:
        if r["price"] != "free":
            met = (r["minutes"] <= MAX_MINUTES and r["grams"] <= MAX_GRAMS
                   and (r["eval_success"] or 0.0) >= MIN_SUCCESS)
            print(f"{r['run']}: {'meets' if met else 'misses'} <= {MAX_MINUTES:g} min, <= {MAX_GRAMS:g} g, "
                  f"success >= {MIN_SUCCESS}")


if __name__ == "__main__":
    main()
