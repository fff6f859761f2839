"""Procedural articulated objects: the bucket, the drawer cabinet and the box, as URDF files.

PartNet-Mobility cannot be fetched here, so each object is built from a few real-world dimensions
(metres, kilograms) kept in the dataclasses below. Every collision part is an exact box or cylinder,
so moving links are unions of convex pieces, as PyBullet needs; the URDF is written by yourdfpy
(`learn.sim.adapted_urdf.write_robot_urdf`, the project's one URDF writer). Next to each URDF an `object.json`
names the link the adaptation attaches to, the attachment frame on it, the site geometry and the
task's target state; `learn.objects.catalogue` reads it.

Regenerate with `python -m learn.object_kit.build_builtin` (a test checks the committed files are current).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh
import yourdfpy
from scipy.spatial.transform import Rotation

from learn.objects.catalogue import DOWN_FINGERS_X, DOWN_FINGERS_Y, PITCHED_45
from learn.objects.folders import OBJECTS_DIR
from learn.sim.adapted_urdf import write_robot_urdf


@dataclass
class Part:
    """A collision and visual primitive: a box (size = full extents) or a cylinder (radius, length, axis z)."""

    kind: str
    size: tuple[float, ...]
    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)
    collide: bool = True

    def volume(self) -> float:
        if self.kind == "box":
            return float(np.prod(self.size))
        r, length = self.size
        return math.pi * r * r * length

    def inertia_about_centre(self, mass: float) -> np.ndarray:
        """Closed form, rotated into the link frame; tests/test_objects.py checks it against trimesh's
        mass properties of the same primitive (agreement to round-off; these bits are the ones the
        committed URDFs, and so the campaign's physics, hold)."""
        if self.kind == "box":
            x, y, z = self.size
            local = mass / 12.0 * np.diag([y * y + z * z, x * x + z * z, x * x + y * y])
        else:
            r, h = self.size
            i_xy = mass * (3 * r * r + h * h) / 12.0
            local = np.diag([i_xy, i_xy, mass * r * r / 2.0])
        rot = Rotation.from_euler("xyz", self.rpy).as_matrix()
        return rot @ local @ rot.T

    def geometry(self) -> yourdfpy.Geometry:
        if self.kind == "box":
            return yourdfpy.Geometry(box=yourdfpy.Box(size=_rounded(self.size)))
        radius, length = _rounded(self.size)
        return yourdfpy.Geometry(cylinder=yourdfpy.Cylinder(radius=float(radius), length=float(length)))


@dataclass
class Link:
    name: str
    mass_kg: float
    parts: list[Part]
    rgba: tuple[float, float, float, float]


@dataclass
class Joint:
    name: str
    kind: str  # revolute | prismatic | fixed
    parent: str
    child: str
    xyz: tuple[float, float, float]
    axis: tuple[float, float, float] = (0.0, 0.0, 1.0)
    limits: tuple[float, float] = (0.0, 0.0)
    damping: float = 0.0
    friction: float = 0.0
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)
    effort: float = 100.0


def link_inertial(link: Link) -> tuple[np.ndarray, np.ndarray]:
    """Centre of mass and inertia tensor (about it) of the link's colliding parts, the mass spread by
    volume; parts that overlap (the bucket's wall segments, by 8 %) count their overlap twice."""
    solid = [p for p in link.parts if p.collide] or link.parts
    volumes = np.array([p.volume() for p in solid])
    masses = link.mass_kg * volumes / volumes.sum()
    centres = np.array([p.xyz for p in solid])
    com = (masses[:, None] * centres).sum(axis=0) / link.mass_kg
    inertia = np.zeros((3, 3))
    for part, m, c in zip(solid, masses, centres, strict=True):
        d = c - com  # the parallel-axis theorem, to the link's centre of mass
        inertia += part.inertia_about_centre(m) + m * (d @ d * np.eye(3) - np.outer(d, d))
    return com, inertia


def _origin(xyz, rpy) -> np.ndarray:
    """The 4 x 4 pose yourdfpy makes of an origin's text (every URDF the environments load was parsed
    by it, so the objects' poses are the bits they always were)."""
    return trimesh.transformations.compose_matrix(translate=_rounded(xyz), angles=_rounded(rpy))


def _rounded(values) -> np.ndarray:
    """Six significant digits: the committed URDFs (and the runs trained on them) hold these values."""
    return np.array([float(f"{v:.6g}") for v in np.ravel(values)]).reshape(np.shape(values))


