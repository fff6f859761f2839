"""A small articulated object built of mesh files only: a cabinet whose door swings on a vertical hinge.

Many real URDFs (PartNet-Mobility and the like) give every visual and collision as an OBJ or STL
file; this one does the same, so that the code reading or rewriting an object's URDF is tested on
meshes. PyBullet collides with the convex hull of each collision OBJ, so the body is five convex
box-like pieces (two sides, back, top, bottom) and the door one thin slab. The body's OBJs are in
metres in the link frame; the door's is in millimetres, written with the URDF's `scale` and placed by a
collision origin, as CAD exports often are, so a reader that drops the scale or the origin shows.

Frames (metres, radians): the cabinet's base frame is on the floor under the body's centre, +x toward
its back, +z up; the front faces -x, toward the robot. The door's link frame is on the hinge line at
the door's back face, mid-height, on the body's -y edge: the door spans +y from it, and opening it
(the hinge turns about +z, 0 to 1.6 rad) swings the free edge toward the robot. The adaptation site
is on the door's outer face, nearer the free edge (where a handle goes), with the face convention of
`learn.objects.catalogue` (+z the outward normal, +y up).

Regenerate with `python tests/data/objects/build_mesh_cabinet.py` (tests/test_mesh_objects.py checks
the committed folder is current).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh
import yourdfpy

from learn.object_kit.build_builtin import frame_rpy
from learn.objects.catalogue import pose_matrix
from learn.sim.adapted_urdf import obj_text, write_robot_urdf
from learn.sim.envs import DOWN_FINGERS_Y

NAME = "mesh_cabinet"
HERE = Path(__file__).resolve().parent
M_TO_MM = 1000.0


@dataclass(frozen=True)
class CabinetDims:
    width_m: float = 0.40  # along y
    depth_m: float = 0.35  # along x
    height_m: float = 0.45
    panel_m: float = 0.015
    door_m: float = 0.018  # door thickness
    door_gap_m: float = 0.002  # between the door's back and the body's front, and at the door's sides
    door_margin_z_m: float = 0.003  # above and below the door
    body_mass_kg: float = 12.0
    door_mass_kg: float = 1.5
    hinge_damping: float = 0.2  # N m s / rad
    site_from_free_edge_m: float = 0.098
    site_height_m: float = 0.30  # above the floor
    site_margin_m: float = 0.01  # the usable face stops this far from the door's edges
    site_x_m: float = 0.585  # the site's distance in front of the robot (world x)


@dataclass(frozen=True)
class Piece:
    """One OBJ file: a box of `extents_m` centred at `centre_m` of its link frame."""

    name: str
    extents_m: tuple[float, float, float]
    centre_m: tuple[float, float, float]

    def mesh_m(self) -> trimesh.Trimesh:
        return trimesh.creation.box(extents=self.extents_m, transform=pose_matrix(self.centre_m, (0, 0, 0)))


def body_pieces(d: CabinetDims) -> list[Piece]:
    hx, hy, p, h = d.depth_m / 2, d.width_m / 2, d.panel_m, d.height_m
    inner_w = d.width_m - 2 * p
    return [
        Piece("body_left", (d.depth_m, p, h), (0.0, hy - p / 2, h / 2)),
        Piece("body_right", (d.depth_m, p, h), (0.0, -hy + p / 2, h / 2)),
        Piece("body_back", (p, inner_w, h), (hx - p / 2, 0.0, h / 2)),
        Piece("body_top", (d.depth_m - p, inner_w, p), (-p / 2, 0.0, h - p / 2)),
        Piece("body_bottom", (d.depth_m - p, inner_w, p), (-p / 2, 0.0, p / 2)),
    ]


def door_piece(d: CabinetDims) -> Piece:
    """The door slab in the door's link frame (hinge line, back face, mid-height)."""
    width = d.width_m - 2 * d.door_gap_m
    height = d.height_m - 2 * d.door_margin_z_m
    return Piece("door", (d.door_m, width, height), (-d.door_m / 2, d.door_gap_m + width / 2, 0.0))


def hinge_xyz_m(d: CabinetDims) -> tuple[float, float, float]:
    """The door frame in the cabinet's base frame."""
    return (-d.depth_m / 2 - d.door_gap_m, -d.width_m / 2, d.height_m / 2)


def _rounded(values, digits: int = 6) -> np.ndarray:
    """`digits` significant digits and nothing below 1e-9 (a sum's round-off, whose sign would flip
    between machines), so that the committed files do not change with the last bit of a sum."""
    return np.array([float(f"{round(v, 9) + 0.0:.{digits}g}") for v in np.ravel(values)]).reshape(np.shape(values))


def _inertial(meshes: list[trimesh.Trimesh], mass_kg: float) -> yourdfpy.Inertial:
    """The pieces (closed, not overlapping) as one solid of uniform density."""
    solid = trimesh.util.concatenate(meshes)
    solid.density = mass_kg / solid.volume
    return yourdfpy.Inertial(origin=pose_matrix(_rounded(solid.center_mass), (0, 0, 0)), mass=mass_kg,
                             inertia=_rounded(solid.moment_inertia))


