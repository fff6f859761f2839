"""Design parameters: the physical description of an adaptation, in metres, and its JSON form.

One frozen dataclass per design space (`NoneParams`, `PrimitiveParams`, `HandleParams`,
`MeshParams`, `MeshAxesParams`, `ChainParams`; `Params` is any of them), each with the ranges of
its fields (`Bounds`) and a `validate` that raises `DesignError` on a value outside them. They are
what `learn.design.spaces` decodes a normalised design action into, and they drive the simulation
geometry (`learn.design.geometry`) and the CAD stage (`fab.cad`). Every length is in metres; the mesh
deltas are dimensionless.

`params_to_json` turns parameters into a JSON-ready dict {"space": name, <field>: value, ...}
(tables as lists of lists); `params_from_json` (`learn.design.spaces.params_from_json` for the
registered spaces) rebuilds and validates them from it, refusing
unknown or missing keys. That dict is the "params" entry of a run's design.json (`learn.design.design_file`).

Frame convention (the *attachment frame* of an object's site, see `learn.objects.catalogue`):
- face sites (drawer front, box lid): origin on the face, +z the outward normal, the part grows into
  z >= 0;
- rod sites (bucket bail): origin on the rod axis, +x along the rod, +z the direction in which a
  handle bulges away from the object; sleeves are centred on the rod.

Ranges are chosen for an FDM printer: no solid thinner than 4 mm (cross-section widths, tube
diameters and the thinnest possible hull are all at least 8 mm) and nothing larger than 0.2 m.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import ClassVar

import numpy as np


class DesignError(ValueError):
    """A design action or parameter set that cannot be turned into an adaptation."""


@dataclass(frozen=True)
class Bounds:
    """A closed interval of one physical parameter, in the unit its name carries."""

    low: float
    high: float

    def decode(self, x: float) -> float:
        return float(self.low + (x + 1.0) * 0.5 * (self.high - self.low))

    def encode(self, value: float) -> float:
        return float(2.0 * (value - self.low) / (self.high - self.low) - 1.0)

    def contains(self, value: float, rel_tol: float = 1e-9) -> bool:
        tol = rel_tol * max(abs(self.low), abs(self.high), 1.0)
        return self.low - tol <= value <= self.high + tol


@dataclass(frozen=True)
class NoneParams:
    """No adaptation: the robot has to use the bare object."""

    space: ClassVar[str] = "none"

    def validate(self) -> None:
        return None


@dataclass(frozen=True)
class PrimitiveParams:
    """A cylinder or a square-based cuboid.

    On a face site it stands on the face along +z (a knob); on a rod site it is a sleeve centred on
    the rod, its length along the rod (+x).
    """

    space: ClassVar[str] = "primitive"
    SHAPES: ClassVar[tuple[str, ...]] = ("cylinder", "cuboid")
    WIDTH_M: ClassVar[Bounds] = Bounds(0.016, 0.060)  # cylinder diameter or cuboid side
    LENGTH_M: ClassVar[Bounds] = Bounds(0.020, 0.120)

    shape: str
    width_m: float
    length_m: float

    def validate(self) -> None:
        if self.shape not in self.SHAPES:
            raise DesignError(f"primitive shape must be one of {self.SHAPES}, got {self.shape!r}")
        _check_in(self, "width_m", self.WIDTH_M)
        _check_in(self, "length_m", self.LENGTH_M)


@dataclass(frozen=True)
class HandleParams:
    """A half-torus: tube radius `r_minor_m` swept along a half circle of radius `r_major_m`.

    Its two ends sit on the site at x = -r_major_m and x = +r_major_m; the arc bulges along +z.
    """

    space: ClassVar[str] = "handle"
    R_MAJOR_M: ClassVar[Bounds] = Bounds(0.025, 0.080)
    R_MINOR_M: ClassVar[Bounds] = Bounds(0.004, 0.012)

    r_major_m: float
    r_minor_m: float

    def validate(self) -> None:
        _check_in(self, "r_major_m", self.R_MAJOR_M)
        _check_in(self, "r_minor_m", self.R_MINOR_M)


@dataclass(frozen=True)
class MeshParams:
    """The convex hull of a deformed level-0 icosphere: V' = scale_m * (V + deltas).

    `deltas` holds 12 x 3 offsets of the unit icosphere's vertices (dimensionless, each in
    DELTA bounds). On a face site the hull is lifted so that its lowest point touches the face; on a
    rod site it is centred on the rod.
    """

    space: ClassVar[str] = "mesh"
    DELTA: ClassVar[Bounds] = Bounds(-0.3, 0.3)
    SCALE_M: ClassVar[Bounds] = Bounds(0.015, 0.060)
    N_VERTICES: ClassVar[int] = 12
    SET_IN_FRACTION: ClassVar[float] = 0.0  # on a face the hull stands on its lowest point (`MeshAxesParams`)

    deltas: tuple[tuple[float, float, float], ...]
    scale_m: float

    def validate(self) -> None:
        deltas = np.asarray(self.deltas, dtype=float)
        if deltas.shape != (self.N_VERTICES, 3):
            raise DesignError(f"mesh deltas must be {self.N_VERTICES} x 3, got shape {deltas.shape}")
        if not np.all(np.isfinite(deltas)):
            raise DesignError("mesh deltas contain NaN or infinite values")
        if deltas.min() < self.DELTA.low - 1e-9 or deltas.max() > self.DELTA.high + 1e-9:
            raise DesignError(
                f"mesh deltas must lie in [{self.DELTA.low}, {self.DELTA.high}], "
                f"got [{deltas.min():.4g}, {deltas.max():.4g}]"
            )
        _check_in(self, "scale_m", self.SCALE_M)

    def axis_scales_m(self) -> tuple[float, float, float]:
        """The icosphere's scale along x, y, z (one for all three here)."""
        return (self.scale_m,) * 3


