"""The learned body of each design space in millimetres, and its solid (manifold3d, attachment frame).

A body (`Body`) is the design parameters converted once to mm (`params_to_mm`, with `fab.units`),
and knows how to grow by a print's over- or under-size (`offset`) and how to build its solid and its
exact convex collision pieces (`build`). `BODY_TYPES` names the body of each design space that has
one of its own; any other space (a new one) is printed as its simulated mesh (`SimMeshMM`), so a
space needs no code here to be exported. The surfaces are the simulation's
(`learn.design.geometry.build_mesh`), tessellated the same way: cylinders with `CYLINDER_SEGMENTS`, the
half-torus and the chain from `learn.design.geometry` itself.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass

import numpy as np
from manifold3d import Manifold

from learn.design.geometry import (
    CYLINDER_SEGMENTS,
    ConvexPart,
    build_mesh,
    chain_base_m,
    chain_mesh,
    chain_parts,
    chain_piece_points,
    collision_parts,
    half_torus_mesh,
    half_torus_parts,
    mesh_hull_points,
)
from learn.design.params import Params
from learn.design.spaces import space_of

from . import mounts, solids
from .errors import CadError
from .options import MountDims
from .units import SiteMM, convex_part_m, m_to_mm, mm_to_m


class Body(abc.ABC):
    """A design space's learned body in mm, attachment frame."""

    @classmethod
    @abc.abstractmethod
    def from_params(cls, params: Params, site_kind: str) -> Body:
        """The body of `params` (metres) on a site of `site_kind`, in mm."""

    @abc.abstractmethod
    def offset(self, site_kind: str, offset_mm: float) -> Body:
        """The body with every free surface moved by `offset_mm` (!= 0) along its outward normal."""

    @abc.abstractmethod
    def build(self, site_kind: str) -> tuple[Manifold, list[ConvexPart]]:
        """The solid where the parameters put it, and its exact convex pieces (metres)."""

    def rod_sleeves(self, channel_r_mm: float, dims: MountDims) -> Manifold | None:
        """Sleeves of its own around a rod (a handle's feet), or None: the body is split around it."""
        return None

    def check_rod_fit(self, site: SiteMM, clearance_mm: float, min_wall_mm: float) -> None:
        """Raise CadError if the rod's channel cannot run through the body (any body takes any rod
        unless it says otherwise)."""
        return None


@dataclass(frozen=True)
class PrimitiveMM(Body):
    shape: str  # "cylinder" | "cuboid"
    width_mm: float  # cylinder diameter or cuboid side
    length_mm: float  # along +z on a face, along the rod (x) on a rod

    @classmethod
    def from_params(cls, params, site_kind):
        return cls(params.shape, m_to_mm(params.width_m), m_to_mm(params.length_m))

    def offset(self, site_kind, offset_mm):
        # A face primitive grows from its base on the face: its length changes by one offset; a rod
        # sleeve is free at both ends.
        ends = 1.0 if site_kind == "face" else 2.0
        grown = PrimitiveMM(self.shape, self.width_mm + 2.0 * offset_mm, self.length_mm + ends * offset_mm)
        if min(grown.width_mm, grown.length_mm) <= 0.0:
            raise CadError(f"a body offset of {offset_mm} mm leaves nothing of the primitive")
        return grown

    def build(self, site_kind):
        return build_primitive(self, site_kind, CYLINDER_SEGMENTS)


@dataclass(frozen=True)
class HandleMM(Body):
    r_major_mm: float
    r_minor_mm: float

    @classmethod
    def from_params(cls, params, site_kind):
        return cls(m_to_mm(params.r_major_m), m_to_mm(params.r_minor_m))

    def offset(self, site_kind, offset_mm):
        if self.r_minor_mm + offset_mm <= 0.0:
            raise CadError(f"a body offset of {offset_mm} mm leaves nothing of the handle's tube")
        return HandleMM(self.r_major_mm, self.r_minor_mm + offset_mm)

    def build(self, site_kind):
        return build_half_torus(self)

    def rod_sleeves(self, channel_r_mm, dims):
        return mounts.build_handle_sleeves(self.r_major_mm, self.r_minor_mm, channel_r_mm, dims)


