"""Whether a design can be mounted on its site and printed, from its parameters alone (no CAD).

The design step (`learn.sim.envs`) refuses a design that `fab export` would refuse for its mount or its
walls, so that training sees the refusal as an invalid design instead of learning a part that cannot
be fixed to the object. Two kinds of rule, both the fabrication stage's own:

- the flange on a face (`layout_flange`): the one definition of the pad and its screw holes;
  `fab.mounts` builds the pad it returns from the footprint it measures on the solid, and
  `face_footprint` computes that same footprint from the parameters (sections of convex hulls). The
  neck under a hull (`neck_points_m`) is defined here too, for the same reason;
- walls: a solid wedge sharper than MIN_WEDGE_DEG is thinner than a wall near its edge
  (`fab.printability` counts two faces within MIN_WEDGE_DEG of opposite as the two sides of a wall).
  Hull designs can make three such wedges: a knife edge of the hull, a fin of the neck's upright walls
  standing clear of the body above the flange, and, on a rod, a hull face that meets the plane the
  part is split on at a shallow angle (or runs nearer to it than a wall).

The wall rules refuse every wedge that sharp; `fab.printability` samples a wall's thickness at face
centres and misses some, so the design step refuses a few designs that `fab export` would pass; no
design it accepted has failed an export check (tests/test_mountability.py, benchmarks/mountability.py).
The flange is refused rather than constructed away: whether a hull's footprint fits the face depends
on all its vertices, and a mesh scale range cut so that the worst hull fits the box lid would end at
about 28 mm of 15-60 mm for every hull (random hulls start not to fit at 37-40 mm).

Primitive and handle designs pass every rule by construction of their ranges (the largest fits the
smallest face, the box lid); the rules are evaluated for them all the same.

Metres, attachment frame (`learn.design.params`): on a face +z leaves the face (z = 0); on a rod the
rod runs along x through the origin and the printed part is split on the plane y = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull

from learn.design.params import DesignError, Params
from learn.objects.catalogue import Site

MIN_WEDGE_DEG = 30.0
"""The sharpest solid wedge that prints as an edge rather than as a wall thinner than two lines."""
NECK_SHRINK = 0.97
"""The neck is taken from the body shrunk by this about its centre, so that its faces cross the
body's surface instead of lying on it (coplanar faces would leave pinched vertices)."""
SUBMERGE_M = 0.001
"""Parts resting on a face start this far below it; the face cut trims them."""
MIN_WALL_M = 0.0008
"""Two perimeters of the 0.4 mm nozzle of the project's printer profiles (`fab.options.FabOptions`)."""
FIT_TOL_M = 1e-12


class MountabilityError(DesignError):
    """A design that the fabrication stage could not mount on its site or print."""


@dataclass(frozen=True)
class FaceMountDims:
    """The flange on a face and the neck under a hull (metres), for M3 countersunk screws."""

    flange_thickness_m: float = 0.003
    """the pad's thickness (7.5 walls at 0.4 mm: stiff, and deep enough for a countersink)"""
    flange_margin_m: float = 0.003
    """pad beyond the body's footprint on sides without holes"""
    countersink_m: float = 0.006
    """M3 countersunk head diameter (90 degree cone)"""
    hole_gap_m: float = 0.001
    """body's shadow to countersink rim"""
    hole_edge_m: float = 0.002
    """countersink rim to the pad's edge"""
    neck_height_fraction: float = 0.08
    """hull designs: height of the body's lowest slab fused into the neck, as a fraction of its height"""
    neck_min_height_m: float = 0.003
    """... and at least this"""


FACE_MOUNT = FaceMountDims()


@dataclass(frozen=True)
class Footprint:
    """Where a body standing on a face meets the flange: the (lo, hi) xy bounds of each island of its
    section at half the flange's thickness, and its shadow on the face (xy bounds of the whole body)."""

    islands_m: tuple[tuple[np.ndarray, np.ndarray], ...]
    shadow_lo_m: np.ndarray  # (2,)
    shadow_hi_m: np.ndarray  # (2,)