ICOSPHERE_HALF_WIDTH = 0.5 * (1.0 + math.sqrt(5.0)) / math.sqrt(1.0 + (0.5 * (1.0 + math.sqrt(5.0))) ** 2)
"""Half the extent of the unit level-0 icosphere along each axis (its vertices are the cyclic
permutations of (0, +-1, +-phi), normalised): the undeformed hull is 2 x 0.8507 x scale_m wide."""

@dataclass(frozen=True)
class MeshAxesParams:
    """The convex hull of a deformed level-0 icosphere stretched per axis:
    V' = diag(scale_xyz_m) (V + deltas).

    `MeshParams` with one scale per axis of the attachment frame instead of one for all three, so
    that a post, a fin, a bar or a plate is three numbers away from the sphere. Deltas as in
    `MeshParams`. On a rod site the hull is centred on the rod (the paper's mesh when the three
    scales are equal); on a face site it is set into the face by SET_IN_FRACTION of its height and
    cut there, so that it stands on a flat base about 87 % as wide as the hull instead of on a
    point or an edge (which a stretched hull makes a sharp wedge: a thin, weak neck to print).
    """

    space: ClassVar[str] = "mesh_axes"
    DELTA: ClassVar[Bounds] = MeshParams.DELTA
    SCALE_AXIS_M: ClassVar[Bounds] = Bounds(0.015, 0.085)  # as thin as MeshParams (16.5 mm), up to 196 mm long
    N_VERTICES: ClassVar[int] = 12
    SET_IN_FRACTION: ClassVar[float] = 0.25

    deltas: tuple[tuple[float, float, float], ...]
    scale_xyz_m: tuple[float, float, float]

    def validate(self) -> None:
        MeshParams(deltas=self.deltas, scale_m=MeshParams.SCALE_M.low).validate()  # the deltas' checks
        scales = self.scale_xyz_m
        if not isinstance(scales, tuple) or len(scales) != 3:
            raise DesignError(f"scale_xyz_m must be 3 numbers (x, y, z), got {scales!r}")
        for axis, value in zip("xyz", scales, strict=True):
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                raise DesignError(f"scale_xyz_m {axis} must be a finite number, got {value!r}")
            if not self.SCALE_AXIS_M.contains(value):
                raise DesignError(f"scale_xyz_m {axis} = {value:.6g} is outside "
                                  f"[{self.SCALE_AXIS_M.low}, {self.SCALE_AXIS_M.high}]")

    def axis_scales_m(self) -> tuple[float, float, float]:
        """The icosphere's scale along x, y, z."""
        return self.scale_xyz_m


HullParams = MeshParams | MeshAxesParams
"""The deformed-icosphere spaces, whose body is the convex hull of its points (`isinstance` takes it)."""


