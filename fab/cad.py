"""CAD stage: design parameters in, one printable solid out (manifold3d, mm, attachment frame).

Pure functions, one builder per design space, each assembled from named parts:
  body (from the learned parameters) + mount (flange or sleeves, `fab.mounts`) - clearance cut
  (the object at the site, offset by the clearance) - fastener holes.
The frame is the attachment frame of `learn.design_params`, in millimetres: on a face +z leaves the
face (z = 0); on a rod the rod runs along x through the origin. The assembled solid is what the
simulation sees; `pieces` are what is printed (the solid itself on a face, two halves on a rod),
each with the outward normal of the face that goes on the bed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from manifold3d import Manifold

from learn.design_params import Params
from learn.geometry import (
    CYLINDER_SEGMENTS,
    ConvexPart,
    chain_base_m,
    chain_mesh,
    chain_parts,
    chain_piece_points,
    half_torus_mesh,
    half_torus_parts,
)

from . import mounts, solids
from .errors import CadError
from .options import MountDims
from .units import (
    BodyMM,
    ChainMM,
    HandleMM,
    MeshMM,
    PrimitiveMM,
    SiteMM,
    convex_part_m,
    m_to_mm,
    mm_to_m,
    params_to_mm,
)


@dataclass(frozen=True)
class Piece:
    """One printed piece: its solid (attachment frame, mm) and the outward normal of its bed face."""

    name: str
    solid: Manifold
    bed_normal: tuple[float, float, float]


@dataclass(frozen=True)
class Part:
    """The built adaptation and the named parts it was assembled from (mm, attachment frame), and its
    exact convex collision pieces, converted once to metres for the simulation (`fab.units.convex_part_m`)."""

    design_space: str
    site_kind: str
    body: Manifold
    mount: Manifold
    cut: Manifold
    solid: Manifold
    pieces: tuple[Piece, ...]
    collision_parts_m: tuple[ConvexPart, ...]
    mount_info: dict = field(default_factory=dict)


def build_part(
    params: Params,
    site: SiteMM,
    clearance_mm: float,
    min_wall_mm: float,
    dims: MountDims | None = None,
    body_offset_mm: float = 0.0,
) -> Part:
    """The adaptation for `params` at `site`; CadError / MountError when it cannot be built.

    `body_offset_mm` moves every surface of the learned body outward (> 0) or inward (< 0), as an
    FDM print comes out slightly over or under size; the mount keeps its dimensions.
    """
    dims = MountDims() if dims is None else dims
    body_mm = offset_body(params_to_mm(params, site.kind), site.kind, body_offset_mm)
    body, body_pieces = build_body(body_mm, site.kind)
    if site.kind == "face":
        return _assemble_face(params.space, body_mm, body, body_pieces, site, dims)
    if site.kind == "rod":
        return _assemble_rod(params.space, body_mm, body, body_pieces, site, clearance_mm, min_wall_mm, dims)
    raise CadError(f"unknown site kind {site.kind!r}")


def offset_body(body_mm: BodyMM, site_kind: str, offset_mm: float) -> BodyMM:
    """The body with every free surface moved by `offset_mm` along its outward normal (mm).

    A face primitive grows from its base on the face, so its length changes by one offset; a rod
    sleeve is free at both ends. A mesh hull has each face plane moved (a mitred offset, exact for
    a convex body) and is placed back on the face. A chain's spheres grow by the offset (exact for
    each link, the hull of two spheres); it stays cut at its base plane.
    """
    if offset_mm == 0.0:
        return body_mm
    if isinstance(body_mm, PrimitiveMM):
        ends = 1.0 if site_kind == "face" else 2.0
        grown = PrimitiveMM(body_mm.shape, body_mm.width_mm + 2.0 * offset_mm, body_mm.length_mm + ends * offset_mm)
        if min(grown.width_mm, grown.length_mm) <= 0.0:
            raise CadError(f"a body offset of {offset_mm} mm leaves nothing of the primitive")
        return grown
    if isinstance(body_mm, HandleMM):
        if body_mm.r_minor_mm + offset_mm <= 0.0:
            raise CadError(f"a body offset of {offset_mm} mm leaves nothing of the handle's tube")
        return HandleMM(body_mm.r_major_mm, body_mm.r_minor_mm + offset_mm)
    if isinstance(body_mm, MeshMM):
        points = offset_convex_points(np.asarray(body_mm.points_mm, dtype=float), offset_mm)
        if site_kind == "face":
            points[:, 2] -= points[:, 2].min()
        return MeshMM(points_mm=points)
    if isinstance(body_mm, ChainMM):
        spheres = np.array(body_mm.spheres_xzr_mm, dtype=float)
        spheres[:, 2] += offset_mm
        if spheres[:, 2].min() <= 0.0:
            raise CadError(f"a body offset of {offset_mm} mm leaves nothing of the chain's thinnest sphere")
        return ChainMM(spheres_xzr_mm=spheres)
    raise CadError(f"unknown body {type(body_mm).__name__}")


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


def build_body(body_mm: BodyMM, site_kind: str) -> tuple[Manifold, list[ConvexPart]]:
    """The learned shape where the parameters put it, and its exact convex pieces.

    The surface is the simulation's (`learn.geometry.build_mesh`), tessellated the same way: cylinders
    with `CYLINDER_SEGMENTS`, the half-torus from `half_torus_mesh` itself.
    """
    if isinstance(body_mm, PrimitiveMM):
        return build_primitive(body_mm, site_kind, CYLINDER_SEGMENTS)
    if isinstance(body_mm, HandleMM):
        return build_half_torus(body_mm)
    if isinstance(body_mm, MeshMM):
        return build_hull(body_mm)
    if isinstance(body_mm, ChainMM):
        return build_chain(body_mm, site_kind)
    raise CadError(f"unknown body {type(body_mm).__name__}")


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
    """The simulation's chain (`learn.geometry.chain_mesh` of its links) as a solid in mm."""
    pieces_m = chain_piece_points(mm_to_m(p.spheres_xzr_mm), site_kind)
    mesh_m = chain_mesh(pieces_m)
    solid = solids.from_vertices_faces(m_to_mm(mesh_m.vertices), mesh_m.faces, "chain body")
    return solid, chain_parts(pieces_m)  # the collision pieces, already in metres


