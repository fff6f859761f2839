"""Simulation geometry of an adaptation: parameters in, watertight mesh and convex parts out.

All functions are pure. Lengths are metres, in the attachment frame described in
`learn.design.params` (face sites: part in z >= 0; rod sites: rod along x through the origin).

PyBullet treats a moving mesh as its convex hull, so `collision_parts` returns exact boxes and
cylinders where the part is one, the swept segments of a half-torus (each the hull of two rings,
hence convex) for handles, the hull itself for mesh designs, and for a chain its links (each the
hull of two consecutive spheres cut at the base plane, hence convex): the chain's body is exactly
the union of its collision pieces.

`build_mesh` is also the printed body's surface: `fab.cad` builds the half-torus from
`half_torus_mesh`, the chain from `chain_mesh` and cylinders with `CYLINDER_SEGMENTS`, so the body
the simulation uses and the body that is printed are one tessellation (sim-print parity;
tests/test_body_parity.py).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import trimesh

from learn.design.params import HullParams, Params

SITE_KINDS = ("face", "rod")
CHORD_TOL_M = 5e-5
"""How far a chord of the half-torus may cut inside the true surface, around the tube and along the
arc: the tessellated handle is within 2 x 0.05 = 0.1 mm of the true one (half an FDM layer). A finer
tolerance costs every environment's design step (the body is written and loaded per design)."""
CYLINDER_SEGMENTS = 64  # cylinder primitives: within 0.04 mm of the true surface at the widest (60 mm)
HANDLE_COLLISION_SEGMENTS = 8
CHAIN_SPHERE_SUBDIVISIONS = 2
"""A chain's spheres are level-2 icospheres (162 vertices on the true sphere, its faces at most 1.8 %
of the radius inside): each link's hull has a few hundred vertices, a cheap collision piece, and the
printed body is this same tessellation. The icosphere is turned so that faces point straight down
and up: a sphere hanging in the air (a hook's tip) starts its first printed layer as a triangle
0.19 radii across (0.75 mm at the smallest), not as a point thinner than one extrusion line."""
ROD_BASE_M = 0.005
"""On a rod, a chain's spheres after the first stand on the plane this far above the rod's axis and
are cut there: only the first sphere (the bead around the rod) reaches the rod, so the rod's
channel runs through that bead alone. It must exceed the rod's radius + fit clearance + a wall (the
bucket's 2 mm wire: 3.1 mm at the default 0.3 mm clearance, 3.4 mm at the loosest); `fab.cad`
refuses a rod it is not clear of."""


@dataclass(frozen=True)
class ConvexPart:
    """One convex collision piece in the attachment frame.

    kind "box": `size_m` = full extents (3,); "cylinder": `size_m` = (radius, length), axis along the
    part's local z; "mesh": `vertices_m` (n, 3) whose hull is the piece. `xyz_m` and `rpy_rad` place
    the piece's local frame (ignored for meshes, whose vertices are already in the attachment frame).
    """

    kind: str
    size_m: tuple[float, ...] = ()
    xyz_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy_rad: tuple[float, float, float] = (0.0, 0.0, 0.0)
    vertices_m: np.ndarray | None = None


@dataclass(frozen=True)
class CoacdOptions:
    """CoACD settings tuned for small printed parts: a coarse concavity threshold, few hulls, and no
    remeshing preprocess (the input is already manifold, and remeshing blurs the detail)."""

    threshold: float = 0.08
    max_convex_hull: int = 12
    preprocess_mode: str = "off"
    resolution: int = 2000
    mcts_iterations: int = 60
    mcts_max_depth: int = 2
    seed: int = 0