def _inertial(link: Link) -> yourdfpy.Inertial:
    com, inertia = link_inertial(link)
    return yourdfpy.Inertial(origin=_origin(com, (0, 0, 0)), mass=float(_rounded(link.mass_kg)),
                             inertia=_rounded(inertia))


def _link(link: Link) -> yourdfpy.Link:
    colour = yourdfpy.Material(name=f"{link.name}_colour", color=yourdfpy.Color(rgba=_rounded(link.rgba)))
    return yourdfpy.Link(
        name=link.name, inertial=_inertial(link),
        visuals=[yourdfpy.Visual(name=None, origin=_origin(p.xyz, p.rpy), geometry=p.geometry(), material=colour)
                 for p in link.parts],
        collisions=[yourdfpy.Collision(name=None, origin=_origin(p.xyz, p.rpy), geometry=p.geometry())
                    for p in link.parts if p.collide],
    )


def _joint(joint: Joint) -> yourdfpy.Joint:
    moving = joint.kind != "fixed"
    return yourdfpy.Joint(
        name=joint.name, type=joint.kind, parent=joint.parent, child=joint.child,
        origin=_origin(joint.xyz, joint.rpy),
        axis=_rounded(joint.axis) if moving else None,
        limit=yourdfpy.Limit(effort=float(_rounded(joint.effort)), velocity=3.0,
                             lower=float(_rounded(joint.limits[0])), upper=float(_rounded(joint.limits[1])))
        if moving else None,
        dynamics=yourdfpy.Dynamics(damping=float(_rounded(joint.damping)), friction=float(_rounded(joint.friction)))
        if moving else None,
    )


def urdf_robot(name: str, links: list[Link], joints: list[Joint]) -> yourdfpy.Robot:
    return yourdfpy.Robot(name=name, links=[_link(link) for link in links], joints=[_joint(j) for j in joints])


def frame_rpy(x_axis, z_axis) -> list[float]:
    """Roll-pitch-yaw (rad, URDF convention) of the frame whose x and z axes are given."""
    x, z = np.asarray(x_axis, float), np.asarray(z_axis, float)
    y = np.cross(z, x)
    return [float(v) for v in Rotation.from_matrix(np.column_stack([x, y, z])).as_euler("xyz")]


# --------------------------------------------------------------------------------------------
# Bucket: 0.25 m across and tall, a 4 mm wire bail on two side pivots.


@dataclass
class BucketDims:
    radius_m: float = 0.125
    height_m: float = 0.25
    wall_m: float = 0.006
    bottom_m: float = 0.008
    wall_segments: int = 20
    mass_kg: float = 0.6
    pivot_height_m: float = 0.235
    bail_radius_m: float = 0.131  # pivot lugs stand 6 mm off the wall
    wire_radius_m: float = 0.002
    bail_fine_divisions: int = 13  # apex pieces are pi / this wide
    bail_apex_pieces: int = 3  # odd: a piece's middle at the apex
    bail_flank_pieces: int = 3  # per side, from pivot to the apex pieces
    bail_mass_kg: float = 0.05
    lift_m: float = 0.10  # success: bail apex this far above its upright height


def bail_piece_angles(d: BucketDims) -> list[tuple[float, float]]:
    """(from, to) angles (rad, 0 and pi at the pivots) of the bail's straight pieces: `bail_apex_pieces`
    fine ones of pi / `bail_fine_divisions` each around the apex, the rest of each side in
    `bail_flank_pieces` equal ones."""
    fine = math.pi / d.bail_fine_divisions
    apex_from = math.pi / 2 - d.bail_apex_pieces * fine / 2
    flank = apex_from / d.bail_flank_pieces if d.bail_flank_pieces else 0.0
    edges = [k * flank for k in range(d.bail_flank_pieces)]
    edges += [apex_from + k * fine for k in range(d.bail_apex_pieces + 1)]
    edges += [math.pi - e for e in reversed(edges[:d.bail_flank_pieces])]
    return list(zip(edges[:-1], edges[1:], strict=True))