@dataclass(frozen=True)
class FlangeLayout:
    """The pad's xy bounds and the screw holes' centres on the face, and whether the pad lies on it."""

    pad_lo_m: np.ndarray  # (2,)
    pad_hi_m: np.ndarray  # (2,)
    holes_m: tuple[tuple[float, float], ...]
    fits_site: bool


def layout_flange(footprint: Footprint, face_size_m, dims: FaceMountDims = FACE_MOUNT) -> FlangeLayout:
    """The flange under a body: holes outside its shadow, the pad from the footprint out to the holes.

    The holes go outside the shadow so that a screw and a screwdriver reach them from above: two
    beyond the shadow's ends along x if the pad then lies on the face, else two beside each island
    along y (a long handle's feet). `fits_site` says whether the chosen pad lies on the face
    (`face_size_m`: its extent along x and y, centred on the origin).
    """
    islands = footprint.islands_m
    if not islands:
        raise MountabilityError("the body does not reach the face: no footprint for the flange")
    foot_lo = np.min([lo for lo, _ in islands], axis=0)
    foot_hi = np.max([hi for _, hi in islands], axis=0)
    shadow_lo, shadow_hi = np.asarray(footprint.shadow_lo_m), np.asarray(footprint.shadow_hi_m)
    sink_r = 0.5 * dims.countersink_m
    hole_offset = dims.hole_gap_m + sink_r  # shadow edge to hole centre
    around_hole = sink_r + dims.hole_edge_m  # hole centre to pad edge
    half_site = 0.5 * np.asarray(face_size_m, dtype=float)
    margin = dims.flange_margin_m
    cy = 0.5 * (foot_lo[1] + foot_hi[1])
    holes = [(shadow_lo[0] - hole_offset, cy), (shadow_hi[0] + hole_offset, cy)]
    pad_lo = np.array([holes[0][0] - around_hole, min(foot_lo[1] - margin, cy - around_hole)])
    pad_hi = np.array([holes[1][0] + around_hole, max(foot_hi[1] + margin, cy + around_hole)])
    if not _within(pad_lo, pad_hi, half_site):
        holes = []
        for ilo, ihi in islands:
            cx = 0.5 * (ilo[0] + ihi[0])
            holes += [(cx, shadow_lo[1] - hole_offset), (cx, shadow_hi[1] + hole_offset)]
        xs = np.array([h[0] for h in holes])
        pad_lo = np.array([min(foot_lo[0] - margin, xs.min() - around_hole), shadow_lo[1] - hole_offset - around_hole])
        pad_hi = np.array([max(foot_hi[0] + margin, xs.max() + around_hole), shadow_hi[1] + hole_offset + around_hole])
    return FlangeLayout(pad_lo_m=pad_lo, pad_hi_m=pad_hi, holes_m=tuple((float(x), float(y)) for x, y in holes),
                        fits_site=_within(pad_lo, pad_hi, half_site))


def _within(lo, hi, half_site) -> bool:
    return bool(np.all(np.asarray(lo) >= -half_site - FIT_TOL_M) and np.all(np.asarray(hi) <= half_site + FIT_TOL_M))


def neck_points_m(body_points_m: np.ndarray, dims: FaceMountDims = FACE_MOUNT) -> np.ndarray:
    """(n, 3) points whose convex hull is the neck under a convex body standing on a face.

    A hull that touches the face at a point or an edge would join the flange there only: the neck is
    the body's lowest slab (`neck_height_fraction` of its height, at least `neck_min_height_m`) and
    that slab's projection to SUBMERGE_M below the face, whose hull fuses body and flange into one
    shell. The slab is taken from the body shrunk by NECK_SHRINK about its bounding box's centre.
    """
    points = np.asarray(body_points_m, dtype=float)
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = 0.5 * (lo + hi)
    body_height = hi[2] - lo[2]
    height = min(max(dims.neck_min_height_m, dims.neck_height_fraction * body_height), body_height)
    shrunk = centre + NECK_SHRINK * (points - centre)
    top_z = lo[2] + height
    section = _section_points(shrunk, top_z)
    slab = np.vstack([shrunk[shrunk[:, 2] <= top_z], np.column_stack([section, np.full(len(section), top_z)])])
    slab = _hull_vertices(slab)
    below = slab.copy()
    # Below the face: the face cut makes the contact plane, so no vertex of the neck sits on it.
    below[:, 2] = -SUBMERGE_M
    return np.vstack([slab, below])


