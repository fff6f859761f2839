"""Every print-cost estimator's errors against the stored slicer samples, and the latest one refitted.

    python benchmarks/print_cost_fit.py [--samples tests/data/print_cost_samples.json]

For each version of `learn.design.print_estimate.ESTIMATORS` it prints the median, 90th-percentile and
largest absolute relative error of grams and minutes over all samples, per fitted model (site kind x
design space) and per design space, of the coefficients it ships with. Version 1 was fitted on the first
set of samples (seed 0) only, so on the second set its figures are out of sample. For the latest version
it also prints the coefficients `fit` finds on all samples (what `ESTIMATORS` holds) and the same
errors leave-one-out (each sample priced by the fit of all the others). Targets: grams within 5 %,
minutes within 15 %, the smallest parts included (a row gives those sliced under 90 min).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from learn.design import print_estimate

TARGETS = {"grams": 0.05, "minutes": 0.15}
SMALL_MIN = 90.0  # the practical objective's print-time budget: the parts the design step trains with


def relative_errors(samples: list[dict], found: list[dict], version: int, fitted=None) -> dict[str, np.ndarray]:
    """|estimate - slicer| / slicer of every sample, grams and minutes (`fitted`: coefficients; by default
    those of the version, or, if callable, `fitted(i)` the coefficients to price sample i with)."""
    out = {"grams": [], "minutes": []}
    for i, (s, row) in enumerate(zip(samples, found, strict=True)):
        coefficients = fitted(i) if callable(fitted) else fitted
        cost = print_estimate.priced(row, print_estimate.model_key(s["space"], s["site"]), version, coefficients)
        out["grams"].append(abs(cost.grams - s["slicer_g"]) / s["slicer_g"])
        out["minutes"].append(abs(cost.minutes - s["slicer_min"]) / s["slicer_min"])
    return {k: np.asarray(v) for k, v in out.items()}


def leave_one_out(samples: list[dict], found: list[dict], version: int) -> dict[str, np.ndarray]:
    def refit(i: int) -> dict:
        return print_estimate.fit(samples[:i] + samples[i + 1:], version, found[:i] + found[i + 1:])

    return relative_errors(samples, found, version, refit)


def summary(errors: dict[str, np.ndarray]) -> str:
    return "  ".join(f"{k} {np.median(v):5.1%} {np.percentile(v, 90):5.1%} {v.max():6.1%}" for k, v in errors.items())


def table(title: str, samples: list[dict], errors: dict[str, np.ndarray]) -> None:
    """Rows overall, per model, per space and for the parts within the practical print time: n, then
    median, p90 and max of grams and of minutes."""
    print(f"\n{title}\n{'':24} {'n':>4}  {'grams: median p90 max':26}  minutes: median p90 max")
    groups = {"all": np.ones(len(samples), bool)}
    for key in sorted({print_estimate.model_key(s["space"], s["site"]) for s in samples}):
        groups[key] = np.array([print_estimate.model_key(s["space"], s["site"]) == key for s in samples])
    for space in sorted({s["space"] for s in samples}):
        groups[f"space {space}"] = np.array([s["space"] == space for s in samples])
    groups[f"sliced < {SMALL_MIN:g} min"] = np.array([s["slicer_min"] < SMALL_MIN for s in samples])
    for name, mask in groups.items():
        print(f"{name:24} {mask.sum():4d}  " + summary({k: v[mask] for k, v in errors.items()}))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=Path, default=Path("tests/data/print_cost_samples.json"))
    args = parser.parse_args()
    samples = json.loads(args.samples.read_text())["samples"]
    print(f"{len(samples)} designs; targets: grams within {TARGETS['grams']:.0%}, "
          f"minutes within {TARGETS['minutes']:.0%}")
    for version in sorted(print_estimate.ESTIMATORS):
        found = [print_estimate.sample_features(s, version) for s in samples]
        table(f"version {version}, as shipped", samples, relative_errors(samples, found, version))
        if version == print_estimate.LATEST_ESTIMATOR:
            fitted = print_estimate.fit(samples, version, found)
            print(f"\nits fit on all samples, coefficients of {', '.join(print_estimate.get_estimator(version).names)}:")
            for key, coefficients in fitted.items():
                for target, values in coefficients.items():
                    print(f"  {key:15} {target:7} {values}")
            table(f"version {version}, leave-one-out", samples, leave_one_out(samples, found, version))


if __name__ == "__main__":
    main()