def decompose_convex(mesh_m: trimesh.Trimesh, options: CoacdOptions = CoacdOptions()) -> tuple[ConvexPart, ...]:
    """Convex collision pieces of a closed mesh (metres): the mesh itself if it is convex, otherwise
    CoACD's approximate convex decomposition. The one decomposition of the project: `fab export
    --coacd` and `learn eval --mesh` both use it."""
    if mesh_m.is_convex:
        return (ConvexPart(kind="mesh", vertices_m=np.asarray(mesh_m.vertices, float)),)
    import coacd  # imported here: it prints a banner and is only needed on this path

    coacd.set_log_level("error")
    result = coacd.run_coacd(
        coacd.Mesh(np.asarray(mesh_m.vertices, float), np.asarray(mesh_m.faces, np.int64)),
        threshold=options.threshold, max_convex_hull=options.max_convex_hull,
        preprocess_mode=options.preprocess_mode, resolution=options.resolution,
        mcts_iterations=options.mcts_iterations, mcts_max_depth=options.mcts_max_depth, seed=options.seed,
    )
    return tuple(ConvexPart(kind="mesh", vertices_m=np.asarray(vertices, float)) for vertices, _ in result)


def icosphere_vertices() -> np.ndarray:
    """(12, 3) unit vertices of the level-0 icosphere, in trimesh's order."""
    return np.asarray(trimesh.creation.icosphere(subdivisions=0, radius=1.0).vertices, dtype=float)


def build_mesh(params: Params, site_kind: str) -> trimesh.Trimesh | None:
    """The adaptation as a watertight triangle mesh (metres), or None for no adaptation."""
    check_site(site_kind)
    return _space_of(params).build_mesh(params, site_kind)


def collision_parts(params: Params, site_kind: str) -> list[ConvexPart]:
    """Convex pieces whose union is the adaptation (empty for no adaptation)."""
    check_site(site_kind)
    return _space_of(params).collision_parts(params, site_kind)


def _space_of(params: Params):
    from learn.design.spaces import space_of  # the spaces build on this module's shapes

    return space_of(params)


def mesh_hull_points(params: HullParams, site_kind: str) -> np.ndarray:
    """(n, 3) points whose convex hull is the mesh design, placed on the site (metres).

    `MeshParams`: the 12 deformed, scaled icosphere vertices; on a face lifted so that the lowest
    touches it. `MeshAxesParams` on a face: that hull set into the face by SET_IN_FRACTION of its
    height and cut there, so it stands on a flat base (the vertices of the cut hull, n varies).
    """
    return _mesh_hull_points(params, site_kind).copy()


@functools.lru_cache(maxsize=16)
def _mesh_hull_points(params: HullParams, site_kind: str) -> np.ndarray:
    """`mesh_hull_points`, remembered: a design step asks for them for the visual mesh, the collision
    piece and the mount check of one design (the set-in cut costs about 20 ms)."""
    points = np.asarray(params.axis_scales_m()) * (icosphere_vertices() + np.asarray(params.deltas, dtype=float))
    if site_kind == "face":
        points[:, 2] -= points[:, 2].min()
        if params.SET_IN_FRACTION > 0.0:
            points = _set_into_face(points, params.SET_IN_FRACTION)
    points.setflags(write=False)
    return points


def _set_into_face(points_m: np.ndarray, fraction: float) -> np.ndarray:
    """The vertices of hull(points) above `fraction` of its height, moved down onto z = 0."""
    depth_m = fraction * float(points_m[:, 2].max())
    hull = trimesh.Trimesh(vertices=points_m).convex_hull
    cut = hull.slice_plane([0.0, 0.0, depth_m], [0.0, 0.0, 1.0], cap=True)
    vertices = np.asarray(cut.convex_hull.vertices, dtype=float)
    vertices[:, 2] = np.maximum(vertices[:, 2] - depth_m, 0.0)  # the cap's vertices land on 0 exactly
    return vertices


def chain_base_m(site_kind: str) -> float:
    """Height of the plane the chain's spheres after the first stand on: the face, or ROD_BASE_M."""
    check_site(site_kind)
    return 0.0 if site_kind == "face" else ROD_BASE_M