def _mesh_geometry(filename: str, scale: float | None = None) -> yourdfpy.Geometry:
    return yourdfpy.Geometry(mesh=yourdfpy.Mesh(filename=filename, scale=scale))


def _material(name: str, rgba) -> yourdfpy.Material:
    return yourdfpy.Material(name=name, color=yourdfpy.Color(rgba=np.asarray(rgba, dtype=float)))


def cabinet_robot(d: CabinetDims) -> tuple[yourdfpy.Robot, dict[str, str]]:
    """The URDF's robot and the OBJ text of each file it names (relative to the URDF)."""
    files: dict[str, str] = {}
    body_visuals, body_collisions = [], []
    wood = _material("body_wood", (0.72, 0.58, 0.42, 1.0))
    for piece in body_pieces(d):
        filename = f"meshes/{piece.name}.obj"
        files[filename] = obj_text(piece.mesh_m())
        body_visuals.append(yourdfpy.Visual(name=piece.name, geometry=_mesh_geometry(filename), material=wood))
        body_collisions.append(yourdfpy.Collision(name=piece.name, geometry=_mesh_geometry(filename)))
    body = yourdfpy.Link(name="body", inertial=_inertial([p.mesh_m() for p in body_pieces(d)], d.body_mass_kg),
                         visuals=body_visuals, collisions=body_collisions)

    door = door_piece(d)
    filename = "meshes/door_mm.obj"
    files[filename] = obj_text(trimesh.creation.box(extents=np.asarray(door.extents_m) * M_TO_MM))
    origin = pose_matrix(door.centre_m, (0, 0, 0))
    scale = np.full(3, 1.0 / M_TO_MM)
    door_link = yourdfpy.Link(
        name="door", inertial=_inertial([door.mesh_m()], d.door_mass_kg),
        visuals=[yourdfpy.Visual(name="door", origin=origin, geometry=_mesh_geometry(filename, scale),
                                 material=_material("door_paint", (0.85, 0.82, 0.75, 1.0)))],
        collisions=[yourdfpy.Collision(name="door", origin=origin, geometry=_mesh_geometry(filename, scale))],
    )
    hinge = yourdfpy.Joint(
        name="door_hinge", type="revolute", parent="body", child="door", origin=pose_matrix(hinge_xyz_m(d), (0, 0, 0)),
        axis=np.array([0.0, 0.0, 1.0]), limit=yourdfpy.Limit(effort=50.0, velocity=3.0, lower=0.0, upper=1.6),
        dynamics=yourdfpy.Dynamics(damping=d.hinge_damping, friction=0.0),
    )
    return yourdfpy.Robot(name=NAME, links=[body, door_link], joints=[hinge]), files


def object_meta(d: CabinetDims) -> dict:
    """object.json: the site on the door's outer face near its free edge, the robot's start in front."""
    door = door_piece(d)
    free_edge_y = door.centre_m[1] + door.extents_m[1] / 2
    site_y = free_edge_y - d.site_from_free_edge_m
    site_z = d.site_height_m - d.height_m / 2
    half_w = min(site_y - d.door_gap_m, free_edge_y - site_y) - d.site_margin_m
    half_h = door.extents_m[2] / 2 - abs(site_z) - d.site_margin_m
    hinge = np.asarray(hinge_xyz_m(d))
    site_in_object = hinge + np.array([-d.door_m, site_y, site_z])
    object_xyz = np.array([d.site_x_m - site_in_object[0], -site_in_object[1], 0.0])
    site_world = object_xyz + site_in_object
    ee_start = site_world + np.array([-0.10, 0.0, 0.12])
    return {
        "name": NAME,
        "urdf": f"{NAME}.urdf",
        "fixed_base": True,
        "self_collision": False,
        "attach_link": "door",
        "attach_frame": {"xyz_m": _rounded([-d.door_m, site_y, site_z]).tolist(),
                         "rpy_rad": _rounded(frame_rpy((0, -1, 0), (-1, 0, 0)), 12).tolist()},
        "site": {"kind": "face", "face_size_m": _rounded([2 * half_w, 2 * half_h]).tolist()},
        "state": {"kind": "joint", "joint": "door_hinge", "target": 1.0, "tolerance": 0.05, "unit": "rad"},
        "layout": {"object_xyz_m": _rounded(object_xyz).tolist(), "object_yaw_rad": 0.0,
                   "ee_start_m": _rounded(ee_start).tolist(),
                   "ee_start_xyzw": _rounded(DOWN_FINGERS_Y, 12).tolist()},
    }


def write_mesh_cabinet(out_dir: Path = HERE, d: CabinetDims = CabinetDims()) -> Path:
    """Write `out_dir/mesh_cabinet/` (URDF, object.json, meshes/) and return the URDF's path."""
    folder = Path(out_dir) / NAME
    (folder / "meshes").mkdir(parents=True, exist_ok=True)
    robot, files = cabinet_robot(d)
    for filename, text in files.items():
        (folder / filename).write_text(text)
    urdf_path = write_robot_urdf(robot, folder / f"{NAME}.urdf")
    (folder / "object.json").write_text(json.dumps(object_meta(d), indent=2) + "\n")
    return urdf_path


if __name__ == "__main__":
    print(write_mesh_cabinet())