def _section_points(points_m: np.ndarray, z_m: float) -> np.ndarray:
    """(k, 2) points whose 2D hull is the section of hull(points) by the plane z = z_m: every segment
    between a point below and a point above crosses it inside the hull, and those crossings (with the
    points on the plane) span the section."""
    z = points_m[:, 2]
    below, above, on = points_m[z < z_m], points_m[z > z_m], points_m[z == z_m]
    t = (z_m - below[:, None, 2]) / (above[None, :, 2] - below[:, None, 2])
    crossings = below[:, None, :2] + t[..., None] * (above[None, :, :2] - below[:, None, :2])
    return np.vstack([crossings.reshape(-1, 2), on[:, :2]])


def face_footprint(params: Params, dims: FaceMountDims = FACE_MOUNT) -> Footprint:
    """The footprint of the body that the fabrication stage stands on a face (hull designs: with the
    neck), as `fab.mounts` measures it on the solid: the parameters' space says it."""
    return _space_of(params).face_footprint(params, dims)


def handle_footprint(r_major_m: float, r_minor_m: float) -> Footprint:
    """The footprint of a half-torus's two feet: their sections lie within the tube's circles on the
    face (the arch leans inward above it)."""
    feet = tuple((np.array([x - r_minor_m, -r_minor_m]), np.array([x + r_minor_m, r_minor_m]))
                 for x in (-r_major_m, r_major_m))
    reach = np.array([r_major_m + r_minor_m, r_minor_m])
    return Footprint(feet, -reach, reach)


def chain_footprint(pieces_m: list[np.ndarray], dims: FaceMountDims = FACE_MOUNT) -> Footprint:
    """The footprint of a chain (the union of its convex links, `learn.design.geometry.chain_piece_points`):
    each connected group of the links' sections at the flange's mid-plane is an island, as
    `fab.mounts.footprint_islands` finds them on the solid."""
    z = 0.5 * dims.flange_thickness_m
    polygons = [_hull_2d(s) for s in (_section_points(points, z) for points in pieces_m) if len(s)]
    groups: list[list[np.ndarray]] = []
    for polygon in polygons:
        touching = [g for g in groups if any(_convex_polygons_overlap(polygon, other) for other in g)]
        merged = [polygon] + [q for g in touching for q in g]
        groups = [g for g in groups if all(g is not t for t in touching)] + [merged]
    islands = tuple((np.vstack(g).min(axis=0), np.vstack(g).max(axis=0)) for g in groups)
    every = np.vstack(pieces_m)
    return Footprint(islands, every[:, :2].min(axis=0), every[:, :2].max(axis=0))


def hull_footprint(body_points_m: np.ndarray, dims: FaceMountDims = FACE_MOUNT,
                   neck_m: np.ndarray | None = None) -> Footprint:
    """The footprint of hull(body_points_m) standing on a face on its neck (`neck_points_m`, or
    `neck_m` if already computed)."""
    neck_m = neck_points_m(body_points_m, dims) if neck_m is None else neck_m
    z = 0.5 * dims.flange_thickness_m
    sections = [_section_points(pts, z) for pts in (body_points_m, neck_m)]
    sections = [s for s in sections if len(s)]
    if len(sections) == 2 and _convex_polygons_overlap(*(_hull_2d(s) for s in sections)):
        sections = [np.vstack(sections)]
    islands = tuple((s.min(axis=0), s.max(axis=0)) for s in sections)
    return Footprint(islands, body_points_m[:, :2].min(axis=0), body_points_m[:, :2].max(axis=0))


def _hull_2d(points: np.ndarray) -> np.ndarray:
    """(k, 2) vertices of the 2D convex hull of `points`, counter-clockwise."""
    points = np.asarray(points, dtype=float)
    if len(points) < 3:
        return points
    return points[ConvexHull(points).vertices]