@dataclass(frozen=True)
class ChainParams:
    """A chain of spheres, consecutive ones hulled pairwise: a bent, tapered bar that can stand as a
    knob, arch back to the site as a handle, or curl into a hook (not convex, unlike the meshes).

    `spheres_xzr_m` holds N_SPHERES rows (x, z, r): the centres lie in the attachment frame's plane
    y = 0 (the plane of the handle's arch, and on a rod the plane its printed halves are split on),
    x along the face or the rod, z the height above the site's base plane (`learn.design.geometry`: the
    face; on a rod a plane just above the rod). The first sphere is the mount and sits on the site
    (z = 0): on a face it is cut there, a hemisphere on its flat foot; on a rod it is a bead around
    the rod. Every other sphere is at least a hemisphere above the base plane, so the chain is one
    connected body for every action; where it dips below that plane it is cut flat there (another
    foot on a face). Any pieces may touch or cross one another: a chain closing on itself is still
    one solid (with a loop), which the printing stage accounts for.
    """

    space: ClassVar[str] = "chain"
    N_SPHERES: ClassVar[int] = 5
    X_M: ClassVar[Bounds] = Bounds(-0.07, 0.07)  # the chain's shadow stays <= 172 mm: its flange fits the box lid
    Z_M: ClassVar[Bounds] = Bounds(0.0, 0.08)
    R_FIRST_M: ClassVar[Bounds] = Bounds(0.010, 0.016)  # on a rod, room for the rod and two alignment pins
    RADIUS_M: ClassVar[Bounds] = Bounds(0.004, 0.012)  # 8-24 mm thick, as the handle's tube

    spheres_xzr_m: tuple[tuple[float, float, float], ...]

    def validate(self) -> None:
        rows = self.spheres_xzr_m
        if not (_is_rows(rows) and len(rows) == self.N_SPHERES and all(len(row) == 3 for row in rows)):
            raise DesignError(f"chain spheres_xzr_m must be {self.N_SPHERES} rows of (x, z, r), got {rows!r}")
        spheres = np.asarray(rows, dtype=float)
        if not np.all(np.isfinite(spheres)):
            raise DesignError("chain spheres_xzr_m contain NaN or infinite values")
        if spheres[0, 1] != 0.0:
            raise DesignError(f"the chain's first sphere sits on the site (z = 0), got z = {spheres[0, 1]:.6g}")
        for i, (x, z, r) in enumerate(spheres):
            radius = self.R_FIRST_M if i == 0 else self.RADIUS_M
            for name, value, bounds in (("x", x, self.X_M), ("z", z, self.Z_M), ("r", r, radius)):
                if not bounds.contains(value):
                    raise DesignError(f"chain sphere {i} {name} = {value:.6g} is outside [{bounds.low}, {bounds.high}]")


def _is_rows(value) -> bool:
    return isinstance(value, (tuple, list)) and all(isinstance(row, (tuple, list)) for row in value)


Params = NoneParams | PrimitiveParams | HandleParams | MeshParams | MeshAxesParams | ChainParams


def _check_in(params: object, field: str, bounds: Bounds) -> None:
    value = getattr(params, field)
    if not isinstance(value, (int, float)) or not math.isfinite(value):
        raise DesignError(f"{field} must be a finite number, got {value!r}")
    if not bounds.contains(value):
        raise DesignError(f"{field} = {value:.6g} is outside [{bounds.low}, {bounds.high}]")


ROW_FIELDS = frozenset({"deltas", "spheres_xzr_m"})
"""Parameters that are a table (a tuple of rows of numbers): lists of lists in JSON."""


def params_to_json(params: Params) -> dict:
    """A JSON-ready dict: {"space": name, <field>: value, ...}; lengths in metres."""
    body = dataclasses.asdict(params)
    for key in ROW_FIELDS.intersection(body):
        body[key] = [list(row) for row in body[key]]
    if "scale_xyz_m" in body:
        body["scale_xyz_m"] = list(body["scale_xyz_m"])
    return {"space": params.space, **body}


def params_from_json(data: dict, params_types: Mapping[str, type]) -> Params:
    """Rebuild and validate parameters from `params_to_json` output, `params_types` naming each
    space's dataclass (`learn.design.spaces.params_from_json` passes the registered spaces'); unknown
    keys are refused."""
    if not isinstance(data, dict) or "space" not in data:
        raise DesignError("design parameters must be an object with a 'space' key")
    space = data["space"]
    if space not in params_types:
        raise DesignError(f"unknown design space {space!r}; choose one of {sorted(params_types)}")
    cls = params_types[space]
    fields = {f.name for f in dataclasses.fields(cls)}
    given = set(data) - {"space"}
    if given != fields:
        raise DesignError(
            f"{space} parameters take exactly {sorted(fields)}; "
            f"missing {sorted(fields - given)}, unknown {sorted(given - fields)}"
        )
    values = {k: data[k] for k in fields}
    for key in ROW_FIELDS.intersection(values):
        try:
            values[key] = tuple(tuple(float(v) for v in row) for row in values[key])
        except (TypeError, ValueError) as exc:
            raise DesignError(f"{space} {key} must be a list of rows of numbers: {exc}") from None
    if "scale_xyz_m" in values:
        if not isinstance(values["scale_xyz_m"], (list, tuple)):
            raise DesignError(f"scale_xyz_m must be a list of 3 numbers, got {values['scale_xyz_m']!r}")
        values["scale_xyz_m"] = tuple(values["scale_xyz_m"])
    params = cls(**values)
    params.validate()
    return params