def _tangent_piece(d: BucketDims, phi_from: float, phi_to: float) -> Part:
    """A straight wire piece tangent to the bail's arc in the middle of [phi_from, phi_to], running to
    the rays at phi_from and phi_to, plus one wire radius at each end. Where pieces of different widths
    meet, their ends lie on the same ray at most 1.8 mm apart radially, well inside the 4 mm wire, so
    the wire stays closed."""
    middle = (phi_from + phi_to) / 2
    r = d.bail_radius_m
    # back = r tan(middle - phi_from), ahead = r tan(phi_to - middle); this longer form is the one the
    # committed URDF (and its training runs) came from, and keeps its last bits.
    back = r * math.tan((middle - (2 * phi_from - middle)) / 2) if phi_from > 1e-9 else r * math.tan(middle)
    ahead = (r * math.tan(((2 * phi_to - middle) - middle) / 2) if phi_to < math.pi - 1e-9
             else r * math.tan(math.pi - middle))
    tangent = np.array([-math.sin(middle), math.cos(middle)])  # (y, z) direction of growing phi
    centre = r * np.array([math.cos(middle), math.sin(middle)]) + tangent * (ahead - back) / 2
    return Part("cylinder", (d.wire_radius_m, back + ahead + 2 * d.wire_radius_m),
                (0.0, float(centre[0]), float(centre[1])), (middle, 0.0, 0.0))


def build_bucket(d: BucketDims) -> tuple[list[Link], list[Joint], dict]:
    parts = [Part("cylinder", (d.radius_m, d.bottom_m), (0, 0, d.bottom_m / 2))]
    seg_width = 2 * math.pi * d.radius_m / d.wall_segments * 1.08
    r_mid = d.radius_m - d.wall_m / 2
    # The wall stands on the bottom, not on the ground: only the bottom disk touches the floor.
    wall_h = d.height_m - d.bottom_m
    for k in range(d.wall_segments):
        a = 2 * math.pi * k / d.wall_segments
        parts.append(Part(
            "box", (d.wall_m, seg_width, wall_h),
            (r_mid * math.cos(a), r_mid * math.sin(a), d.bottom_m + wall_h / 2), (0, 0, a),
        ))
    for side in (-1, 1):  # pivot lugs, visual only so the bail's ends never rub on them
        parts.append(Part("box", (0.02, 0.006, 0.02), (0, side * (d.radius_m + 0.003), d.pivot_height_m),
                          collide=False))
    body = Link("bucket", d.mass_kg, parts, (0.25, 0.45, 0.8, 1.0))

    # The bail in its upright position lies in the link's y-z plane, pivots at y = +-R_b.
    # Straight pieces tangent to the arc: the wire never lies inside its arc (chords do, and hit the
    # wall early), and with an odd number of apex pieces the apex, the attachment site, is exact. Near
    # the apex, where a bare bail is grasped, pieces as short as 13 per half circle; coarser toward
    # the pivots, where the dropped bail only lies against the wall and each piece costs narrow-phase
    # pairs. Checked against a 60-piece wire (README): start angle and scripted grasps agree.
    bail_parts = []
    for phi_from, phi_to in bail_piece_angles(d):
        bail_parts.append(_tangent_piece(d, phi_from, phi_to))
    bail = Link("bail", d.bail_mass_kg, bail_parts, (0.6, 0.6, 0.6, 1.0))
    joint = Joint("bail_pivot", "revolute", "bucket", "bail", (0, 0, d.pivot_height_m), (0, 1, 0),
                  (-1.92, 1.92), damping=0.01)
    meta = {
        "name": "bucket",
        "fixed_base": False,
        "self_collision": True,
        "attach_link": "bail",
        "attach_frame": {"xyz_m": [0.0, 0.0, d.bail_radius_m], "rpy_rad": frame_rpy((0, 1, 0), (0, 0, 1))},
        "site": {"kind": "rod", "rod_radius_m": d.wire_radius_m, "rod_axis": "x"},
        "state": {
            "kind": "point_height", "link": "bail", "point_m": [0.0, 0.0, d.bail_radius_m],
            "target": d.pivot_height_m + d.bail_radius_m + d.lift_m, "tolerance": 0.01,
            "unit": "m",
            # Lifted by its handle: the bucket hangs from a near-upright bail (a rim grasp lifts it
            # too, with the bail dangling, and does not count).
            "upright_joint": "bail_pivot", "upright_tolerance_rad": 0.35,
        },
        # The bail starts dropped toward the robot (-x), resting on the bucket wall.
        "rest_joint": {"name": "bail_pivot", "from_rad": -1.92, "to_rad": 0.0},
        "dims": vars(d),
    }
    return [body, bail], [joint], meta


