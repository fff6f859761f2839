"""What a design costs to print, estimated in the design step without CAD or a slicer.

`estimate(params, site_kind)` -> grams of PLA and minutes on the project's Ender-3 profile (0.2 mm
layers, 2 perimeters, 40 % infill), linear in a few features of the simulated body, one set of
coefficients per site kind and design space (`model_key`), fitted by weighted least squares (relative
error) to PrusaSlicer's own figures for sample designs of every design space and task
(`benchmarks/print_cost_samples.py` writes them to `tests/data/print_cost_samples.json`; `fit`
recomputes the coefficients from that file, and tests hold the estimators to it).

The estimators are versioned (`ESTIMATORS`), and a run names the one it prices with
(`PrintCostConfig.estimator`), so that a refit never changes what an existing run folder trains and
evaluates with:

- version 1, the first fit: the body's volume, surface area, footprint and height, with the mount
  left to the coefficients; on the same designs 10 % (grams) and 9 % (minutes) for 90 % of them and
  up to 23 % and 24 % (arches and chains that need support, mesh_axes hulls).
- version 2 (`LATEST_ESTIMATOR`): features shaped like the print, each a part of what the slicer
  lays down (`print_features`): the body's skin and its infilled interior, the flange fab stands a
  face part on (its pad, sized from the footprint as `learn.design.mountability` lays it out) and a
  hull's neck, the support under overhangs too wide to bridge, the layers, and on a rod the channel
  and the split faces of the two halves. On the 342 stored designs its error is within 2.5 % (grams)
  and 3.1 % (minutes) for 90 % of them and at most 5.7 % and 7.9 %, within 3.1 % and 3.5 % for every
  part sliced under 90 min; leave-one-out 3.0 % and 3.8 % for 90 %, at most 7.9 % and 10.0 %
  (`benchmarks/print_cost_fit.py`).

Both are deterministic and cheap beside building the body's mesh: version 2 takes well under a
millisecond for a primitive, a few for a chain or a handle (rays under its overhangs), 10 to 50 for the
largest handles.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull
from trimesh.ray.ray_triangle import RayMeshIntersector

from learn.design.geometry import build_mesh
from learn.design.mountability import FACE_MOUNT, face_footprint, layout_flange, neck_points_m
from learn.design.params import Params
from learn.design.spaces import get_design_space

LAYER_MM = 0.2
"""the Ender-3 profile's layer height (fab/profiles/ender3.ini)"""
SHELL_MM = 0.9
"""the profile's two 0.45 mm perimeters: the solid skin under every surface (top and bottom layers,
5 and 4 of 0.2 mm, are about as thick)"""
OVERHANG_DEG = 45.0
"""the profile's support threshold (`support_material_threshold`, fab's `printability.MAX_OVERHANG_DEG`)"""
BRIDGE_MM = 5.0
"""an overhang no wider than this is bridged, not supported (fab's `printability.MAX_BRIDGE_MM`)"""
OPEN_FACE_M = (10.0, 10.0)
"""a face that any flange lies on: the flange's layout as `learn.design.mountability.layout_flange` makes
it when the pad fits the site (holes beyond the ends along x), the site itself not being known here"""


def model_key(space: str, site_kind: str) -> str:
    """Which fitted model prices a design of `space`: its own, or the one its space names (mesh_axes
    hulls are priced as mesh hulls: same mount)."""
    return f"{site_kind}/{get_design_space(space).print_cost_model or space}"


@dataclass(frozen=True)
class PrintCost:
    grams: float
    minutes: float


