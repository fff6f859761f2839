"""The attachment frame of a new object's site (`learn object init`), from its link's collision geometry.

Frames and units (as `learn.objects.catalogue`): metres and radians; the attachment frame is given in the attach
link's URDF frame. A face frame's z axis is the face's outward normal, the face spans its x and y: on a
vertical face (normal along the link's x or y) y is the link's +z and x = y cross z (the drawer's
front); on a horizontal face (normal +-z) x is the link's +y and y = z cross x (the box's lid). A rod
frame's x runs along the rod, its z along the link's +z (the link's -x for a rod along z).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh
import yourdfpy
from scipy.spatial.transform import Rotation

from learn.design.mountability import MIN_WALL_M, mount_problem
from learn.design.params import HandleParams, PrimitiveParams
from learn.objects.catalogue import ObjectError, Site
from learn.objects.urdf_geometry import collision_pieces

FACE_MARGIN_M = 0.005
"""kept free along each edge of a face: the usable extent is the face's less twice this"""
ON_FACE_M = 0.001
"""a collision surface's vertex this close to a face's plane lies on the face"""
SMALLEST_DESIGN = PrimitiveParams(shape="cylinder", width_m=PrimitiveParams.WIDTH_M.low,
                                  length_m=PrimitiveParams.LENGTH_M.low)
"""a face that cannot carry this one (its flange and screws, `learn.design.mountability`) can carry no design"""
LARGEST_DESIGNS = (
    PrimitiveParams(shape="cuboid", width_m=PrimitiveParams.WIDTH_M.high, length_m=PrimitiveParams.LENGTH_M.high),
    HandleParams(r_major_m=HandleParams.R_MAJOR_M.high, r_minor_m=HandleParams.R_MINOR_M.high),
)
"""a face that carries these carries every primitive and handle design"""

@dataclass(frozen=True)
class SiteFrame:
    """An attachment frame in its link's frame and the site's JSON entry; `notes` are for the user."""

    xyz_m: tuple[float, float, float]
    rpy_rad: tuple[float, float, float]
    site: dict
    notes: tuple[str, ...] = ()

    def transform(self) -> np.ndarray:
        out = np.eye(4)
        out[:3, :3] = Rotation.from_euler("xyz", self.rpy_rad).as_matrix()
        out[:3, 3] = self.xyz_m
        return out


def link_collision_meshes(robot: yourdfpy.URDF, link: str, mesh_files: dict[str, Path],
                          urdf_path: Path) -> list[trimesh.Trimesh]:
    """The link's collision pieces as meshes in the link's frame (metres); `mesh_files`: the file each
    mesh name of the URDF means."""
    return collision_pieces(robot.link_map[link], urdf_path, mesh_files.__getitem__)