def build_standing_body(body_mm: BodyMM, body: Manifold, dims: MountDims) -> tuple[Manifold, Manifold | None]:
    """What stands on a face's flange: the body, fused with its neck (`fab.mounts.build_neck`) if it
    is a hull, which may touch the face at a point only; and the neck (None without one)."""
    if not isinstance(body_mm, MeshMM):
        return body, None
    neck = mounts.build_neck(body, dims)
    return solids.union(body, neck, "body + neck"), neck


def _assemble_face(
    space: str, body_mm: BodyMM, body: Manifold, pieces: list[ConvexPart], site: SiteMM, dims: MountDims
) -> Part:
    standing, neck = build_standing_body(body_mm, body, dims)
    if neck is not None:
        pieces = pieces + [convex_part_m("mesh", vertices_mm=solids.vertices_mm(neck))]
    mount = mounts.build_face_mount(standing, site, dims)
    cut = mounts.face_cut()
    solid = solids.union(standing, mount.pad, "body + flange")
    solid = solids.subtract(solid, cut, "clearance cut (face)")
    solid = solids.subtract(solid, mount.tool, "screw holes")
    loops = 1 if isinstance(body_mm, HandleMM) else 0
    if isinstance(body_mm, ChainMM):  # it may close loops through the flange, and on itself
        loops = mounts.count_flange_loops(standing, mount.pad)
    solids.check_solid(solid, f"{space} on a face", genus=len(mount.holes_mm) + loops)
    lo, hi, t = np.asarray(mount.pad_lo_mm), np.asarray(mount.pad_hi_mm), dims.flange_thickness_mm
    flange_piece = convex_part_m("box", tuple(hi - lo) + (t,), tuple(0.5 * (lo + hi)) + (0.5 * t,))
    info = {
        "kind": "flange",
        "flange_mm": [float(v) for v in hi - lo] + [t],
        "flange_lo_mm": [float(v) for v in lo],
        "flange_hi_mm": [float(v) for v in hi],
        "screw_holes_mm": [list(h) for h in mount.holes_mm],
        "screw": "M3 countersunk",
        "glue_area_mm2": mount.glue_area_mm2,
        "fits_site": mount.fits_site,
        "site_face_size_mm": list(site.face_size_mm),
    }
    return Part(
        design_space=space,
        site_kind="face",
        body=body,
        mount=mount.pad,
        cut=cut,
        solid=solid,
        pieces=(Piece("part", solid, (0.0, 0.0, -1.0)),),
        collision_parts_m=tuple(pieces) + (flange_piece,),
        mount_info=info,
    )