V1_FEATURES = ("volume_cm3", "area_cm2", "footprint_cm2", "height_cm", "one")
# Fitted by `fit(samples, 1)` on the first 143 designs of tests/data/print_cost_samples.json, one model per
# site kind and design space: the spaces' mounts differ (a handle's two feet, a chain's loops), and one model
# per site kind missed handles by -10 to -30 %. Kept as fitted: run folders priced with it train as they did.
V1_COEFFICIENTS: dict[str, dict[str, tuple[float, ...]]] = {
    "face/chain": {"grams": (0.533737, 0.056652, 0.411075, 0.568674, -2.36867),
                  "minutes": (3.13656, 0.944004, 2.047737, 3.782713, -14.799671)},
    "face/handle": {"grams": (0.106895, 1.72847, -5.046168, -3.237478, 5.866864),
                   "minutes": (2.056412, 6.652482, -18.782366, -4.045418, 20.718861)},
    "face/mesh": {"grams": (0.441434, 0.169153, 0.235619, -0.870607, 2.183543),
                 "minutes": (3.029476, 0.801647, 2.50488, -0.11742, 5.876464)},
    "face/primitive": {"grams": (0.50201, 0.019454, 0.268205, 0.258222, 1.159472),
                      "minutes": (3.717367, -0.178468, 1.769603, 4.416038, 8.473317)},
    "rod/chain": {"grams": (0.473419, 0.147194, -0.008597, 0.031807, -0.446707),
                 "minutes": (3.228516, 1.177913, -0.119501, 0.454426, 3.847707)},
    "rod/handle": {"grams": (0.726877, 0.038748, -0.034825, 0.841131, 4.944925),
                  "minutes": (5.148983, 0.222537, -0.28381, 7.172339, 41.853535)},
    "rod/mesh": {"grams": (0.440096, 0.155337, 0.013101, -0.284873, 0.281608),
                "minutes": (3.001265, 1.164193, 0.24644, -1.464809, 7.408735)},
    "rod/primitive": {"grams": (0.476379, 0.032978, 0.150027, 0.390075, -0.220982),
                     "minutes": (3.439472, -0.509014, 1.825096, 10.471672, -2.516538)},
}


def body_features(params: Params, site_kind: str, mesh=None) -> dict[str, float]:
    """Version 1's features: the body's volume (cm^3), surface area (cm^2), footprint on the site (cm^2:
    the bounding box across the face, or along and around the rod) and height off the site (cm).
    `mesh`: the body (`build_mesh(params, site_kind)`) when the caller has built it."""
    mesh = build_mesh(params, site_kind) if mesh is None else mesh
    if mesh is None:
        return dict.fromkeys(V1_FEATURES, 0.0)
    extents_cm = np.asarray(mesh.extents) * 100.0
    if site_kind == "face":
        footprint, height = extents_cm[0] * extents_cm[1], extents_cm[2]
    else:  # a sleeve along the rod (x): its length times its girth
        footprint, height = extents_cm[0] * (extents_cm[1] + extents_cm[2]), max(extents_cm[1], extents_cm[2])
    return {"volume_cm3": float(mesh.volume) * 1e6, "area_cm2": float(mesh.area) * 1e4,
            "footprint_cm2": float(footprint), "height_cm": float(height), "one": 1.0}


V2_FEATURES = ("shell_cm3", "interior_cm3", "flange_cm2", "foot_cm2", "neck_cm3", "support_cm2", "support_cm3",
               "layers", "rod_cm", "split_cm2", "one")
