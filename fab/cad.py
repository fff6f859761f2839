"""CAD stage: design parameters in, one printable solid out (manifold3d, mm, attachment frame).

Pure functions assembling named parts:
  body (from the learned parameters, `fab.bodies`) + mount (flange or sleeves, `fab.mounts`) - clearance cut
  (the object at the site, offset by the clearance) - fastener holes.
The frame is the attachment frame of `learn.design.params`, in millimetres: on a face +z leaves the
face (z = 0); on a rod the rod runs along x through the origin. The assembled solid is what the
simulation sees; `pieces` are what is printed (the solid itself on a face, two halves on a rod),
each with the outward normal of the face that goes on the bed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from manifold3d import Manifold

from learn.design.geometry import ConvexPart
from learn.design.params import Params
from learn.design.spaces import DesignSpace, MountKind, space_of

from . import mounts, solids
from .bodies import Body, params_to_mm
from .errors import CadError
from .options import MountDims
from .units import SiteMM, convex_part_m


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
    space = space_of(params)
    body_mm = offset_body(params_to_mm(params, site.kind), site.kind, body_offset_mm)
    body, body_pieces = build_body(body_mm, site.kind)
    if site.kind == "face":
        return _assemble_face(space, body, body_pieces, site, dims)
    if site.kind == "rod":
        return _assemble_rod(space, body_mm, body, body_pieces, site, clearance_mm, min_wall_mm, dims)
    raise CadError(f"unknown site kind {site.kind!r}")


def offset_body(body_mm: Body, site_kind: str, offset_mm: float) -> Body:
    """The body with every free surface moved by `offset_mm` along its outward normal (mm), as each
    body defines it (`fab.bodies`); the body itself for no offset."""
    if offset_mm == 0.0:
        return body_mm
    return body_mm.offset(site_kind, offset_mm)


def build_body(body_mm: Body, site_kind: str) -> tuple[Manifold, list[ConvexPart]]:
    """The learned shape where the parameters put it, and its exact convex pieces (`Body.build`)."""
    return body_mm.build(site_kind)


def build_standing_body(mount: MountKind, body: Manifold, dims: MountDims) -> tuple[Manifold, Manifold | None]:
    """What stands on a face's flange: the body, fused with its neck (`fab.mounts.build_neck`) if its
    space's mount has one (a hull, which may touch the face at a point only); and the neck (None
    without one)."""
    if not mount.neck:
        return body, None
    neck = mounts.build_neck(body, dims)
    return solids.union(body, neck, "body + neck"), neck


def _assemble_face(
    space: DesignSpace, body: Manifold, pieces: list[ConvexPart], site: SiteMM, dims: MountDims
) -> Part:
    standing, neck = build_standing_body(space.mount, body, dims)
    if neck is not None:
        pieces = pieces + [convex_part_m("mesh", vertices_mm=solids.vertices_mm(neck))]
    mount = mounts.build_face_mount(standing, site, dims)
    cut = mounts.face_cut()
    solid = solids.union(standing, mount.pad, "body + flange")
    solid = solids.subtract(solid, cut, "clearance cut (face)")
    solid = solids.subtract(solid, mount.tool, "screw holes")
    loops = space.mount.arch_loops
    if space.mount.counts_loops:  # it may close loops through the flange, and on itself
        loops = mounts.count_flange_loops(standing, mount.pad)
    solids.check_solid(solid, f"{space.name} on a face", genus=len(mount.holes_mm) + loops)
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
        design_space=space.name,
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
    space: DesignSpace,
    body_mm: Body,
    body: Manifold,
    pieces: list[ConvexPart],
    site: SiteMM,
    clearance_mm: float,
    min_wall_mm: float,
    dims: MountDims,
) -> Part:
    sleeve_pieces: list[ConvexPart] = []
    loops = 0  # the body's own loops: a chain may close on itself (each half keeps the hole)
    body_mm.check_rod_fit(site, clearance_mm, min_wall_mm)
    if space.mount.counts_loops:
        loops = body.genus()
    sleeves = body_mm.rod_sleeves(site.rod_radius_mm + clearance_mm, dims)
    has_sleeves = sleeves is not None
    if has_sleeves:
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
        body, site, sleeves, clearance_mm, min_wall_mm, dims, need_both_sides=has_sleeves
    )
    solid = solids.union(body, sleeves, "body + sleeves") if has_sleeves else body
    solid = solids.subtract(solid, mount.channel, "clearance cut (rod channel)")
    solids.check_solid(solid, f"{space.name} on a rod", genus=(2 if has_sleeves else 1) + loops)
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
        design_space=space.name,
        site_kind="rod",
        body=body,
        mount=sleeves if sleeves is not None else body,
        cut=mount.channel,
        solid=solid,
        pieces=halves,
        collision_parts_m=tuple(pieces) + tuple(sleeve_pieces),
        mount_info=info,
    )


def _split_area_mm2(solid: Manifold) -> float:
    """Area of the split face y = 0: the glue joint of the two halves."""
    turned = solid.rotate([-90.0, 0.0, 0.0])  # y -> -z: the split plane becomes z = 0
    return float(turned.slice(0.0).area())
