"""The chain space: spheres in the plane y = 0, consecutive ones hulled pairwise (`ChainParams`).

The body is the union of its convex links (`learn.design.geometry.chain_piece_points`, `chain_mesh`), shared
with `fab.cad`; it may close loops on itself and through the flange. Metres, attachment frame
(`learn.design.params`).
"""

from __future__ import annotations

import numpy as np

from learn.design.geometry import chain_mesh, chain_parts, chain_piece_points
from learn.design.mountability import FACE_MOUNT, chain_footprint
from learn.design.params import ChainParams
from learn.design.spaces.base import DesignSpace, MountKind


class ChainSpace(DesignSpace):
    """a[0], a[1]: the first sphere's x and radius; a[2 + 3 (i - 1) : 5 + 3 (i - 1)]: sphere i's (x, z, r).

    The centre of [-1, 1]^d is a tapered post (every sphere but the first at x = 0, 40 mm up): a
    knob. A learned chain starts instead as an arch like the handle's (`initial_action`: the
    spheres on a half circle of INITIAL_ARCH_R_M about the site's origin, both ends on the site),
    the shape that hooks the box lid. Positions start with a third of the design Gaussian's spread
    (7 mm along x, 4 mm in height, about 15 % of the arch as the handle's size varies at its
    start), radii with all of it (1.2 mm).
    """

    name = "chain"
    dim = 2 + 3 * (ChainParams.N_SPHERES - 1)
    params_type = ChainParams
    mount = MountKind(counts_loops=True)
    INITIAL_ARCH_R_M = 0.045
    INITIAL_FIRST_R_M = 0.010
    INITIAL_R_M = 0.008
    POSITION_SPREAD = 1.0 / 3.0

    def initial_action(self):
        angles = np.linspace(np.pi, 0.0, ChainParams.N_SPHERES)
        rows = [(self.INITIAL_ARCH_R_M * np.cos(a), self.INITIAL_ARCH_R_M * np.sin(a), self.INITIAL_R_M)
                for a in angles]
        rows[0] = (rows[0][0], 0.0, self.INITIAL_FIRST_R_M)
        rows[-1] = (rows[-1][0], 0.0, self.INITIAL_R_M)  # sin(0) exactly: the far end rests on the site
        return np.asarray(self._encode(ChainParams(spheres_xzr_m=tuple(rows))))

    def initial_spread(self):
        position, radius = self.POSITION_SPREAD, 1.0
        return np.array([position, radius] + [position, position, radius] * (ChainParams.N_SPHERES - 1))

    def _decode(self, a):
        rows = [(ChainParams.X_M.decode(a[0]), 0.0, ChainParams.R_FIRST_M.decode(a[1]))]
        for x, z, r in a[2:].reshape(-1, 3):
            rows.append((ChainParams.X_M.decode(x), ChainParams.Z_M.decode(z), ChainParams.RADIUS_M.decode(r)))
        return ChainParams(spheres_xzr_m=tuple(rows))

    def _encode(self, params):
        (x0, _, r0), *rest = params.spheres_xzr_m
        action = [ChainParams.X_M.encode(x0), ChainParams.R_FIRST_M.encode(r0)]
        for x, z, r in rest:
            action += [ChainParams.X_M.encode(x), ChainParams.Z_M.encode(z), ChainParams.RADIUS_M.encode(r)]
        return action

    def build_mesh(self, params, site_kind):
        return chain_mesh(chain_piece_points(params.spheres_xzr_m, site_kind))

    def collision_parts(self, params, site_kind):
        return chain_parts(chain_piece_points(params.spheres_xzr_m, site_kind))

    def grasp_offset_m(self, params, site_kind):
        return max(z for _, z, _ in params.spheres_xzr_m)  # the chain's highest sphere

    def face_footprint(self, params, dims=FACE_MOUNT):
        return chain_footprint(chain_piece_points(params.spheres_xzr_m, "face"), dims)
