"""The mesh_axes space: the mesh space's hull with one scale per axis (`MeshAxesParams`); on a face
set into it and cut flat (`learn.design.geometry.mesh_hull_points`). Metres, attachment frame."""

from __future__ import annotations

import numpy as np

from learn.design.params import ICOSPHERE_HALF_WIDTH, MeshAxesParams
from learn.design.spaces.mesh import HullSpace, MeshSpace


class MeshAxesSpace(HullSpace):
    """a[0:36] are the 12 x 3 vertex deltas (row-major, as `MeshSpace`), a[36:39] the scales along x, y, z.

    Starts, like `MeshSpace`, as the undeformed icosphere INITIAL_WIDTH_M across, its spread set the
    same way (a unit of a scale entry is 35 mm here: a factor of 1/3 makes the 15 % of `MeshSpace`).
    """

    name = "mesh_axes"
    dim = 39
    params_type = MeshAxesParams
    INITIAL_WIDTH_M = MeshSpace.INITIAL_WIDTH_M
    SCALE_SPREAD = 1.0 / 3.0

    def initial_action(self):
        action = np.zeros(self.dim)
        action[36:] = MeshAxesParams.SCALE_AXIS_M.encode(self.INITIAL_WIDTH_M / (2.0 * ICOSPHERE_HALF_WIDTH))
        return action

    def initial_spread(self):
        return np.concatenate([np.full(36, MeshSpace.OFFSET_SPREAD), np.full(3, self.SCALE_SPREAD)])

    def _decode(self, a):
        deltas = np.array([MeshAxesParams.DELTA.decode(x) for x in a[:36]]).reshape(12, 3)
        return MeshAxesParams(
            deltas=tuple(tuple(float(v) for v in row) for row in deltas),
            scale_xyz_m=tuple(MeshAxesParams.SCALE_AXIS_M.decode(x) for x in a[36:39]),
        )

    def _encode(self, params):
        deltas = np.asarray(params.deltas, dtype=float).reshape(-1)
        return ([MeshAxesParams.DELTA.encode(x) for x in deltas]
                + [MeshAxesParams.SCALE_AXIS_M.encode(v) for v in params.scale_xyz_m])
