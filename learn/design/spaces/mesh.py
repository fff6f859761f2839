"""The mesh space: the convex hull of a deformed, scaled level-0 icosphere (`MeshParams`).

`HullSpace` is what the deformed-icosphere spaces share (this one and `mesh_axes`): the body is the
hull of `learn.design.geometry.mesh_hull_points`, its own collision piece; on a face it stands on a neck
fused to the flange, and the design step checks the hull's wedges (`learn.design.mountability`). Metres,
attachment frame (`learn.design.params`).
"""

from __future__ import annotations

import numpy as np
import trimesh
from scipy.spatial import ConvexHull

from learn.design.geometry import ConvexPart, mesh_hull_points
from learn.design.mountability import FACE_MOUNT, hull_footprint, hull_mount_problem
from learn.design.params import ICOSPHERE_HALF_WIDTH, MeshParams
from learn.design.spaces.base import DesignSpace, MountKind


class HullSpace(DesignSpace):
    """A space whose body is the convex hull of `mesh_hull_points` (subclasses decode the points)."""

    mount = MountKind(neck=True)
    print_cost_model = "mesh"  # one mount, one fitted model for every hull

    def build_mesh(self, params, site_kind):
        return trimesh.Trimesh(vertices=mesh_hull_points(params, site_kind)).convex_hull

    def collision_parts(self, params, site_kind):
        return [ConvexPart(kind="mesh", vertices_m=mesh_hull_points(params, site_kind))]

    def grasp_offset_m(self, params, site_kind):
        return 0.5 * params.axis_scales_m()[2] if site_kind == "face" else 0.0

    def face_footprint(self, params, dims=FACE_MOUNT):
        points = mesh_hull_points(params, "face")
        return hull_footprint(points[ConvexHull(points).vertices], dims)

    def mount_problem(self, params, site, dims=FACE_MOUNT):
        return hull_mount_problem(mesh_hull_points(params, site.kind), site, dims)


class MeshSpace(HullSpace):
    """a[0:36] are the 12 x 3 vertex deltas (row-major), a[36] the scale.

    A learned mesh starts as the undeformed icosphere INITIAL_WIDTH_M across, not at the centre of the
    scale's range: that one is 64 mm across, too wide for the Panda's 80 mm opening to close on
    reliably, and a policy that cannot grasp it never tells the design which way to go
    (docs/notes/mesh-designs.md). Its spread starts smaller than the simple spaces': with one spread for
    all 37 entries the sampled part's size varies by 29 % (a unit of the scale entry is 22.5 mm on a
    23.5 mm start) and every vertex by 10 % of the radius, episode to episode; the spread factors make
    it 14 % and 3 %, about the 15-20 % by which the primitive's and the handle's sizes vary at their
    start.
    """

    name = "mesh"
    dim = 37
    params_type = MeshParams
    INITIAL_WIDTH_M = 0.040
    OFFSET_SPREAD = 1.0 / 3.0
    SCALE_SPREAD = 0.5

    def initial_action(self):
        action = np.zeros(self.dim)
        action[36] = MeshParams.SCALE_M.encode(self.INITIAL_WIDTH_M / (2.0 * ICOSPHERE_HALF_WIDTH))
        return action

    def initial_spread(self):
        return np.concatenate([np.full(36, self.OFFSET_SPREAD), [self.SCALE_SPREAD]])

    def _decode(self, a):
        deltas = np.array([MeshParams.DELTA.decode(x) for x in a[:36]]).reshape(12, 3)
        return MeshParams(
            deltas=tuple(tuple(float(v) for v in row) for row in deltas),
            scale_m=MeshParams.SCALE_M.decode(a[36]),
        )

    def _encode(self, params):
        deltas = np.asarray(params.deltas, dtype=float).reshape(-1)
        return [MeshParams.DELTA.encode(x) for x in deltas] + [MeshParams.SCALE_M.encode(params.scale_m)]
