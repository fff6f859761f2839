"""Printability checks on a triangle mesh in the print frame (mm, +z up, bed at z = 0).

Each check returns a `Check` with the measured value, the limit, pass/fail and where it fails.
Severity "error" blocks an export; "warning" (overhangs, bridges) means the slicer has to add support.
The bar for validity is trimesh's `is_volume` split into its parts (watertight, manifold edges,
consistent winding, positive volume) plus one shell. Wall thickness is measured by casting a ray
inward from every face; feature size on per-layer cross-sections (manifold3d), ignoring the last
`TOP_EXEMPT_MM` under each top, where every rounded or pointed top tapers to nothing.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import trimesh
from manifold3d import Manifold

from learn.design.mountability import MIN_WEDGE_DEG

from . import orient
from .errors import CadError
from .options import FabOptions
from .solids import from_trimesh

MAX_OVERHANG_DEG = 45.0
MAX_BRIDGE_MM = 5.0
OVERHANG_TOL_MM2 = 1.0  # below this, the slicer needs no support
BRIDGE_NORMAL_COS = np.cos(np.radians(10.0))
THIN_AREA_TOL_MM2 = 1.0  # thin spots smaller than this are tessellation noise
RAY_OFFSET_MM = 1e-3
WALL_OPPOSITION_DEG = MIN_WEDGE_DEG  # the design step refuses sharper wedges (learn.design.mountability)
TOP_EXEMPT_MM = 1.0
MIN_LAYERS = 40
BBOX_TOL_MM = 1e-6


@dataclass(frozen=True)
class Check:
    name: str
    value: float | None
    limit: float | None
    unit: str
    comparison: str  # how value is compared to limit: ">=", "<=", "=="
    passed: bool
    severity: str = "error"  # "error" blocks the export, "warning" does not
    where: str = ""

    def to_json(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class PrintReport:
    """Every check of one printed piece, in its print orientation."""

    piece: str
    checks: tuple[Check, ...]
    size_mm: tuple[float, float, float]

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.checks if c.severity == "error")

    @property
    def needs_support(self) -> bool:
        return any(not c.passed for c in self.checks if c.name in ("overhang", "bridges"))

    def failures(self) -> list[Check]:
        return [c for c in self.checks if not c.passed and c.severity == "error"]

    def to_json(self) -> dict:
        return {
            "piece": self.piece,
            "passed": self.passed,
            "needs_support": self.needs_support,
            "size_mm": list(self.size_mm),
            "checks": [c.to_json() for c in self.checks],
        }


def _at(points: np.ndarray) -> str:
    p = np.asarray(points, float).reshape(-1, 3)
    return "at " + ", ".join(f"({x:.1f}, {y:.1f}, {z:.1f}) mm" for x, y, z in p[:3])


def check_validity(mesh: trimesh.Trimesh) -> list[Check]:
    """Watertight, manifold edges, consistent winding, positive volume, one shell."""
    edges, counts = np.unique(mesh.edges_sorted, axis=0, return_counts=True)
    bad = edges[counts != 2]
    where_edges = _at(mesh.vertices[bad[:, 0]]) if len(bad) else ""
    open_edges = int(np.sum(counts == 1))
    watertight = bool(mesh.is_watertight)
    winding = bool(mesh.is_winding_consistent)
    volume = float(mesh.volume) if watertight and winding else None
    shells = len(
        trimesh.graph.connected_components(mesh.face_adjacency, nodes=np.arange(len(mesh.faces)), min_len=1)
    )
    return [
        Check(
            "watertight",
            open_edges,
            0,
            "open edges",
            "==",
            watertight and open_edges == 0,
            where=where_edges if open_edges else "",
        ),
        Check(
            "manifold",
            int(len(bad)),
            0,
            "edges not shared by exactly two faces",
            "==",
            len(bad) == 0,
            where=where_edges,
        ),
        Check("winding", int(winding), 1, "consistent (1) / not (0)", "==", winding),
        Check("volume", volume, 0.0, "mm^3", ">", volume is not None and volume > 0),
        Check("one_shell", shells, 1, "shells", "==", shells == 1),
    ]


def measure_wall_mm(mesh: trimesh.Trimesh) -> np.ndarray:
    """(n_faces,) wall thickness at each face: the distance along its inward normal to the opposite side.

    Only hits on a roughly opposite face (normals within `WALL_OPPOSITION_DEG` of antiparallel)
    count: a ray that meets a face leaning in at a steep angle is inside a tapering edge (a wedge
    where a hull meets the bed), which prints as a normal edge, not as a thin wall.
    """
    normals = np.asarray(mesh.face_normals)
    origins = np.asarray(mesh.triangles_center) - RAY_OFFSET_MM * normals
    tri, ray, loc = mesh.ray.intersects_id(origins, -normals, multiple_hits=False, return_locations=True)
    opposite = np.einsum("ij,ij->i", normals[ray], normals[tri]) < -np.cos(np.radians(WALL_OPPOSITION_DEG))
    thickness = np.full(len(mesh.faces), np.inf)
    thickness[ray[opposite]] = np.linalg.norm(loc[opposite] - origins[ray[opposite]], axis=1) + RAY_OFFSET_MM
    return thickness


def check_min_wall(mesh: trimesh.Trimesh, min_wall_mm: float) -> Check:
    thickness = measure_wall_mm(mesh)
    thin = thickness < min_wall_mm
    thin_area = float(mesh.area_faces[thin].sum())
    finite = thickness[np.isfinite(thickness)]
    # The value is the thinnest wall over more than the noise area, so one sliver does not decide it.
    order = np.argsort(thickness)
    cum = np.cumsum(mesh.area_faces[order])
    robust = float(thickness[order[min(np.searchsorted(cum, THIN_AREA_TOL_MM2), len(order) - 1)]])
    value = round(robust, 4) if finite.size and np.isfinite(robust) else None
    where = (
        f"{thin_area:.1f} mm^2 thinner, {_at(mesh.triangles_center[thin][:3])}"
        if thin_area > THIN_AREA_TOL_MM2
        else ""
    )
    return Check("min_wall", value, min_wall_mm, "mm", ">=", thin_area <= THIN_AREA_TOL_MM2, where=where)


def check_overhang(
    mesh: trimesh.Trimesh, max_overhang_deg: float = MAX_OVERHANG_DEG, max_bridge_mm: float = MAX_BRIDGE_MM
) -> Check:
    """Area steeper than `max_overhang_deg` from vertical in regions too wide to bridge.

    An overhanging region whose narrower xy extent is at most `max_bridge_mm` (the roof of a rod
    channel or of a pin hole) is bridged by the printer and needs no support.
    """
    mask = orient.overhang_faces(mesh, np.array([0.0, 0.0, -1.0]), max_overhang_deg)
    wide = np.zeros(len(mesh.faces), dtype=bool)
    for group in _face_groups(mesh, mask):
        if _narrow_extent_mm(mesh, group) > max_bridge_mm:
            wide[group] = True
    area = float(mesh.area_faces[wide].sum())
    where = ""
    if wide.any():
        z = mesh.triangles_center[wide][:, 2]
        where = (
            f"needs support: {wide.sum()} faces steeper than {max_overhang_deg:.0f} deg, "
            f"z {z.min():.1f}-{z.max():.1f} mm"
        )
    return Check(
        "overhang",
        round(area, 2),
        OVERHANG_TOL_MM2,
        f"mm^2 steeper than {max_overhang_deg:.0f} deg from vertical",
        "<=",
        area <= OVERHANG_TOL_MM2,
        severity="warning",
        where=where,
    )


def _face_groups(mesh: trimesh.Trimesh, mask: np.ndarray) -> list[np.ndarray]:
    """Edge-connected groups of the faces in `mask`."""
    if not mask.any():
        return []
    adjacency = mesh.face_adjacency[np.all(mask[mesh.face_adjacency], axis=1)]
    return [
        np.asarray(g)
        for g in trimesh.graph.connected_components(adjacency, nodes=np.flatnonzero(mask), min_len=1)
    ]


def _narrow_extent_mm(mesh: trimesh.Trimesh, faces: np.ndarray) -> float:
    pts = mesh.vertices[mesh.faces[faces].reshape(-1)][:, :2]
    return float((pts.max(axis=0) - pts.min(axis=0)).min())


def check_bridges(mesh: trimesh.Trimesh, max_bridge_mm: float = MAX_BRIDGE_MM) -> Check:
    """The widest flat downward-facing region above the bed (its shorter xy extent)."""
    down = np.array([0.0, 0.0, -1.0])
    flat = (mesh.face_normals @ down > BRIDGE_NORMAL_COS) & ~orient.bed_faces(mesh, down)
    span, where = 0.0, ""
    for group in _face_groups(mesh, flat):
        extent = _narrow_extent_mm(mesh, group)
        if extent > span:
            span, where = (
                extent,
                f"bridge of {extent:.1f} mm {_at(mesh.triangles_center[group].mean(axis=0))}",
            )
    return Check(
        "bridges",
        round(span, 3),
        max_bridge_mm,
        "mm span",
        "<=",
        span <= max_bridge_mm,
        severity="warning",
        where=where if span > max_bridge_mm else "",
    )


def check_build_volume(mesh: trimesh.Trimesh, build_volume_mm) -> Check:
    size = mesh.bounds[1] - mesh.bounds[0]
    limit = np.asarray(build_volume_mm, float)
    ok = bool(np.all(size <= limit + BBOX_TOL_MM))
    where = "" if ok else "exceeds along " + ", ".join("xyz"[i] for i in np.flatnonzero(size > limit))
    return Check(
        "build_volume",
        [round(float(s), 2) for s in size],
        [float(v) for v in limit],
        "mm",
        "<=",
        ok,
        where=where,
    )


def check_min_feature(mesh: trimesh.Trimesh, min_feature_mm: float) -> Check:
    """Smallest island in any layer, by erosion of the cross-section; tops are exempt."""
    try:
        solid = from_trimesh(mesh)
    except CadError as exc:
        return Check("min_feature", None, min_feature_mm, "mm", ">=", False, where=f"not measured: {exc}")
    smallest, where = _smallest_island_mm(solid, min_feature_mm)
    return Check(
        "min_feature",
        round(smallest, 3),
        min_feature_mm,
        "mm (measured up to 4 x limit)",
        ">=",
        smallest >= min_feature_mm,
        where=where if smallest < min_feature_mm else "",
    )


def _smallest_island_mm(solid: Manifold, limit_mm: float) -> tuple[float, str]:
    z_lo, z_hi = solid.bounding_box()[2], solid.bounding_box()[5]
    step = max(0.5, (z_hi - z_lo) / MIN_LAYERS)
    cap = 4.0 * limit_mm  # islands wider than this are simply "large enough"
    smallest, where = cap, ""
    for z in np.arange(z_lo + 0.5 * step, z_hi, step):
        upper = solid.slice(min(z + TOP_EXEMPT_MM, z_hi))
        for island in solid.slice(float(z)).decompose():
            if not island.offset(-0.5 * cap).is_empty() or (island ^ upper).area() <= 0.0:
                continue
            width = _inscribed_diameter(island, cap)
            if width < smallest:
                b = island.bounds()
                smallest, where = (
                    width,
                    f"z = {z:.1f} mm, around ({0.5 * (b[0] + b[2]):.1f}, {0.5 * (b[1] + b[3]):.1f}) mm",
                )
    return smallest, where


def _inscribed_diameter(section, cap_mm: float, steps: int = 8) -> float:
    lo, hi = 0.0, cap_mm
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if not section.offset(-0.5 * mid).is_empty() else (lo, mid)
    return lo


def check_piece(
    name: str, mesh: trimesh.Trimesh, options: FabOptions, extra: tuple[Check, ...] = ()
) -> PrintReport:
    """All checks of one piece already in its print orientation."""
    checks = check_validity(mesh)
    valid = all(c.passed for c in checks)
    if valid:
        checks += [check_min_wall(mesh, options.min_wall_mm), check_min_feature(mesh, options.min_feature_mm)]
    else:
        checks += [
            Check(
                "min_wall",
                None,
                options.min_wall_mm,
                "mm",
                ">=",
                False,
                where="not measured: not a valid volume",
            ),
            Check(
                "min_feature",
                None,
                options.min_feature_mm,
                "mm",
                ">=",
                False,
                where="not measured: not a valid volume",
            ),
        ]
    checks += [
        check_overhang(mesh),
        check_bridges(mesh),
        check_build_volume(mesh, options.printer.build_volume_mm),
    ]
    size = mesh.bounds[1] - mesh.bounds[0]
    return PrintReport(
        piece=name, checks=tuple(checks) + tuple(extra), size_mm=tuple(round(float(s), 3) for s in size)
    )
