"""Fit `learn.design.print_cost` to the stored slicer samples and print its errors, in sample and leave-one-out.

    python benchmarks/print_cost_fit.py [--samples tests/data/print_cost_samples.json]

Prints the coefficients per site kind and design space (what `learn.design.print_cost.COEFFICIENTS` holds)
and the median and 90th-percentile absolute relative error of grams and minutes (targets: median
<= 5 % and <= 15 %), over all samples and per model.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from learn.design import print_cost
from learn.design.spaces import get_design_space


def errors(samples: list[dict], coefficients: dict) -> dict[str, list[float]]:
    out = {"grams": [], "minutes": []}
    for s in samples:
        params = get_design_space(s["space"]).decode(np.asarray(s["action"])).params
        cost = print_cost.estimate(params, s["site"], coefficients)
        out["grams"].append(abs(cost.grams - s["slicer_g"]) / s["slicer_g"])
        out["minutes"].append(abs(cost.minutes - s["slicer_min"]) / s["slicer_min"])
    return out


def summary(result: dict[str, list[float]]) -> str:
    return ", ".join(f"{k} median {np.median(v):.1%}, p90 {np.percentile(v, 90):.1%}" for k, v in result.items())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=Path, default=Path("tests/data/print_cost_samples.json"))
    args = parser.parse_args()
    samples = json.loads(args.samples.read_text())["samples"]
    fitted = print_cost.fit(samples)
    print(json.dumps(fitted, indent=1))
    left_out = {"grams": [], "minutes": []}
    for i, sample in enumerate(samples):
        rest = [s for j, s in enumerate(samples) if j != i]
        for key, values in errors([sample], print_cost.fit(rest)).items():
            left_out[key] += values
    print(f"{len(samples)} designs")
    print("in sample: " + summary(errors(samples, fitted)))
    print("leave-one-out: " + summary(left_out))
    for key in fitted:
        group = [s for s in samples if print_cost.model_key(s["space"], s["site"]) == key]
        print(f"  {key} ({len(group)} designs), in sample: " + summary(errors(group, fitted)))


if __name__ == "__main__":
    main()