def _assemble_rod(
    space: str,
    body_mm: BodyMM,
    body: Manifold,
    pieces: list[ConvexPart],
    site: SiteMM,
    clearance_mm: float,
    min_wall_mm: float,
    dims: MountDims,
) -> Part:
    sleeves = None
    sleeve_pieces: list[ConvexPart] = []
    is_handle = isinstance(body_mm, HandleMM)
    loops = 0  # the body's own loops: a chain may close on itself (each half keeps the hole)
    if isinstance(body_mm, ChainMM):
        _check_chain_clears_rod(site, clearance_mm, min_wall_mm)
        loops = body.genus()
    if is_handle:
        channel_r = site.rod_radius_mm + clearance_mm
        sleeves = mounts.build_handle_sleeves(body_mm.r_major_mm, body_mm.r_minor_mm, channel_r, dims)
        for sleeve in sleeves.decompose():
            b = sleeve.bounding_box()
            sleeve_pieces.append(
                convex_part_m(
                    "cylinder",
                    (0.5 * (b[5] - b[2]), b[3] - b[0]),
                    (0.5 * (b[0] + b[3]), 0.0, 0.0),
                    (0.0, 0.5 * np.pi, 0.0),
                )
            )
    mount = mounts.build_rod_mount(
        body, site, sleeves, clearance_mm, min_wall_mm, dims, need_both_sides=is_handle
    )
    solid = body if sleeves is None else solids.union(body, sleeves, "body + sleeves")
    solid = solids.subtract(solid, mount.channel, "clearance cut (rod channel)")
    solids.check_solid(solid, f"{space} on a rod", genus=(2 if is_handle else 1) + loops)
    # The pin holes are closed voids in the assembled part (the pins fill them): cut them per half.
    upper, lower = solid.split_by_plane([0.0, 1.0, 0.0], 0.0)
    upper = solids.subtract(upper, mount.pin_holes, "pin holes, half y > 0")
    lower = solids.subtract(lower, mount.pin_holes, "pin holes, half y < 0")
    halves = (
        Piece("half_pos_y", solids.check_solid(upper, "half y > 0", genus=loops), (0.0, -1.0, 0.0)),
        Piece("half_neg_y", solids.check_solid(lower, "half y < 0", genus=loops), (0.0, 1.0, 0.0)),
    )
    r_pin_hole = 0.5 * dims.pin_diameter_mm + clearance_mm
    info = {
        "kind": "split sleeve",
        "split_plane": "y = 0 (contains the rod axis)",
        "channel_diameter_mm": 2.0 * mount.channel_radius_mm,
        "pins_xz_mm": [list(p) for p in mount.pins_mm],
        "pin_hole_diameter_mm": 2.0 * r_pin_hole,
        "pin": f"{dims.pin_diameter_mm} mm filament, {2 * dims.pin_depth_mm - 0.5:.1f} mm long",
        "glue_area_mm2": _split_area_mm2(solid),
    }
    return Part(
        design_space=space,
        site_kind="rod",
        body=body,
        mount=sleeves if sleeves is not None else body,
        cut=mount.channel,
        solid=solid,
        pieces=halves,
        collision_parts_m=tuple(pieces) + tuple(sleeve_pieces),
        mount_info=info,
    )


def _check_chain_clears_rod(site: SiteMM, clearance_mm: float, min_wall_mm: float) -> None:
    """A chain beyond its bead stands on a plane above the rod (`learn.geometry.ROD_BASE_M`): the
    rod's channel and a wall must fit below it, or the channel would graze the links."""
    base_mm = m_to_mm(chain_base_m("rod"))
    if site.rod_radius_mm + clearance_mm + min_wall_mm > base_mm:
        raise CadError(f"a chain stands {base_mm:.1f} mm above the rod's axis: too close for a rod of radius "
                       f"{site.rod_radius_mm} mm with {clearance_mm} mm clearance and a {min_wall_mm} mm wall")


def _split_area_mm2(solid: Manifold) -> float:
    """Area of the split face y = 0: the glue joint of the two halves."""
    turned = solid.rotate([-90.0, 0.0, 0.0])  # y -> -z: the split plane becomes z = 0
    return float(turned.slice(0.0).area())
