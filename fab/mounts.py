"""Mounts and clearance cuts (mm, attachment frame): how a body is fixed to the real object.

Face sites (drawer front, box lid; +z out of the face, the face is z = 0):
- a flange pad, `flange_thickness_mm` thick, lying on the face under the body's footprint. Its
  bottom is the glue area; M3 countersunk clearance holes (heads from the top) go beyond the
  footprint's ends along x when the pad still fits the site, else beside each footprint island
  along y (a long handle's feet);
- the clearance cut is the object itself: the half-space z < 0. A flat face needs no fit gap (the
  pad rests on it); the clearance applies where the part wraps the object.
Rod sites (bucket bail along x through the origin):
- a sleeve around the rod at each place the body lands on it (the primitive and mesh bodies are
  centred on the rod and are their own sleeve, a chain's first sphere is a bead around it; a handle
  gets one sleeve per foot);
- the clearance cut is the rod offset by the clearance: a channel of radius rod + clearance;
- the solid is split on the plane y = 0, which contains the rod axis and the handle's arch, into two
  halves that close around a closed loop. Each half prints on its split face (no support under the
  arch, layers along the lifting load). Blind holes for filament alignment pins cross the split;
  the halves are glued (cyanoacrylate or epoxy) with the pins in place.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from manifold3d import Manifold

from learn.design import mountability

from . import solids
from .errors import MountError
from .options import MountDims
from .units import SiteMM, m_to_mm, mm_to_m

VOLUME_TOL_MM3 = 1e-3
SUBMERGE_MM = m_to_mm(mountability.SUBMERGE_M)  # parts resting on a face start this far below it


@dataclass(frozen=True)
class FaceMount:
    """The flange pad and its screw holes; `tool` is what is subtracted (holes, countersinks)."""

    pad: Manifold
    tool: Manifold
    pad_lo_mm: tuple[float, float]
    pad_hi_mm: tuple[float, float]
    holes_mm: tuple[tuple[float, float], ...]  # hole centres (x, y) on the face
    glue_area_mm2: float
    fits_site: bool


@dataclass(frozen=True)
class RodMount:
    """The rod channel (clearance cut), any sleeves, and the alignment pin holes across y = 0."""

    sleeves: Manifold | None
    channel: Manifold
    pin_holes: Manifold
    pins_mm: tuple[tuple[float, float], ...]  # pin axis positions (x, z) on the split plane
    channel_radius_mm: float


def build_neck(body: Manifold, dims: MountDims) -> Manifold:
    """A convex foot under a body that touches the face at a point: its lowest slab extruded down.

    The hull of `learn.design.mountability.neck_points_m` (the rule the design step checks the neck by): the
    body's lowest slab, shrunk a little about its centre, and that slab's projection below the face.
    """
    points_m = mountability.neck_points_m(mm_to_m(solids.vertices_mm(body)), dims.face_mount())
    return solids.checked(Manifold.hull_points(m_to_mm(points_m)), "neck hull")


def count_flange_loops(body: Manifold, pad: Manifold) -> int:
    """The loops of body + pad: the body's own, and one for each place past the first where it
    meets the pad (a meeting is convex pieces cut by the pad's box: no loop of its own unless the
    body closes on itself inside the flange, which a chain's links, 8 mm or more thick, hardly can)."""
    meetings = len((body ^ pad).decompose())
    if meetings == 0:
        raise MountError("the body does not meet the flange")
    return body.genus() + meetings - 1


def footprint_islands(body: Manifold, dims: MountDims) -> list[tuple[np.ndarray, np.ndarray]]:
    """(lo, hi) xy bounds of each island of the body where it meets the flange."""
    section = body.slice(0.5 * dims.flange_thickness_mm)
    islands = [np.asarray(s.bounds(), dtype=float) for s in section.decompose()]
    if not islands:
        raise MountError("the body does not reach the face: no footprint for the flange")
    return [(b[:2], b[2:]) for b in islands]


def layout_face_mount(body: Manifold, site: SiteMM, dims: MountDims) -> mountability.FlangeLayout:
    """Where the flange and its holes go under `body` (metres): `learn.design.mountability.layout_flange`,
    the rule the design step applies, on the footprint and shadow measured on the solid."""
    bb = body.bounding_box()
    footprint = mountability.Footprint(
        islands_m=tuple((mm_to_m(lo), mm_to_m(hi)) for lo, hi in footprint_islands(body, dims)),
        shadow_lo_m=mm_to_m(np.asarray(bb[:2])),
        shadow_hi_m=mm_to_m(np.asarray(bb[3:5])),
    )
    return mountability.layout_flange(footprint, mm_to_m(np.asarray(site.face_size_mm)), dims.face_mount())


def build_face_mount(body: Manifold, site: SiteMM, dims: MountDims) -> FaceMount:
    """The flange under `body` and its countersunk holes, where `layout_face_mount` puts them.

    Holes go outside the body's shadow on the face (the bounding box of its projection), so a screw
    and a screwdriver reach them from above; the pad runs from the footprint out to the holes. Two
    holes beyond the shadow's ends along x if the pad then fits the site, else two beside each
    footprint island along y (a long handle's feet).
    """
    layout = layout_face_mount(body, site, dims)
    pad_lo, pad_hi = m_to_mm(layout.pad_lo_m), m_to_mm(layout.pad_hi_m)
    holes = [tuple(m_to_mm(np.asarray(hole))) for hole in layout.holes_m]
    bb = body.bounding_box()
    sink_r = 0.5 * dims.countersink_mm
    t = dims.flange_thickness_mm
    pad = solids.rounded_rect_prism(
        pad_lo, pad_hi, -SUBMERGE_MM, t, dims.flange_corner_radius_mm, dims.circular_segments
    )
    tool, access = None, None
    for x, y in holes:
        hole = _countersunk_hole(dims).translate([x, y, 0.0])
        column = solids.cylinder_z(sink_r, t, bb[5] + 1.0, 32).translate([x, y, 0.0])
        tool = hole if tool is None else tool + hole
        access = column if access is None else access + column
    if not (tool ^ body).is_empty() or not (access ^ body).is_empty():
        raise MountError("no screwdriver access: the body overhangs the flange's screw holes")
    glue = float(solids.checked(pad - tool, "flange with holes").slice(0.0).area())  # at the face plane
    return FaceMount(
        pad=pad,
        tool=tool,
        pad_lo_mm=tuple(pad_lo),
        pad_hi_mm=tuple(pad_hi),
        holes_mm=tuple((float(x), float(y)) for x, y in holes),
        glue_area_mm2=glue,
        fits_site=layout.fits_site,
    )


def face_cut() -> Manifold:
    """The object at a face site: everything below the face plane z = 0."""
    big = solids.BIG_MM
    return solids.box([-big, -big, -big], [big, big, 0.0])


def _countersunk_hole(dims: MountDims) -> Manifold:
    """An M3 clearance hole through the flange with a 90 degree countersink at its top (z = t)."""
    t, seg = dims.flange_thickness_mm, 32
    r_hole, r_sink = 0.5 * dims.screw_hole_mm, 0.5 * dims.countersink_mm
    depth = r_sink - r_hole  # 90 degree cone
    shaft = solids.cylinder_z(r_hole, -SUBMERGE_MM - 1.0, t + 1.0, seg)
    # The cone continues a little above the flange so no face of the tool is coplanar with its top,
    # staying `hole_gap_mm - above` clear of the body.
    above = 0.5 * dims.hole_gap_mm
    cone = Manifold.cylinder(depth + above, r_hole, r_sink + above, circular_segments=seg).translate(
        [0, 0, t - depth]
    )
    return shaft + cone


def build_handle_sleeves(
    r_major_mm: float, r_minor_mm: float, channel_r_mm: float, dims: MountDims
) -> Manifold:
    """One sleeve along the rod under each foot of a handle (feet at x = +-r_major)."""
    radius = max(r_minor_mm, channel_r_mm + dims.sleeve_wall_mm)
    length = 2.0 * r_minor_mm + 2.0 * dims.sleeve_overhang_mm
    seg = dims.circular_segments
    return solids.cylinder_x(radius, length, seg, -r_major_mm) + solids.cylinder_x(
        radius, length, seg, r_major_mm
    )


def build_channel(solid: Manifold, channel_r_mm: float) -> Manifold:
    """The rod offset by the clearance, longer than the part so its ends are not coplanar."""
    bb = solid.bounding_box()
    length = 2.0 * max(abs(bb[0]), abs(bb[3])) + 20.0
    return solids.cylinder_x(channel_r_mm, length, 48)


def place_pins(
    solid: Manifold,
    channel_r_mm: float,
    min_wall_mm: float,
    clearance_mm: float,
    dims: MountDims,
    need_both_sides: bool,
) -> tuple[Manifold, tuple[tuple[float, float], ...]]:
    """Blind pin holes across y = 0, where a pin and its walls fit wholly inside `solid`.

    Candidates lie above and below the channel along the whole part; the kept ones are spread out by
    farthest-point selection. Raises MountError if fewer than two fit (or, for a handle, if one side
    of the rod gets none).
    """
    r_hole = 0.5 * dims.pin_diameter_mm + clearance_mm
    z_pin = channel_r_mm + dims.pin_wall_mm + r_hole
    r_env, y_env = r_hole + min_wall_mm, dims.pin_depth_mm + min_wall_mm
    bb = solid.bounding_box()
    valid = []
    for x in np.arange(bb[0] + r_env, bb[3] - r_env + 1e-9, max(1.0, (bb[3] - bb[0]) / 40.0)):
        for z in (z_pin, -z_pin):
            envelope = solids.cylinder_y(r_env, -y_env, y_env, 16, float(x), z)
            if (envelope - solid).volume() < VOLUME_TOL_MM3:
                valid.append((float(x), z))
    chosen = _spread(valid, dims.max_pins, 3.0 * r_env)
    if len(chosen) < 2 or (
        need_both_sides and not (any(x < 0 for x, _ in chosen) and any(x > 0 for x, _ in chosen))
    ):
        raise MountError(
            f"the sleeve has room for only {len(chosen)} alignment pin(s); two are needed "
            f"(each needs {2 * r_env:.1f} mm around a {2 * r_hole:.2f} mm hole)"
        )
    holes = None
    for x, z in chosen:
        hole = solids.cylinder_y(r_hole, -dims.pin_depth_mm, dims.pin_depth_mm, 24, x, z)
        holes = hole if holes is None else holes + hole
    return holes, tuple(chosen)


def _spread(points: list[tuple[float, float]], n: int, min_spacing: float) -> list[tuple[float, float]]:
    """Farthest-point selection starting from the smallest x."""
    if not points:
        return []
    pts = np.asarray(points)
    chosen = [int(np.argmin(pts[:, 0]))]
    while len(chosen) < n:
        dist = np.min(np.linalg.norm(pts[:, None, :] - pts[chosen][None, :, :], axis=2), axis=1)
        best = int(np.argmax(dist))
        if dist[best] < min_spacing:
            break
        chosen.append(best)
    return sorted((float(pts[i, 0]), float(pts[i, 1])) for i in chosen)


def build_rod_mount(
    solid: Manifold,
    site: SiteMM,
    sleeves: Manifold | None,
    clearance_mm: float,
    min_wall_mm: float,
    dims: MountDims,
    need_both_sides: bool,
) -> RodMount:
    channel_r = site.rod_radius_mm + clearance_mm
    whole = solid if sleeves is None else solid + sleeves
    channel = build_channel(whole, channel_r)
    pin_holes, pins = place_pins(whole - channel, channel_r, min_wall_mm, clearance_mm, dims, need_both_sides)
    return RodMount(
        sleeves=sleeves, channel=channel, pin_holes=pin_holes, pins_mm=pins, channel_radius_mm=channel_r
    )