@dataclass(frozen=True)
class MeshMM(Body):
    points_mm: np.ndarray  # (n, 3) hull points placed on the site, attachment frame (n = 12 for "mesh")

    @classmethod
    def from_params(cls, params, site_kind):
        return cls(points_mm=m_to_mm(mesh_hull_points(params, site_kind)))

    def offset(self, site_kind, offset_mm):
        # Each face plane moved (a mitred offset, exact for a convex body), placed back on the face.
        points = offset_convex_points(np.asarray(self.points_mm, dtype=float), offset_mm)
        if site_kind == "face":
            points[:, 2] -= points[:, 2].min()
        return MeshMM(points_mm=points)

    def build(self, site_kind):
        return build_hull(self)


@dataclass(frozen=True)
class ChainMM(Body):
    spheres_xzr_mm: np.ndarray  # (n, 3) x, z, r per sphere, as `ChainParams.spheres_xzr_m` (placed by `learn.design.geometry`)

    @classmethod
    def from_params(cls, params, site_kind):
        return cls(spheres_xzr_mm=m_to_mm(np.asarray(params.spheres_xzr_m, dtype=float)))

    def offset(self, site_kind, offset_mm):
        # The spheres grow by the offset (exact for each link, the hull of two spheres); the chain stays
        # cut at its base plane.
        spheres = np.array(self.spheres_xzr_mm, dtype=float)
        spheres[:, 2] += offset_mm
        if spheres[:, 2].min() <= 0.0:
            raise CadError(f"a body offset of {offset_mm} mm leaves nothing of the chain's thinnest sphere")
        return ChainMM(spheres_xzr_mm=spheres)

    def build(self, site_kind):
        return build_chain(self, site_kind)

    def check_rod_fit(self, site, clearance_mm, min_wall_mm):
        """A chain beyond its bead stands on a plane above the rod (`learn.design.geometry.ROD_BASE_M`): the
        rod's channel and a wall must fit below it, or the channel would graze the links."""
        base_mm = m_to_mm(chain_base_m("rod"))
        if site.rod_radius_mm + clearance_mm + min_wall_mm > base_mm:
            raise CadError(f"a chain stands {base_mm:.1f} mm above the rod's axis: too close for a rod of radius "
                           f"{site.rod_radius_mm} mm with {clearance_mm} mm clearance and a {min_wall_mm} mm wall")


@dataclass(frozen=True)
class SimMeshMM(Body):
    """Any other space's body: its simulated mesh (`learn.design.geometry.build_mesh`) in mm, and its
    collision pieces. It takes no body offset."""

    space: str
    vertices_mm: np.ndarray  # (n, 3)
    faces: np.ndarray  # (f, 3) int
    parts_m: tuple[ConvexPart, ...]

    @classmethod
    def from_params(cls, params, site_kind):
        mesh_m = build_mesh(params, site_kind)
        return cls(params.space, m_to_mm(np.asarray(mesh_m.vertices, dtype=float)), np.asarray(mesh_m.faces),
                   tuple(collision_parts(params, site_kind)))

    def offset(self, site_kind, offset_mm):
        raise CadError(f"the {self.space} design space's body takes no body offset (asked {offset_mm} mm)")

    def build(self, site_kind):
        return solids.from_vertices_faces(self.vertices_mm, self.faces, f"{self.space} body"), list(self.parts_m)


BODY_TYPES: dict[str, type[Body]] = {
    "primitive": PrimitiveMM, "handle": HandleMM, "mesh": MeshMM, "mesh_axes": MeshMM, "chain": ChainMM,
}
"""The design spaces whose bodies `fab` builds in their own way (the others: `SimMeshMM`)."""


