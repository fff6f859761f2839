"""The handle space: a half-torus whose two feet sit on the site (`HandleParams`).

Tube radius `r_minor_m` swept along a half circle of radius `r_major_m`, its ends at x = +-r_major_m,
the arc bulging along +z. The shape itself is `learn.design.geometry.half_torus_mesh` (shared with `fab.cad`).
Metres, attachment frame (`learn.design.params`).
"""

from __future__ import annotations

from learn.design.geometry import half_torus_mesh, half_torus_parts
from learn.design.mountability import FACE_MOUNT, handle_footprint
from learn.design.params import HandleParams
from learn.design.spaces.base import DesignSpace, MountKind


class HandleSpace(DesignSpace):
    name = "handle"
    dim = 2
    params_type = HandleParams
    mount = MountKind(arch_loops=1)

    def _decode(self, a):
        return HandleParams(
            r_major_m=HandleParams.R_MAJOR_M.decode(a[0]),
            r_minor_m=HandleParams.R_MINOR_M.decode(a[1]),
        )

    def _encode(self, params):
        return [HandleParams.R_MAJOR_M.encode(params.r_major_m), HandleParams.R_MINOR_M.encode(params.r_minor_m)]

    def build_mesh(self, params, site_kind):
        return half_torus_mesh(params.r_major_m, params.r_minor_m)

    def collision_parts(self, params, site_kind):
        return half_torus_parts(params.r_major_m, params.r_minor_m)

    def grasp_offset_m(self, params, site_kind):
        return params.r_major_m  # the arch's apex

    def face_footprint(self, params, dims=FACE_MOUNT):
        return handle_footprint(params.r_major_m, params.r_minor_m)
