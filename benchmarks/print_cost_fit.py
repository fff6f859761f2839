"""Fit `learn.print_cost` to the stored slicer samples and print its errors, in sample and leave-one-out.

    python benchmarks/print_cost_fit.py [--samples tests/data/print_cost_samples.json]

Prints the coefficients per site kind (what `learn.print_cost.COEFFICIENTS` holds) and the median and
90th-percentile absolute relative error of grams and minutes (targets: median <= 5 % and <= 15 %).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from learn import print_cost
from learn.design_spaces import get_design_space
from learn.objects import load_object


def errors(samples: list[dict], coefficients: dict) -> dict[str, float]:
    saved = dict(print_cost.COEFFICIENTS)
    print_cost.COEFFICIENTS.update(coefficients)
    try:
        out = {"grams": [], "minutes": []}
        for s in samples:
            params = get_design_space(s["space"]).decode(np.asarray(s["action"])).params
            cost = print_cost.estimate(params, load_object(s["task"]).site.kind)
            out["grams"].append(abs(cost.grams - s["slicer_g"]) / s["slicer_g"])
            out["minutes"].append(abs(cost.minutes - s["slicer_min"]) / s["slicer_min"])
        return out
    finally:
        print_cost.COEFFICIENTS.clear()
        print_cost.COEFFICIENTS.update(saved)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=Path, default=Path("tests/data/print_cost_samples.json"))
    args = parser.parse_args()
    samples = json.loads(args.samples.read_text())["samples"]
    site = {s["task"]: load_object(s["task"]).site.kind for s in samples}
    fitted = {kind: print_cost.fit([s for s in samples if site[s["task"]] == kind], kind) for kind in ("face", "rod")}
    print(json.dumps(fitted, indent=1))
    in_sample = errors(samples, fitted)
    left_out = {"grams": [], "minutes": []}
    for i, sample in enumerate(samples):
        kind = site[sample["task"]]
        rest = [s for j, s in enumerate(samples) if j != i and site[s["task"]] == kind]
        for key, values in errors([sample], {kind: print_cost.fit(rest, kind)}).items():
            left_out[key] += values
    for name, result in (("in sample", in_sample), ("leave-one-out", left_out)):
        print(name + ": " + ", ".join(f"{k} median {np.median(v):.1%}, p90 {np.percentile(v, 90):.1%}"
                                      for k, v in result.items()))


if __name__ == "__main__":
    main()