# Fitted by `fit(samples, 2)` on every design of tests/data/print_cost_samples.json (both sets), one model per
# site kind and design space; a feature a model's designs never have (a face part's rod) weighs 0 there.
V2_COEFFICIENTS: dict[str, dict[str, tuple[float, ...]]] = {
    "face/chain": {
        "grams": (2.035907, 0.326584, 0.320105, -0.255744, 0.0, 0.075708, 0.421351, 0.001758, 0.0, 0.0, -0.893025),
        "minutes": (18.13793, 2.01678, 1.635825, -1.7638, 0.0, 1.645684, 1.785235, 0.028946, 0.0, 0.0, -4.882887)},
    "face/handle": {
        "grams": (1.693762, 0.710351, -1.415398, 1.299629, 0.0, 0.89977, 0.331011, 0.099302, 0.0, 0.0, 1.735521),
        "minutes": (-92.761584, 6.185125, 32.268905, -16.783922, 0.0, 4.394243, 1.494172, -0.134751, 0.0, 0.0,
                    -85.657162)},
    "face/mesh": {
        "grams": (1.444511, 0.47967, 0.283979, -0.114531, -0.36362, 0.104465, 0.401287, -0.001092, 0.0, 0.0, 0.431196),
        "minutes": (11.317193, 3.347764, 1.435557, -0.65999, -2.409139, 1.038502, 2.459702, 0.02544, 0.0, 0.0,
                    6.256944)},
    "face/primitive": {
        "grams": (0.553378, 0.521453, 0.767631, -0.80762, 0.0, 0.0, 0.0, 0.006221, 0.0, 0.0, -1.893679),
        "minutes": (-0.085025, 3.936912, 6.920001, -7.883854, 0.0, 0.0, 0.0, 0.099357, 0.0, 0.0, -19.070058)},
    "rod/chain": {
        "grams": (1.654003, 0.524936, 0.0, 0.0, 0.0, 0.0, 0.0, -0.018911, 0.016498, 0.038721, 1.456517),
        "minutes": (11.856415, 3.382174, 0.0, 0.0, 0.0, 0.0, 0.0, 0.079303, 0.168433, 0.958365, 6.728834)},
    "rod/handle": {
        "grams": (-5.546808, 0.89334, 0.0, 0.0, 0.0, 0.0, 0.0, 0.156768, 0.668106, 1.818547, 2.90757),
        "minutes": (-0.961455, 5.873383, 0.0, 0.0, 0.0, 0.0, 0.0, 0.551692, 3.892184, -0.089525, 38.29658)},
    "rod/mesh": {
        "grams": (1.188681, 0.478363, 0.0, 0.0, 0.0, 0.0, 0.0, 0.003561, 0.11478, 0.345736, -0.148224),
        "minutes": (11.961238, 3.369863, 0.0, 0.0, 0.0, 0.0, 0.0, 0.033556, 1.938854, 0.28342, 3.882275)},
    "rod/primitive": {
        "grams": (0.052344, 0.529865, 0.0, 0.0, 0.0, 0.0, 0.0, 0.04852, 0.434976, 0.279167, -1.291863),
        "minutes": (-8.119518, 4.092223, 0.0, 0.0, 0.0, 0.0, 0.0, 0.737004, 6.254024, 1.695515, -14.715447)},
}


def print_features(params: Params, site_kind: str, mesh=None) -> dict[str, float]:
    """Version 2's features, each a part of what the slicer lays down: the body's skin (`shell_cm3`: its
    area times SHELL_MM, at most its volume) and its infilled rest (`interior_cm3`); on a face the flange
    fab stands the part on (`flange_cm2`: the pad's area, as `learn.design.mountability.layout_flange`
    sizes it from the footprint; solid, and a slow first layer) less the body's footprint buried in it
    (`foot_cm2`), and under a hull the neck that fuses it to the flange (`neck_cm3`: the hull of
    `learn.design.mountability.neck_points_m`); the support under overhangs (`support`); the layers
    (`layers`: the print's height over LAYER_MM: a layer change each); on a rod the length of the channel
    cut through the sleeve (`rod_cm`) and the mean section of the split face each half prints on
    (`split_cm2`). `mesh`: the body when the caller has built it."""
    mesh = build_mesh(params, site_kind) if mesh is None else mesh
    if mesh is None:
        return dict.fromkeys(V2_FEATURES, 0.0)
    volume_cm3, area_cm2 = float(mesh.volume) * 1e6, float(mesh.area) * 1e4
    shell_cm3 = min(area_cm2 * SHELL_MM / 10.0, volume_cm3)
    lo_mm, hi_mm = np.asarray(mesh.bounds) * 1e3
    found = {"shell_cm3": shell_cm3, "interior_cm3": volume_cm3 - shell_cm3, "flange_cm2": 0.0, "foot_cm2": 0.0,
             "neck_cm3": 0.0, **support(mesh, site_kind), "layers": 0.0, "rod_cm": 0.0, "split_cm2": 0.0, "one": 1.0}
    if site_kind == "face":
        footprint = face_footprint(params)
        layout = layout_flange(footprint, OPEN_FACE_M)
        found["flange_cm2"] = float(np.prod(layout.pad_hi_m - layout.pad_lo_m)) * 1e4
        found["foot_cm2"] = float(sum(np.prod(hi - lo) for lo, hi in footprint.islands_m)) * 1e4
        found["layers"] = float(hi_mm[2]) / LAYER_MM
        if get_design_space(params.space).mount.neck:  # a hull: fab fuses it to the flange on its neck
            found["neck_cm3"] = float(ConvexHull(neck_points_m(np.asarray(mesh.vertices))).volume) * 1e6
    else:  # two halves split on y = 0 around the rod (x), each printed on its split face
        half_mm = max(float(hi_mm[1]), float(-lo_mm[1]))
        found["layers"] = half_mm / LAYER_MM
        found["rod_cm"] = float(hi_mm[0] - lo_mm[0]) / 10.0
        found["split_cm2"] = volume_cm3 / max(2.0 * half_mm / 10.0, 1e-9)
    return found


