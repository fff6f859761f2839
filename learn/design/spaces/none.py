"""The space without an adaptation: the robot has to use the bare object (no design action)."""

from __future__ import annotations

from learn.design.mountability import FACE_MOUNT
from learn.design.params import NoneParams
from learn.design.spaces.base import DesignSpace


class NoneSpace(DesignSpace):
    name = "none"
    dim = 0
    params_type = NoneParams
    has_body = False

    def _decode(self, a):
        return NoneParams()

    def _encode(self, params):
        return []

    def build_mesh(self, params, site_kind):
        return None

    def collision_parts(self, params, site_kind):
        return []

    def grasp_offset_m(self, params, site_kind):
        return 0.0

    def mount_problem(self, params, site, dims=FACE_MOUNT):
        return None