def chain_piece_points(spheres_xzr_m, site_kind: str) -> list[np.ndarray]:
    """Vertex sets (each (n, 3), metres, attachment frame) of the chain's convex pieces.

    `spheres_xzr_m` (N, 3) as `ChainParams`; the radii may differ from a design's (`fab.cad`'s body
    offset). Sphere i is centred at (x_i, 0, z_i + base) (the first at z = 0: on the face, or on the
    rod's axis), base = `chain_base_m`. Pieces: the hull of each pair of consecutive spheres cut at
    the base plane, and on a rod also the whole first sphere (the bead below that plane).
    """
    spheres = np.asarray(spheres_xzr_m, dtype=float)
    base_m = chain_base_m(site_kind)
    unit = _unit_sphere_vertices()
    heights = np.concatenate([[0.0], spheres[1:, 1] + base_m])
    balls = [np.array([x, 0.0, z]) + r * unit for (x, _, r), z in zip(spheres, heights, strict=True)]
    pieces = [_hull_above(np.vstack([a, b]), base_m) for a, b in zip(balls[:-1], balls[1:], strict=True)]
    return pieces if site_kind == "face" else [_hull_above(balls[0], -np.inf)] + pieces


@functools.cache
def _unit_sphere_vertices() -> np.ndarray:
    base = trimesh.creation.icosphere(subdivisions=0)  # the subdivided sphere keeps its faces' directions
    down = trimesh.geometry.align_vectors(base.triangles_center[0], [0.0, 0.0, -1.0])
    sphere = trimesh.creation.icosphere(subdivisions=CHAIN_SPHERE_SUBDIVISIONS, radius=1.0)
    vertices = trimesh.transform_points(sphere.vertices, down)
    vertices.setflags(write=False)
    return vertices


def _hull_above(points_m: np.ndarray, z_m: float) -> np.ndarray:
    """The vertices of hull(points) cut at the plane z = z_m (the part above it)."""
    from manifold3d import Manifold

    hull = Manifold.hull_points(points_m)
    if hull.bounding_box()[2] < z_m:
        hull = hull.trim_by_plane([0.0, 0.0, 1.0], z_m)
    vertices = _vertices_and_faces(hull)[0]
    vertices[:, 2] = np.maximum(vertices[:, 2], z_m)  # the cut's vertices land on the plane exactly
    return vertices


def chain_parts(pieces_m: list[np.ndarray]) -> list[ConvexPart]:
    return [ConvexPart(kind="mesh", vertices_m=vertices) for vertices in pieces_m]


def chain_mesh(pieces_m: list[np.ndarray]) -> trimesh.Trimesh:
    """The union of the hulls of `pieces_m` (manifold3d, double precision): the chain's body. The
    one definition of its surface: the simulation's body and the printed body (`fab.cad`)."""
    from manifold3d import Manifold, OpType

    solid = Manifold.batch_boolean([Manifold.hull_points(p) for p in pieces_m], OpType.Add)
    vertices, faces = _vertices_and_faces(solid)
    return trimesh.Trimesh(vertices=vertices, faces=faces, process=False)


def _vertices_and_faces(solid) -> tuple[np.ndarray, np.ndarray]:
    mesh = solid.to_mesh64()
    return np.array(mesh.vert_properties, dtype=float)[:, :3], np.asarray(mesh.tri_verts, dtype=np.int64)