def support(mesh, site_kind: str) -> dict[str, float]:
    """The support the slicer adds under the body as it prints (face parts on their flange, z up; rod parts
    as two halves on their split face y = 0): its contact area (`support_cm2`: the faces steeper than
    OVERHANG_DEG from vertical above the bed, projected on it: the dense interface layers) and its room
    (`support_cm3`: each such face's area times the drop below it to the body or the bed: the sparse
    towers). None when no edge-connected region of those faces is wider than BRIDGE_MM: fab's
    printability check then asks for no support (the printer bridges them)."""
    normals, centres_m = np.asarray(mesh.face_normals), np.asarray(mesh.triangles_center)
    if site_kind == "face":
        up, height_m, bed_m, across = normals[:, 2], centres_m[:, 2], FACE_MOUNT.flange_thickness_m, [0, 1]
        downs = np.tile([0.0, 0.0, -1.0], (len(normals), 1))
    else:  # each half's up is away from the split plane
        side = np.where(centres_m[:, 1] >= 0.0, 1.0, -1.0)
        up, height_m, bed_m, across = normals[:, 1] * side, np.abs(centres_m[:, 1]), 1e-4, [0, 2]
        downs = np.column_stack([np.zeros_like(side), -side, np.zeros_like(side)])
    steep = (up < -np.sin(np.radians(OVERHANG_DEG))) & (height_m > bed_m)
    if not _has_wide_region(mesh, steep, across):
        return {"support_cm2": 0.0, "support_cm3": 0.0}
    shadow_m2 = np.asarray(mesh.area_faces)[steep] * -up[steep]
    drop_m = _drop_m(mesh, centres_m[steep], downs[steep], height_m[steep])
    return {"support_cm2": float(np.sum(shadow_m2)) * 1e4, "support_cm3": float(np.sum(shadow_m2 * drop_m)) * 1e6}


def _drop_m(mesh, points_m: np.ndarray, downs: np.ndarray, height_m: np.ndarray) -> np.ndarray:
    """How far below each of `points_m` (on the body's surface), along its `downs`, the body is again, or
    the bed (`height_m` away) if nearer or nothing is: where support standing under that point ends.
    Rays on the exact triangles (trimesh's ray_triangle, the same on every machine)."""
    origins = points_m + 1e-5 * downs  # off the face the ray starts on
    hits, rays, _ = RayMeshIntersector(mesh).intersects_location(origins, downs, multiple_hits=False)
    drop_m = np.array(height_m, dtype=float)
    if len(rays):
        distance_m = np.einsum("ij,ij->i", hits - origins[rays], downs[rays])
        drop_m[rays] = np.minimum(drop_m[rays], np.maximum(distance_m, 0.0))
    return drop_m


def _has_wide_region(mesh, mask: np.ndarray, across: list[int]) -> bool:
    """Does an edge-connected group of the faces in `mask` span more than BRIDGE_MM both ways across the
    bed (`across`: the bed plane's two axes)?"""
    if not mask.any():
        return False
    import trimesh

    adjacency = mesh.face_adjacency[np.all(mask[mesh.face_adjacency], axis=1)]
    vertices_mm = np.asarray(mesh.vertices)[:, across] * 1e3
    for group in trimesh.graph.connected_components(adjacency, nodes=np.flatnonzero(mask), min_len=1):
        points = vertices_mm[np.asarray(mesh.faces)[np.asarray(group)].reshape(-1)]
        if (points.max(axis=0) - points.min(axis=0)).min() > BRIDGE_MM:
            return True
    return False


@dataclass(frozen=True)
class Estimator:
    """One fitted estimate: the features it reads off a design (a function of params, site kind and the
    body's mesh, named `names` in that order) and its coefficients of grams and minutes per model
    (`model_key`)."""

    features: Callable[..., dict[str, float]]
    names: tuple[str, ...]
    coefficients: dict[str, dict[str, tuple[float, ...]]]