# --------------------------------------------------------------------------------------------
# Drawer: a cabinet with a flush, handle-less drawer front and 2.5 mm gaps.


@dataclass
class DrawerDims:
    width_m: float = 0.45  # along y
    depth_m: float = 0.40  # along x; the front faces -x
    height_m: float = 0.36
    panel_m: float = 0.015
    opening_bottom_m: float = 0.215
    opening_top_m: float = 0.345
    gap_m: float = 0.0025
    front_thickness_m: float = 0.02
    tray_depth_m: float = 0.34
    drawer_mass_kg: float = 1.0
    open_m: float = 0.15
    travel_m: float = 0.30


def build_drawer(d: DrawerDims) -> tuple[list[Link], list[Joint], dict]:
    hx, hy, p = d.depth_m / 2, d.width_m / 2, d.panel_m
    inner_w = d.width_m - 2 * p
    cab = [
        Part("box", (d.depth_m, p, d.height_m), (0, -hy + p / 2, d.height_m / 2)),
        Part("box", (d.depth_m, p, d.height_m), (0, hy - p / 2, d.height_m / 2)),
        Part("box", (p, inner_w, d.height_m), (hx - p / 2, 0, d.height_m / 2)),  # back
        Part("box", (d.depth_m, inner_w, d.height_m - d.opening_top_m), (0, 0, (d.height_m + d.opening_top_m) / 2)),
        Part("box", (d.depth_m, inner_w, d.opening_bottom_m), (0, 0, d.opening_bottom_m / 2)),
    ]
    cabinet = Link("cabinet", 20.0, cab, (0.75, 0.65, 0.5, 1.0))

    front_h = d.opening_top_m - d.opening_bottom_m - 2 * d.gap_m
    front_w = inner_w - 2 * d.gap_m
    t, depth = d.front_thickness_m, d.tray_depth_m
    tray_h = front_h - 0.02
    wall = 0.008
    z_low = -front_h / 2 + 0.005  # tray floor just above the front's lower edge
    tray = [
        Part("box", (t, front_w, front_h), (0, 0, 0)),
        Part("box", (depth, front_w - 0.01, wall), (t / 2 + depth / 2, 0, z_low + wall / 2)),
        Part("box", (depth, wall, tray_h), (t / 2 + depth / 2, -(front_w - 0.01) / 2 + wall / 2, z_low + tray_h / 2)),
        Part("box", (depth, wall, tray_h), (t / 2 + depth / 2, (front_w - 0.01) / 2 - wall / 2, z_low + tray_h / 2)),
        Part("box", (wall, front_w - 0.01, tray_h), (t / 2 + depth - wall / 2, 0, z_low + tray_h / 2)),
    ]
    drawer = Link("drawer", d.drawer_mass_kg, tray, (0.85, 0.8, 0.7, 1.0))
    front_centre = (-hx + t / 2, 0.0, (d.opening_bottom_m + d.opening_top_m) / 2)
    joint = Joint("drawer_slide", "prismatic", "cabinet", "drawer", front_centre, (-1, 0, 0),
                  (0.0, d.travel_m), damping=5.0, friction=0.5)
    meta = {
        "name": "drawer",
        "fixed_base": True,
        "self_collision": False,
        "attach_link": "drawer",
        "attach_frame": {"xyz_m": [-t / 2, 0.0, 0.0], "rpy_rad": frame_rpy((0, -1, 0), (-1, 0, 0))},
        "site": {"kind": "face", "face_size_m": [front_w, front_h]},
        "state": {"kind": "joint", "joint": "drawer_slide", "target": d.open_m, "tolerance": 0.01, "unit": "m"},
        "dims": vars(d),
    }
    return [cabinet, drawer], [joint], meta


# --------------------------------------------------------------------------------------------
# Box: 0.20 x 0.15 x 0.10 m on a stand, a flush lid hinged at the back edge, no knob.


@dataclass
class BoxDims:
    width_m: float = 0.20  # along y, parallel to the hinge
    depth_m: float = 0.15  # along x; the front faces -x
    height_m: float = 0.10  # including the lid
    wall_m: float = 0.006
    lid_m: float = 0.01
    stand_m: float = 0.10
    lid_mass_kg: float = 0.15
    site_from_front_m: float = 0.035
    open_rad: float = math.pi / 2


