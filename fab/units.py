"""The one place where metres become millimetres.

The learning side speaks metres in the attachment frame (`learn.design.params`, `learn.design.geometry`);
the CAD stage, the printability checks and every STL written for a printer speak millimetres. The
site (below) and the design parameters (`fab.bodies`, with `m_to_mm`) are converted once, at the
boundary, so that no other module multiplies by 1000. STL files carry no units: files meant for a printer are in mm, the
simulation mesh is in m and its name says so.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learn.design.geometry import ConvexPart
from learn.objects.catalogue import Site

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


def convex_part_m(
    kind: str, size_mm=(), xyz_mm=(0.0, 0.0, 0.0), rpy_rad=(0.0, 0.0, 0.0), vertices_mm=None
) -> ConvexPart:
    """A collision piece the CAD stage measured in mm, as the simulation takes it (`learn.design.geometry.ConvexPart`,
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
