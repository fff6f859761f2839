"""The primitive space: a cylinder or a square-based cuboid (`PrimitiveParams`).

On a face site it stands on the face along +z (a knob); on a rod site it is a sleeve centred on the
rod, its length along the rod (+x). Metres, attachment frame (`learn.design.params`).
"""

from __future__ import annotations

import numpy as np
import trimesh

from learn.design.geometry import CYLINDER_SEGMENTS, ConvexPart
from learn.design.mountability import FACE_MOUNT, Footprint
from learn.design.params import PrimitiveParams
from learn.design.spaces.base import DesignSpace
from learn.objects.catalogue import pose_matrix

GRASP_BELOW_TOP_M = 0.015
"""A demonstration holds a knob this far below its end (a sleeve at its middle)."""


class PrimitiveSpace(DesignSpace):
    """a[0] < 0 picks the cylinder, a[0] >= 0 the cuboid; a[1] the width, a[2] the length."""

    name = "primitive"
    dim = 3
    params_type = PrimitiveParams

    def _decode(self, a):
        shape = "cylinder" if a[0] < 0 else "cuboid"
        return PrimitiveParams(
            shape=shape,
            width_m=PrimitiveParams.WIDTH_M.decode(a[1]),
            length_m=PrimitiveParams.LENGTH_M.decode(a[2]),
        )

    def _encode(self, params):
        return [
            -0.5 if params.shape == "cylinder" else 0.5,
            PrimitiveParams.WIDTH_M.encode(params.width_m),
            PrimitiveParams.LENGTH_M.encode(params.length_m),
        ]

    def build_mesh(self, params, site_kind):
        part = primitive_part(params, site_kind)
        transform = pose_matrix(part.xyz_m, part.rpy_rad)
        if part.kind == "box":
            return trimesh.creation.box(extents=part.size_m, transform=transform)
        radius, length = part.size_m
        return trimesh.creation.cylinder(radius=radius, height=length, sections=CYLINDER_SEGMENTS,
                                         transform=transform)

    def collision_parts(self, params, site_kind):
        return [primitive_part(params, site_kind)]

    def grasp_offset_m(self, params, site_kind):
        return max(params.length_m - GRASP_BELOW_TOP_M, 0.0) if site_kind == "face" else 0.0

    def face_footprint(self, params, dims=FACE_MOUNT):
        half = np.full(2, 0.5 * params.width_m)
        return Footprint(((-half, half),), -half, half)


def primitive_part(params: PrimitiveParams, site_kind: str) -> ConvexPart:
    """The primitive as its one exact collision piece: a box or a cylinder (axis along its local z)."""
    w, length = params.width_m, params.length_m
    if site_kind == "face":
        xyz, rpy = (0.0, 0.0, length / 2), (0.0, 0.0, 0.0)
        box_size = (w, w, length)
    else:  # a sleeve along the rod (x)
        xyz, rpy = (0.0, 0.0, 0.0), (0.0, np.pi / 2, 0.0)
        box_size = (length, w, w)
    if params.shape == "cuboid":
        return ConvexPart(kind="box", size_m=box_size, xyz_m=(0.0, 0.0, xyz[2]))
    return ConvexPart(kind="cylinder", size_m=(w / 2, length), xyz_m=xyz, rpy_rad=rpy)