ESTIMATORS: dict[int, Estimator] = {
    1: Estimator(body_features, V1_FEATURES, V1_COEFFICIENTS),
    2: Estimator(print_features, V2_FEATURES, V2_COEFFICIENTS),
}
"""Every estimator a run may name (`PrintCostConfig.estimator`). One is never refitted in place: a run
prices its designs as it did when it trained; a refit is a new version."""
LATEST_ESTIMATOR = 2
"""what new runs price with"""


def get_estimator(version: int) -> Estimator:
    """Estimator `version` of ESTIMATORS, or ValueError naming the versions there are."""
    if isinstance(version, bool) or not isinstance(version, int) or version not in ESTIMATORS:
        raise ValueError(f"no print-cost estimator {version!r}: the versions are {sorted(ESTIMATORS)}")
    return ESTIMATORS[version]


def features(params: Params, site_kind: str, mesh=None, version: int = LATEST_ESTIMATOR) -> dict[str, float]:
    """The features of estimator `version` of `params` on a site of `site_kind`."""
    return get_estimator(version).features(params, site_kind, mesh)


def estimate(params: Params, site_kind: str, coefficients: dict | None = None, mesh=None,
             version: int = LATEST_ESTIMATOR) -> PrintCost:
    """Grams and minutes of `params` on a site of `site_kind` by estimator `version` (`coefficients`:
    its own by default, or others of the same features, as `fit` returns)."""
    mesh = build_mesh(params, site_kind) if mesh is None else mesh
    if mesh is None:  # no adaptation
        return PrintCost(0.0, 0.0)
    found = get_estimator(version).features(params, site_kind, mesh)
    return priced(found, model_key(params.space, site_kind), version, coefficients)


def priced(found: dict[str, float], model: str, version: int = LATEST_ESTIMATOR,
           coefficients: dict | None = None) -> PrintCost:
    """Grams and minutes of a design whose estimator-`version` features are `found`, by the fitted model
    `model` (`model_key`): the features' linear combination, never below 0."""
    estimator = get_estimator(version)
    f = np.array([found[k] for k in estimator.names])
    c = (estimator.coefficients if coefficients is None else coefficients)[model]
    return PrintCost(grams=max(float(f @ np.asarray(c["grams"])), 0.0),
                     minutes=max(float(f @ np.asarray(c["minutes"])), 0.0))


def sample_features(sample: dict, version: int) -> dict[str, float]:
    """Estimator `version`'s features of a slicer sample's design (its "space", "action" and "site")."""
    params = get_design_space(sample["space"]).decode(np.asarray(sample["action"])).params
    return features(params, sample["site"], version=version)


def fit(samples: list[dict], version: int = LATEST_ESTIMATOR,
        found: list[dict] | None = None) -> dict[str, dict[str, tuple[float, ...]]]:
    """Weighted least-squares coefficients of estimator `version`'s features for grams and minutes per
    model (`model_key`) from slicer samples (each with its "site" kind, "space", "action" and the slicer's
    "slicer_g" and "slicer_min"). `found`: the samples' features when the caller has them
    (`sample_features`), e.g. to refit leaving one out."""
    found = [sample_features(s, version) for s in samples] if found is None else found
    groups: dict[str, list[tuple[dict, dict]]] = {}
    for sample, row in zip(samples, found, strict=True):
        groups.setdefault(model_key(sample["space"], sample["site"]), []).append((sample, row))
    return {key: _fit_group(group, get_estimator(version).names) for key, group in sorted(groups.items())}


def _fit_group(group: list[tuple[dict, dict]], names: tuple[str, ...]) -> dict[str, tuple[float, ...]]:
    rows = np.array([[row[k] for k in names] for _, row in group])
    out = {}
    for target, key in (("grams", "slicer_g"), ("minutes", "slicer_min")):
        y = np.array([s[key] for s, _ in group])
        # Relative error is what matters (a 5 g knob and a 60 g handle): weight rows by 1 / y.
        weights = 1.0 / np.maximum(y, 1e-6)
        coef, *_ = np.linalg.lstsq(rows * weights[:, None], y * weights, rcond=None)
        out[target] = tuple(round(float(v), 6) + 0.0 for v in coef)  # + 0.0: no -0.0
    return out
