"""What a design costs to print, estimated in the design step without CAD or a slicer.

`estimate(params, site_kind)` -> grams of PLA and minutes on the project's Ender-3 profile (0.2 mm
layers, 2 perimeters, 40 % infill), from a few features of the simulated body (`features`): its
volume, surface area, bounding box and footprint, plus the mount that the fabrication stage adds
(a flange on a face, a sleeve on a rod), which grows with the footprint. The model is linear in
those features, one set of coefficients per site kind, fitted by least squares to PrusaSlicer's own
figures for sample designs of every design space and task (`benchmarks/print_cost_samples.py`
writes them to `tests/data/print_cost_samples.json`; `fit` recomputes the coefficients below from
that file, and a test holds the estimator to its error targets on it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learn.design_spaces import NoneParams, Params
from learn.geometry import build_mesh

FEATURES = ("volume_cm3", "area_cm2", "footprint_cm2", "height_cm", "one")
# Fitted by `fit` on tests/data/print_cost_samples.json (see the module docstring).
# 53 designs; median absolute error in sample 4.5 % (grams), 4.3 % (minutes); leave-one-out 5.0 %, 5.4 %
# (benchmarks/print_cost_fit.py).
COEFFICIENTS: dict[str, dict[str, tuple[float, ...]]] = {
    "face": {"grams": (0.247546, 0.14734, 0.853641, 0.935714, -5.5978),
             "minutes": (2.042761, 0.478313, 6.209017, 10.592842, -37.506865)},
    "rod": {"grams": (0.436844, 0.058247, 0.144507, -0.618982, 4.683726),
            "minutes": (3.446984, -0.261665, 1.157224, 1.774021, 36.485589)},
}


@dataclass(frozen=True)
class PrintCost:
    grams: float
    minutes: float


@dataclass(frozen=True)
class PrintCostConfig:
    """How the design step prices a print (both off by default)."""

    material_weight_per_g: float = 0.0
    """design-step reward per gram of PLA (subtracted; unscaled reward units)"""
    max_print_min: float = 0.0
    """print-time budget: a design estimated over it is refused like an invalid one, its return scaled
    by 1 + how far over (`learn.rollouts.episode_return`); 0: no budget"""

    @property
    def active(self) -> bool:
        return self.material_weight_per_g > 0.0 or self.max_print_min > 0.0

    def validate(self) -> None:
        if not (np.isfinite(self.material_weight_per_g) and self.material_weight_per_g >= 0.0):
            raise ValueError(f"material_weight_per_g must be >= 0, got {self.material_weight_per_g}")
        if not (np.isfinite(self.max_print_min) and self.max_print_min >= 0.0):
            raise ValueError(f"max_print_min must be >= 0 (0: no budget), got {self.max_print_min}")


def features(params: Params, site_kind: str) -> dict[str, float]:
    """The body's volume (cm^3), surface area (cm^2), footprint on the site (cm^2: the bounding box
    across the face, or along and around the rod) and height off the site (cm)."""
    mesh = build_mesh(params, site_kind)
    if mesh is None:
        return dict.fromkeys(FEATURES, 0.0)
    extents_cm = np.asarray(mesh.extents) * 100.0
    if site_kind == "face":
        footprint, height = extents_cm[0] * extents_cm[1], extents_cm[2]
    else:  # a sleeve along the rod (x): its length times its girth
        footprint, height = extents_cm[0] * (extents_cm[1] + extents_cm[2]), max(extents_cm[1], extents_cm[2])
    return {"volume_cm3": float(mesh.volume) * 1e6, "area_cm2": float(mesh.area) * 1e4,
            "footprint_cm2": float(footprint), "height_cm": float(height), "one": 1.0}


def estimate(params: Params, site_kind: str) -> PrintCost:
    if isinstance(params, NoneParams):
        return PrintCost(0.0, 0.0)
    f = np.array([features(params, site_kind)[k] for k in FEATURES])
    c = COEFFICIENTS[site_kind]
    return PrintCost(grams=max(float(f @ np.asarray(c["grams"])), 0.0),
                     minutes=max(float(f @ np.asarray(c["minutes"])), 0.0))


def fit(samples: list[dict], site_kind: str) -> dict[str, tuple[float, ...]]:
    """Least-squares coefficients of grams and minutes for one site kind from slicer samples."""
    rows = np.array([[s["features"][k] for k in FEATURES] for s in samples])
    out = {}
    for target, key in (("grams", "slicer_g"), ("minutes", "slicer_min")):
        y = np.array([s[key] for s in samples])
        # Relative error is what matters (a 5 g knob and a 60 g handle): weight rows by 1 / y.
        weights = 1.0 / np.maximum(y, 1e-6)
        coef, *_ = np.linalg.lstsq(rows * weights[:, None], y * weights, rcond=None)
        out[target] = tuple(round(float(v), 6) for v in coef)
    return out