def params_to_mm(params: Params, site_kind: str) -> Body:
    """The design parameters in mm; mesh designs become their hull points placed on the site."""
    if not space_of(params).has_body:
        raise CadError(f"the {params.space!r} design space has nothing to print")
    return BODY_TYPES.get(params.space, SimMeshMM).from_params(params, site_kind)


def build_primitive(p: PrimitiveMM, site_kind: str, segments: int) -> tuple[Manifold, list[ConvexPart]]:
    """Face: standing on z = 0 along +z. Rod: a sleeve centred on the rod, its length along x."""
    w, length = p.width_mm, p.length_mm
    if site_kind == "face":
        if p.shape == "cylinder":
            solid = solids.cylinder_z(0.5 * w, 0.0, length, segments)
            piece = convex_part_m("cylinder", (0.5 * w, length), (0.0, 0.0, 0.5 * length))
        else:
            solid = solids.box([-0.5 * w, -0.5 * w, 0.0], [0.5 * w, 0.5 * w, length])
            piece = convex_part_m("box", (w, w, length), (0.0, 0.0, 0.5 * length))
    elif p.shape == "cylinder":
        solid = solids.cylinder_x(0.5 * w, length, segments)
        piece = convex_part_m("cylinder", (0.5 * w, length), rpy_rad=(0.0, 0.5 * np.pi, 0.0))
    else:
        solid = solids.box([-0.5 * length, -0.5 * w, -0.5 * w], [0.5 * length, 0.5 * w, 0.5 * w])
        piece = convex_part_m("box", (length, w, w))
    return solids.checked(solid, "primitive body"), [piece]


def build_half_torus(p: HandleMM) -> tuple[Manifold, list[ConvexPart]]:
    """The simulation's half-torus (arch along +z, feet at x = +-R on z = 0) as a solid in mm."""
    r_major_m, r_minor_m = mm_to_m(p.r_major_mm), mm_to_m(p.r_minor_mm)
    mesh_m = half_torus_mesh(r_major_m, r_minor_m)
    solid = solids.from_vertices_faces(m_to_mm(mesh_m.vertices), mesh_m.faces, "half-torus body")
    return solid, half_torus_parts(r_major_m, r_minor_m)  # the collision pieces, already in metres


def build_hull(p: MeshMM) -> tuple[Manifold, list[ConvexPart]]:
    solid = solids.checked(Manifold.hull_points(np.asarray(p.points_mm, dtype=float)), "mesh hull body")
    return solid, [convex_part_m("mesh", vertices_mm=solids.vertices_mm(solid))]


def build_chain(p: ChainMM, site_kind: str) -> tuple[Manifold, list[ConvexPart]]:
    """The simulation's chain (`learn.design.geometry.chain_mesh` of its links) as a solid in mm."""
    pieces_m = chain_piece_points(mm_to_m(p.spheres_xzr_mm), site_kind)
    mesh_m = chain_mesh(pieces_m)
    solid = solids.from_vertices_faces(m_to_mm(mesh_m.vertices), mesh_m.faces, "chain body")
    return solid, chain_parts(pieces_m)  # the collision pieces, already in metres


def offset_convex_points(points_mm: np.ndarray, offset_mm: float) -> np.ndarray:
    """Vertices of the hull of `points_mm` with every face plane moved outward by `offset_mm`."""
    from scipy.spatial import ConvexHull, HalfspaceIntersection, QhullError

    hull = ConvexHull(points_mm)
    planes = hull.equations.copy()  # n . x + d <= 0 inside, |n| = 1
    planes[:, 3] -= offset_mm
    try:
        return np.asarray(HalfspaceIntersection(planes, points_mm[hull.vertices].mean(axis=0)).intersections)
    except QhullError:
        raise CadError(f"a body offset of {offset_mm} mm leaves nothing of the mesh hull") from None
