"""Small manifold3d helpers shared by the builders: checked booleans and primitives in mm.

Every boolean result goes through `checked`, which raises CadError on a bad manifold status or an
empty result, so a broken solid is caught at the step that broke it. `Manifold.rotate` takes degrees.
"""

from __future__ import annotations

import numpy as np
import trimesh
from manifold3d import CrossSection, Error, Manifold, Mesh, Mesh64

from .errors import CadError

BIG_MM = 1000.0  # larger than any part: the size of half-space tools


def checked(solid: Manifold, what: str) -> Manifold:
    """`solid` if manifold3d reports no error and it is not empty; CadError naming `what` otherwise."""
    status = solid.status()
    if status != Error.NoError:
        raise CadError(f"{what}: manifold3d status {status.name}")
    if solid.is_empty():
        raise CadError(f"{what}: the result is empty")
    return solid


def union(a: Manifold, b: Manifold, what: str) -> Manifold:
    return checked(a + b, what)


def subtract(a: Manifold, b: Manifold, what: str) -> Manifold:
    return checked(a - b, what)


def shell_count(solid: Manifold) -> int:
    return len(solid.decompose())


def check_solid(solid: Manifold, what: str, genus: int | None = None) -> Manifold:
    """One shell and, when given, the expected genus (through-holes and loops of the design)."""
    checked(solid, what)
    shells = shell_count(solid)
    if shells != 1:
        raise CadError(f"{what}: {shells} separate shells, expected one connected solid")
    if genus is not None and solid.genus() != genus:
        raise CadError(f"{what}: genus {solid.genus()}, expected {genus} (a boolean fused or broke a loop)")
    return solid


def cylinder_z(radius_mm: float, z0_mm: float, z1_mm: float, segments: int) -> Manifold:
    return Manifold.cylinder(z1_mm - z0_mm, radius_mm, circular_segments=segments).translate([0, 0, z0_mm])


def cylinder_x(radius_mm: float, length_mm: float, segments: int, x_mm: float = 0.0) -> Manifold:
    """A cylinder along x centred on (x_mm, 0, 0)."""
    return (
        Manifold.cylinder(length_mm, radius_mm, circular_segments=segments, center=True)
        .rotate([0.0, 90.0, 0.0])
        .translate([x_mm, 0.0, 0.0])
    )


def cylinder_y(
    radius_mm: float, y0_mm: float, y1_mm: float, segments: int, x_mm: float, z_mm: float
) -> Manifold:
    """A cylinder along y from y0 to y1 through (x_mm, ., z_mm)."""
    base = Manifold.cylinder(y1_mm - y0_mm, radius_mm, circular_segments=segments).rotate([-90.0, 0.0, 0.0])
    return base.translate([x_mm, y0_mm, z_mm])


def box(lo_mm, hi_mm) -> Manifold:
    lo, hi = np.asarray(lo_mm, float), np.asarray(hi_mm, float)
    return Manifold.cube(list(hi - lo)).translate(list(lo))


def rounded_rect_prism(
    lo_xy_mm, hi_xy_mm, z0_mm: float, z1_mm: float, corner_mm: float, segments: int
) -> Manifold:
    lo, hi = np.asarray(lo_xy_mm, float), np.asarray(hi_xy_mm, float)
    corner = min(corner_mm, 0.49 * float(np.min(hi - lo)))
    core = CrossSection.square(list(hi - lo - 2 * corner)).translate(list(lo + corner))
    section = core.offset(corner, circular_segments=segments) if corner > 0 else core
    return section.extrude(z1_mm - z0_mm).translate([0, 0, z0_mm])


def vertices_mm(solid: Manifold) -> np.ndarray:
    return np.asarray(solid.to_mesh().vert_properties, dtype=float)[:, :3]


def to_trimesh(solid: Manifold) -> trimesh.Trimesh:
    """The solid as a trimesh, unprocessed, so the mesh checked is the mesh written."""
    mesh = solid.to_mesh()
    return trimesh.Trimesh(
        vertices=np.asarray(mesh.vert_properties, dtype=float)[:, :3],
        faces=np.asarray(mesh.tri_verts, dtype=np.int64),
        process=False,
    )


def from_trimesh(mesh: trimesh.Trimesh) -> Manifold:
    """A Manifold of a closed trimesh (float32, as an STL holds it); CadError if manifold3d cannot make one of it."""
    solid = Manifold(
        Mesh(
            vert_properties=np.asarray(mesh.vertices, dtype=np.float32),
            tri_verts=np.asarray(mesh.faces, dtype=np.uint32),
        )
    )
    return checked(solid, "mesh to manifold")


def from_vertices_faces(vertices_mm: np.ndarray, faces: np.ndarray, what: str) -> Manifold:
    """A Manifold of a closed triangle mesh built in double precision (a builder's own surface, not a
    file): rounding its vertices to float32 would put points meant to touch another part's just off it."""
    solid = Manifold(
        Mesh64(
            vert_properties=np.ascontiguousarray(vertices_mm, dtype=np.float64),
            tri_verts=np.ascontiguousarray(faces, dtype=np.uint64),
        )
    )
    return checked(solid, what)
