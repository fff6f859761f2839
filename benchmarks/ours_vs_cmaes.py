"""Sample efficiency (the paper's claim), ours against CMA-ES, per Panda environment, from a results folder.

    python benchmarks/ours_vs_cmaes.py [results/campaign]

Reads the finished runs of the paper's setting (no print price, no demonstrations, friction 1) and
prints, per Panda task and design space where both methods have runs, the steps to 80 % training
success over seeds (mean +- s.e.; a seed that never reached 80 % counts as its whole budget, marked
">=") and the ratio ours / CMA-ES (target: <= 1/3, the paper's "ours is more sample-efficient").
It trains nothing: the runs come from `learn sweep sweeps/campaign/campaign_core.toml` (ours) and
`sweeps/campaign/campaign_baselines.toml` (cmaes), both with `--out results/campaign`.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from learn.experiments.groups import group_runs, steps_estimate
from learn.runs.records import ResultsError, load_results

TARGET_RATIO = 1.0 / 3.0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", nargs="?", type=Path, default=Path("results/campaign"))
    args = parser.parse_args()
    try:
        folder = load_results(args.results)
    except ResultsError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    groups = {key: members for key, members in group_runs(folder.runs).items()
              if key.hand == "panda" and key.friction == 1.0 and not key.variant}
    print(f"{args.results}: steps to 80 % training success, ours vs CMA-ES (target ratio <= {TARGET_RATIO:.2f})")
    print(f"{'environment':<24} {'ours':>22} {'cmaes':>22} {'ratio':>6}  seeds (ours, cmaes)")
    rows = 0
    for key, ours in groups.items():
        if key.method != "ours":
            continue
        cmaes = next((m for k, m in groups.items()
                      if k.method == "cmaes" and (k.task, k.design) == (key.task, key.design)), None)
        if cmaes is None:
            continue
        a, b = steps_estimate(ours), steps_estimate(cmaes)
        ratio = a.mean / b.mean
        verdict = "meets the target" if ratio <= TARGET_RATIO else "misses the target"
        if b.censored:  # CMA-ES never reached 80 %: its true figure is larger, the true ratio smaller
            verdict += " (CMA-ES never reached 80 %: the ratio is an upper bound)"
        print(f"{key.task + '-panda-' + key.design:<24} {_text(a):>22} {_text(b):>22} {ratio:6.2f}  "
              f"({a.n}, {b.n}) {verdict}")
        rows += 1
    if rows == 0:
        print("no Panda environment has finished runs of both methods yet")
    return 0


def _text(estimate) -> str:
    bound = ">=" if estimate.censored else ""
    return f"{bound}{estimate.mean / 1000:.0f}k" + (f" +- {estimate.se / 1000:.0f}k" if estimate.se else "")


if __name__ == "__main__":
    sys.exit(main())