def half_torus_centreline(r_major_m: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """n + 1 points (and unit tangents) of the half circle from (-R, 0, 0) over (0, 0, R) to (R, 0, 0)."""
    phi = np.linspace(np.pi, 0.0, n + 1)
    points = np.stack([r_major_m * np.cos(phi), np.zeros_like(phi), r_major_m * np.sin(phi)], axis=1)
    tangents = np.stack([np.sin(phi), np.zeros_like(phi), -np.cos(phi)], axis=1)
    return points, tangents


def _tube_rings(r_major_m: float, r_minor_m: float, n_arc: int, n_tube: int) -> np.ndarray:
    """(n_arc + 1, n_tube, 3) circles of the tube, each in the plane normal to the centreline."""
    centres, tangents = half_torus_centreline(r_major_m, n_arc)
    y_axis = np.array([0.0, 1.0, 0.0])
    theta = np.linspace(0.0, 2.0 * np.pi, n_tube, endpoint=False)
    u = np.cross(y_axis, tangents)  # in the arc's plane, perpendicular to the tangent
    circle = np.cos(theta)[None, :, None] * u[:, None, :] + np.sin(theta)[None, :, None] * y_axis
    return centres[:, None, :] + r_minor_m * circle


def half_torus_segments(r_major_m: float, r_minor_m: float) -> tuple[int, int]:
    """(arc, tube) segment counts whose chords stay within CHORD_TOL_M of the true half-torus.

    The arc count is set by the arch's outer edge (radius R + r), the longest. The tube count is a
    multiple of 4 and the arc count even, so that the feet, the apex and the sides are vertices: the
    mesh's bounding box is exactly the parameters'.
    """
    arc = _chord_segments(np.pi, r_major_m + r_minor_m)
    tube = _chord_segments(2.0 * np.pi, r_minor_m)
    return 2 * math.ceil(arc / 2), 4 * math.ceil(tube / 4)


def _chord_segments(angle_rad: float, radius_m: float) -> int:
    """The fewest equal chords over `angle_rad` of a circle whose sagitta is at most CHORD_TOL_M."""
    max_chord_angle_rad = 2.0 * math.acos(1.0 - min(CHORD_TOL_M / radius_m, 1.0))
    return max(3, math.ceil(angle_rad / max_chord_angle_rad))


def half_torus_mesh(r_major_m: float, r_minor_m: float) -> trimesh.Trimesh:
    """A closed half-torus: the tube swept over the half circle, its two ends capped flat on z = 0.

    The one definition of the handle's shape: the simulation's body and the printed body (`fab.cad`).
    """
    n_arc, n_tube = half_torus_segments(r_major_m, r_minor_m)
    rings = _tube_rings(r_major_m, r_minor_m, n_arc, n_tube)
    n_rings = rings.shape[0]
    i, j = np.meshgrid(np.arange(n_rings - 1), np.arange(n_tube), indexing="ij")
    a = (i * n_tube + j).reshape(-1)
    b = (i * n_tube + (j + 1) % n_tube).reshape(-1)
    c, d = a + n_tube, b + n_tube
    tube_faces = np.stack([np.stack([a, c, b], axis=1), np.stack([b, c, d], axis=1)], axis=1).reshape(-1, 3)
    # Caps: a fan around each end's centre (the centreline's ends, on z = 0).
    centres, _ = half_torus_centreline(r_major_m, n_arc)
    start_centre, end_centre = n_rings * n_tube, n_rings * n_tube + 1
    j, k = np.arange(n_tube), (np.arange(n_tube) + 1) % n_tube
    last = (n_rings - 1) * n_tube
    cap_faces = np.stack([
        np.stack([np.full(n_tube, start_centre), j, k], axis=1),
        np.stack([np.full(n_tube, end_centre), last + k, last + j], axis=1),
    ], axis=1).reshape(-1, 3)
    vertices = np.vstack([rings.reshape(-1, 3), centres[0], centres[-1]])
    # sin(pi) and cos(pi / 2) come out as 1e-16, not 0: snap them, so that the vertices meant to lie on
    # a plane of symmetry lie on it (the feet on z = 0, the rod mount's split plane y = 0).
    vertices[np.abs(vertices) < 1e-12 * r_major_m] = 0.0
    mesh = trimesh.Trimesh(vertices=vertices, faces=np.vstack([tube_faces, cap_faces]), process=False)
    if mesh.volume < 0:
        mesh.invert()
    return mesh


def half_torus_parts(r_major_m: float, r_minor_m: float) -> list[ConvexPart]:
    rings = _tube_rings(r_major_m, r_minor_m, HANDLE_COLLISION_SEGMENTS, 12)
    return [
        ConvexPart(kind="mesh", vertices_m=np.vstack([rings[i], rings[i + 1]]))
        for i in range(len(rings) - 1)
    ]


def check_site(site_kind: str) -> None:
    if site_kind not in SITE_KINDS:
        raise ValueError(f"site kind must be one of {SITE_KINDS}, got {site_kind!r}")