def face_site(pieces: list[trimesh.Trimesh], face: str, link: str) -> SiteFrame:
    """The attachment frame on a side of the link's collision bounds, centred on the face there.

    The face's plane is the side of the link's bounds; the face is the largest rectangle, among the
    collision pieces, spanned by vertices on that plane (a link's bounds may be mostly air: a drawer's
    front is its one piece on its -x side). Its usable extent is the rectangle's less FACE_MARGIN_M at
    each edge; a face that cannot carry SMALLEST_DESIGN is refused."""
    if not pieces:
        raise ObjectError(f"--link {link!r} has no collision geometry: nothing to fix a part to")
    axis, sign = "xyz".index(face[1]), (1.0 if face[0] == "+" else -1.0)
    bounds = np.array([p.bounds for p in pieces])
    plane = bounds[:, 1, axis].max() if sign > 0 else bounds[:, 0, axis].min()
    tangent = [a for a in range(3) if a != axis]
    best = None
    for piece in pieces:
        on_plane = piece.vertices[np.abs(piece.vertices[:, axis] - plane) <= ON_FACE_M][:, tangent]
        if len(on_plane) < 3:
            continue
        lo, hi = on_plane.min(axis=0), on_plane.max(axis=0)
        if best is None or np.prod(hi - lo) > np.prod(best[1] - best[0]):
            best = (lo, hi)
    if best is None:
        raise ObjectError(f"--face {face}: link {link!r} has no flat face on its {face} side (only an edge or a "
                          "point of its geometry reaches it)")
    normal = np.zeros(3)
    normal[axis] = sign
    if axis == 2:
        x_axis = np.array([0.0, 1.0, 0.0])
        y_axis = np.cross(normal, x_axis)
    else:
        y_axis = np.array([0.0, 0.0, 1.0])
        x_axis = np.cross(y_axis, normal)
    centre = np.zeros(3)
    centre[axis] = plane
    centre[tangent] = 0.5 * (best[0] + best[1])
    extent = np.zeros(3)
    extent[tangent] = best[1] - best[0]
    size = np.array([abs(x_axis) @ extent, abs(y_axis) @ extent])
    usable = size - 2.0 * FACE_MARGIN_M
    site = Site(kind="face", face_size_m=tuple(float(v) for v in np.maximum(usable, 1e-6)))
    problem = mount_problem(SMALLEST_DESIGN, site) if usable.min() > 0 else "nothing is left of it"
    usable_mm = np.maximum(usable, 0.0) * 1e3
    if problem is not None:
        raise ObjectError(f"--face {face}: the {face} face of link {link!r} is {usable_mm[0]:.0f} x "
                          f"{usable_mm[1]:.0f} mm once {FACE_MARGIN_M * 1e3:g} mm are kept free at each edge: too "
                          f"small for the smallest design ({problem})")
    notes = ()
    if any(mount_problem(design, site) for design in LARGEST_DESIGNS):
        notes = (f"the face ({usable_mm[0]:.0f} x {usable_mm[1]:.0f} mm) is too small for the largest primitive "
                 "and handle designs: training refuses those as invalid designs",)
    rotation = np.column_stack([x_axis, y_axis, normal])
    return SiteFrame(xyz_m=_tuple(centre), rpy_rad=_tuple(Rotation.from_matrix(rotation).as_euler("xyz")),
                     site={"kind": "face", "face_size_m": [round(float(v), 9) for v in usable]}, notes=notes)


def rod_site(pieces: list[trimesh.Trimesh], link: str) -> SiteFrame:
    """The attachment frame on a rod: at the centre of the link's collision bounds, x along their longest
    extent, z along the link's +z (its -x for a rod along z); the radius is half the smaller of the other
    two extents. The centre must lie on the rod (a bent rod's does not)."""
    if not pieces:
        raise ObjectError(f"--link {link!r} has no collision geometry: nothing to fix a part to")
    every = np.vstack([p.bounds for p in pieces])
    lo, hi = every.min(axis=0), every.max(axis=0)
    extent, centre = hi - lo, 0.5 * (lo + hi)
    along = int(np.argmax(extent))
    radius = 0.5 * float(np.delete(extent, along).min())
    nearest = min(_distance(piece, centre) for piece in pieces)
    if nearest > ON_FACE_M:
        raise ObjectError(f"--rod: the centre of the bounds of link {link!r} is {nearest * 1e3:.0f} mm off its "
                          "geometry (a bent or split rod?): a rod site needs a straight rod")
    if 2.0 * (radius + MIN_WALL_M) > PrimitiveParams.WIDTH_M.low:
        raise ObjectError(f"--rod: link {link!r} is {2e3 * radius:.0f} mm thick across its length: too thick for a "
                          f"sleeve ({PrimitiveParams.WIDTH_M.low * 1e3:.0f} mm at the smallest); use --face")
    x_axis = np.eye(3)[along]
    z_axis = np.array([0.0, 0.0, 1.0]) if along != 2 else np.array([-1.0, 0.0, 0.0])
    rotation = np.column_stack([x_axis, np.cross(z_axis, x_axis), z_axis])
    return SiteFrame(xyz_m=_tuple(centre), rpy_rad=_tuple(Rotation.from_matrix(rotation).as_euler("xyz")),
                     site={"kind": "rod", "rod_radius_m": round(radius, 9), "rod_axis": "x"})


def _distance(piece: trimesh.Trimesh, point: np.ndarray) -> float:
    """From a point to a collision piece (0 inside it), metres."""
    if piece.is_watertight and piece.contains([point])[0]:
        return 0.0
    return float(trimesh.proximity.closest_point(piece, [point])[1][0])


def _tuple(values) -> tuple[float, ...]:
    return tuple(0.0 if abs(v) < 1e-12 else float(v) for v in values)