def build_box(d: BoxDims) -> tuple[list[Link], list[Joint], dict]:
    hx, hy, w = d.depth_m / 2, d.width_m / 2, d.wall_m
    z0, wall_h = d.stand_m, d.height_m - d.lid_m
    zc = z0 + wall_h / 2
    body = [
        Part("box", (d.depth_m + 0.02, d.width_m + 0.02, d.stand_m), (0, 0, d.stand_m / 2)),
        Part("box", (w, d.width_m, wall_h), (-hx + w / 2, 0, zc)),
        Part("box", (w, d.width_m, wall_h), (hx - w / 2, 0, zc)),
        Part("box", (d.depth_m - 2 * w, w, wall_h), (0, -hy + w / 2, zc)),
        Part("box", (d.depth_m - 2 * w, w, wall_h), (0, hy - w / 2, zc)),
    ]
    box = Link("box", 5.0, body, (0.55, 0.4, 0.3, 1.0))
    lid = Link("lid", d.lid_mass_kg, [Part("box", (d.depth_m, d.width_m, d.lid_m), (-hx, 0, d.lid_m / 2))],
               (0.7, 0.55, 0.4, 1.0))
    hinge = Joint("lid_hinge", "revolute", "box", "lid", (hx, 0, z0 + wall_h), (0, 1, 0), (0.0, 1.9),
                  damping=0.05)
    meta = {
        "name": "box",
        "fixed_base": True,
        "self_collision": False,
        "attach_link": "lid",
        "attach_frame": {
            "xyz_m": [-d.depth_m + d.site_from_front_m, 0.0, d.lid_m],
            "rpy_rad": frame_rpy((0, 1, 0), (0, 0, 1)),
        },
        "site": {"kind": "face", "face_size_m": [d.width_m, 2 * d.site_from_front_m]},
        "state": {"kind": "joint", "joint": "lid_hinge", "target": d.open_rad, "tolerance": 0.05, "unit": "rad"},
        "dims": vars(d),
    }
    return [box, lid], [hinge], meta


BUILDERS = {"bucket": (build_bucket, BucketDims), "drawer": (build_drawer, DrawerDims), "box": (build_box, BoxDims)}


# Where each object stands in front of the robot (its base is the world origin) and where the hand
# starts: (object position, hand start position, hand start orientation xyzw).
LAYOUTS = {
    "bucket": ((0.68, 0.0, 0.0), (0.42, 0.0, 0.36), PITCHED_45),
    "drawer": ((0.82, 0.0, 0.0), (0.50, 0.0, 0.42), DOWN_FINGERS_Y),
    "box": ((0.62, 0.0, 0.0), (0.50, 0.0, 0.42), DOWN_FINGERS_X),
}


def with_layout(name: str, meta: dict, layout: tuple) -> dict:
    """The object description under `name` with its URDF's name and its layout (object position, hand
    start position and orientation), in the order object.json keeps."""
    object_xyz, ee_start, ee_xyzw = layout
    head = {"name": name, "fixed_base": meta["fixed_base"], "self_collision": meta["self_collision"]}
    tail = {key: value for key, value in meta.items() if key not in head}
    placed = {"object_xyz_m": list(object_xyz), "object_yaw_rad": 0.0, "ee_start_m": list(ee_start),
              "ee_start_xyzw": list(ee_xyzw)}
    return {**head, "urdf": f"{name}.urdf", **tail, "layout": placed}


def write_object_folder(name: str, built: tuple[list[Link], list[Joint], dict], layout: tuple,
                        out_dir: Path = OBJECTS_DIR) -> Path:
    """`out_dir/name/`: the URDF and object.json of a built object; returns the URDF's path."""
    links, joints, meta = built
    folder = out_dir / name
    folder.mkdir(parents=True, exist_ok=True)
    urdf_path = folder / f"{name}.urdf"
    write_robot_urdf(urdf_robot(name, links, joints), urdf_path)
    (folder / "object.json").write_text(json.dumps(with_layout(name, meta, layout), indent=2) + "\n")
    return urdf_path


def write_object(name: str, out_dir: Path = OBJECTS_DIR) -> Path:
    build, dims_cls = BUILDERS[name]
    return write_object_folder(name, build(dims_cls()), LAYOUTS[name], out_dir)


def main() -> None:
    for name in BUILDERS:
        print(write_object(name))


if __name__ == "__main__":
    main()