def _hull_vertices(points: np.ndarray) -> np.ndarray:
    """The points of `points` (n, 3) that are vertices of their convex hull."""
    return points[ConvexHull(points).vertices]


def _convex_polygons_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Separating-axis test of two convex polygons (vertices in order)."""
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=0) - poly
        normals = np.column_stack([-edges[:, 1], edges[:, 0]])
        pa, pb = a @ normals.T, b @ normals.T
        if np.any((pa.max(axis=0) < pb.min(axis=0)) | (pb.max(axis=0) < pa.min(axis=0))):
            return False
    return True


def sharpest_edge_deg(hull: ConvexHull) -> float:
    """The smallest dihedral angle (deg) between two adjacent faces of a hull (scipy's, of the body's
    points in metres): a knife edge that sharp is thinner than a wall along it."""
    normals = hull.equations[:, :3]
    cos_between = np.einsum("fkj,fj->fk", normals[hull.neighbors], normals)
    return 180.0 - float(np.degrees(np.arccos(np.clip(cos_between.min(), -1.0, 1.0))))


def sharpest_split_wedge_deg(hull: ConvexHull) -> float:
    """The smallest angle (deg) between the split plane y = 0 of a rod mount and a face of the hull
    that crosses it, or that comes within MIN_WALL_M of it with the solid between them: the edge of
    one half there is a wedge that sharp, or a slab thinner than a wall (90 if there is none)."""
    y = hull.points[hull.simplices, 1]
    n_y = hull.equations[:, 1]
    crossing = (y.min(axis=1) < 0.0) & (y.max(axis=1) > 0.0)
    # A face on one side faces away from the plane if the solid lies between them.
    near = (np.abs(y).min(axis=1) < MIN_WALL_M) & (np.sign(n_y) == np.sign(y.mean(axis=1)))
    if not (crossing | near).any():
        return 90.0
    return float(np.degrees(np.arccos(np.clip(np.abs(n_y[crossing | near]).max(), 0.0, 1.0))))


def sharpest_neck_fin_deg(hull: ConvexHull, neck_m: np.ndarray, dims: FaceMountDims = FACE_MOUNT) -> float:
    """The sharpest upright fin (deg, in plan) of the neck `neck_m` that stands clear of the body
    (`hull`) above the flange; 180 if there is none.

    The neck's walls are upright: where the body narrows toward the face below its lowest slab, they
    stand outside it. Two of them that meet at less than MIN_WEDGE_DEG (at a corner of the neck's
    outline, or across a cluster of short walls no wider than MIN_WALL_M) make a fin thinner than a
    wall. Below the flange's top the pad buries them.
    """
    outline = _hull_2d(neck_m[:, :2])  # counter-clockwise: the upright walls run from each vertex to the next
    k = len(outline)
    starts, along = outline, np.roll(outline, -1, axis=0) - outline
    normals = np.column_stack([along[:, 1], -along[:, 0]]) / np.linalg.norm(along, axis=1)[:, None]
    cos_between = normals @ normals.T
    opposite = np.triu(cos_between < -math.cos(math.radians(MIN_WEDGE_DEG)))
    if not opposite.any():
        return 180.0
    # Distance from every outline vertex v to every wall w, and whether v's upright edge stands clear
    # of the body at the flange's top.
    to_start = outline[:, None, :] - starts[None, :, :]
    t = np.clip(np.einsum("vwj,wj->vw", to_start, along) / np.einsum("wj,wj->w", along, along), 0.0, 1.0)
    distance = np.linalg.norm(to_start - t[..., None] * along[None, :, :], axis=2)
    top_z = dims.flange_thickness_m
    column_top = np.array([neck_m[np.all(neck_m[:, :2] == v, axis=1), 2].max() for v in outline])
    at_flange_top = np.column_stack([outline, np.full(k, top_z)])
    clear = (column_top > top_z) & np.any(at_flange_top @ hull.equations[:, :3].T + hull.equations[:, 3] > 0.0, axis=1)
    near_clear = (distance <= MIN_WALL_M) & clear[:, None]  # [v, w]: vertex v is a clear fin's edge near wall w
    ends = (np.arange(k) + 1) % k
    fin = near_clear | near_clear[ends, :]  # either end of wall i near wall j ...
    fin = opposite & (fin | fin.T)  # ... or either end of wall j near wall i
    if not fin.any():
        return 180.0
    return 180.0 - float(np.degrees(np.arccos(np.clip(cos_between[fin].min(), -1.0, 1.0))))


def mount_problem(params: Params, site: Site, dims: FaceMountDims = FACE_MOUNT) -> str | None:
    """Why the fabrication stage could not mount or print `params` at `site`, or None if it can (the
    parameters' space applies the rules that concern it)."""
    return _space_of(params).mount_problem(params, site, dims)


def flange_problem(footprint: Footprint, site: Site, dims: FaceMountDims = FACE_MOUNT) -> str | None:
    """Why the flange under `footprint` does not lie on the face of `site`, or None if it does."""
    layout = layout_flange(footprint, site.face_size_m, dims)
    if layout.fits_site:
        return None
    size_mm = 1e3 * (layout.pad_hi_m - layout.pad_lo_m)
    face_mm = 1e3 * np.asarray(site.face_size_m)
    return (f"its flange ({size_mm[0]:.0f} x {size_mm[1]:.0f} mm) does not lie on the "
            f"{face_mm[0]:.0f} x {face_mm[1]:.0f} mm face it is fixed to")


def hull_mount_problem(hull_points_m: np.ndarray, site: Site, dims: FaceMountDims = FACE_MOUNT) -> str | None:
    """`mount_problem` of a convex body, the hull of `hull_points_m` (n, 3) placed on the site: the
    flange under it and its neck on a face, and its three kinds of wedge (see the module docstring)."""
    hull = ConvexHull(hull_points_m)
    points = hull.points[hull.vertices]
    if site.kind == "face":
        neck = neck_points_m(points, dims)
        problem = flange_problem(hull_footprint(points, dims, neck), site, dims)
        if problem is not None:
            return problem
    edge_deg = sharpest_edge_deg(hull)
    if edge_deg < MIN_WEDGE_DEG:
        return f"the hull has a {edge_deg:.1f} deg edge, thinner than a wall (edges of at least {MIN_WEDGE_DEG:g} deg)"
    if site.kind == "face":
        fin_deg = sharpest_neck_fin_deg(hull, neck, dims)
        if fin_deg < MIN_WEDGE_DEG:
            return (f"the neck under the hull has a {fin_deg:.1f} deg upright fin clear of the body, thinner "
                    f"than a wall (fins of at least {MIN_WEDGE_DEG:g} deg)")
    else:
        split_deg = sharpest_split_wedge_deg(hull)
        if split_deg < MIN_WEDGE_DEG:
            return (f"a hull face meets the plane the part is split on (y = 0) at {split_deg:.1f} deg: the halves' "
                    f"edges there are thinner than a wall (at least {MIN_WEDGE_DEG:g} deg)")
    return None


def _space_of(params: Params):
    from learn.design.spaces import space_of  # the spaces build on this module's rules

    return space_of(params)


def check_mountable(params: Params, site: Site, dims: FaceMountDims = FACE_MOUNT) -> None:
    """Raise MountabilityError (a DesignError) naming why `params` cannot be mounted at `site`."""
    problem = mount_problem(params, site, dims)
    if problem is not None:
        raise MountabilityError(f"the design cannot be mounted and printed: {problem}")


def is_mountable(params: Params, site: Site, dims: FaceMountDims = FACE_MOUNT) -> bool:
    return mount_problem(params, site, dims) is None


__all__ = ["MIN_WEDGE_DEG", "MIN_WALL_M", "FaceMountDims", "FACE_MOUNT", "Footprint", "FlangeLayout",
           "MountabilityError", "layout_flange", "neck_points_m", "face_footprint", "handle_footprint",
           "hull_footprint", "chain_footprint", "mount_problem", "flange_problem", "hull_mount_problem",
           "check_mountable", "is_mountable", "sharpest_edge_deg", "sharpest_split_wedge_deg", "sharpest_neck_fin_deg"]
