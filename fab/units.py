"""The one place where metres become millimetres.

The learning side speaks metres in the attachment frame (`learn.design_params`, `learn.geometry`);
the CAD stage, the printability checks and every STL written for a printer speak millimetres. The
dataclasses below are the design parameters and the site converted once, at the boundary, so that no
other module multiplies by 1000. STL files carry no units: files meant for a printer are in mm, the
simulation mesh is in m and its name says so.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learn.design_params import ChainParams, HandleParams, HullParams, NoneParams, Params, PrimitiveParams
from learn.geometry import ConvexPart, mesh_hull_points
from learn.objects import Site

from .errors import CadError

MM_PER_M = 1000.0


def m_to_mm(value_m):
    """Metres (scalar or array) to millimetres."""
    return np.asarray(value_m, dtype=float) * MM_PER_M if np.ndim(value_m) else float(value_m) * MM_PER_M


def mm_to_m(value_mm):
    """Millimetres (scalar or array) to metres."""
    return np.asarray(value_mm, dtype=float) / MM_PER_M if np.ndim(value_mm) else float(value_mm) / MM_PER_M


@dataclass(frozen=True)
class SiteMM:
    """The attachment site in mm: a face (extent along frame x, y) or a rod along frame x."""

    kind: str  # "face" | "rod"
    face_size_mm: tuple[float, float] | None = None
    rod_radius_mm: float | None = None


@dataclass(frozen=True)
class PrimitiveMM:
    shape: str  # "cylinder" | "cuboid"
    width_mm: float  # cylinder diameter or cuboid side
    length_mm: float  # along +z on a face, along the rod (x) on a rod


@dataclass(frozen=True)
class HandleMM:
    r_major_mm: float
    r_minor_mm: float


@dataclass(frozen=True)
class MeshMM:
    points_mm: np.ndarray  # (n, 3) hull points placed on the site, attachment frame (n = 12 for "mesh")


@dataclass(frozen=True)
class ChainMM:
    spheres_xzr_mm: np.ndarray  # (n, 3) x, z, r per sphere, as `ChainParams.spheres_xzr_m` (placed by `learn.geometry`)


BodyMM = PrimitiveMM | HandleMM | MeshMM | ChainMM


def convex_part_m(
    kind: str, size_mm=(), xyz_mm=(0.0, 0.0, 0.0), rpy_rad=(0.0, 0.0, 0.0), vertices_mm=None
) -> ConvexPart:
    """A collision piece the CAD stage measured in mm, as the simulation takes it (`learn.geometry.ConvexPart`,
    metres): "box" (size = extents), "cylinder" (size = radius, length; axis = local z) placed by xyz/rpy,
    or "mesh" (the hull of the vertices, attachment frame)."""
    return ConvexPart(
        kind=kind,
        size_m=tuple(float(mm_to_m(v)) for v in size_mm),
        xyz_m=tuple(float(mm_to_m(v)) for v in xyz_mm),
        rpy_rad=tuple(rpy_rad),
        vertices_m=None if vertices_mm is None else mm_to_m(np.asarray(vertices_mm, dtype=float)),
    )


def site_to_mm(site: Site) -> SiteMM:
    if site.kind == "face":
        return SiteMM(kind="face", face_size_mm=tuple(float(m_to_mm(v)) for v in site.face_size_m))
    if site.kind == "rod":
        return SiteMM(kind="rod", rod_radius_mm=float(m_to_mm(site.rod_radius_m)))
    raise CadError(f"unknown site kind {site.kind!r}")


def params_to_mm(params: Params, site_kind: str) -> BodyMM:
    """The design parameters in mm; mesh designs become their hull points placed on the site."""
    if isinstance(params, NoneParams):
        raise CadError("the 'none' design space has nothing to print")
    if isinstance(params, PrimitiveParams):
        return PrimitiveMM(params.shape, m_to_mm(params.width_m), m_to_mm(params.length_m))
    if isinstance(params, HandleParams):
        return HandleMM(m_to_mm(params.r_major_m), m_to_mm(params.r_minor_m))
    if isinstance(params, HullParams):
        return MeshMM(points_mm=m_to_mm(mesh_hull_points(params, site_kind)))
    if isinstance(params, ChainParams):
        return ChainMM(spheres_xzr_mm=m_to_mm(np.asarray(params.spheres_xzr_m, dtype=float)))
    raise CadError(f"unknown parameter type {type(params).__name__}")
