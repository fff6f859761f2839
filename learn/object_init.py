"""`learn object init`: an object folder (object.json, the URDF and its meshes) from a user's URDF.

The pieces are pure functions of the parsed URDF: the link's collision geometry (`link_collision_meshes`),
the attachment frame of a face or a rod site on it (`face_site`, `rod_site`), the task state
(`task_state`), then `learn.object_layout.default_layout` places the object and the hand. `plan_object`
puts them together and `write_object_folder` writes the folder atomically (a temporary sibling folder
renamed onto the name; nothing is left behind on an error).

Frames and units (as `learn.objects`): metres and radians; the attachment frame is given in the attach
link's URDF frame, at every joint's position 0 (where the environment starts them). A face frame's z
axis is the face's outward normal, the face spans its x and y: on a vertical face (normal along the
link's x or y) y is the link's +z and x = y cross z (the drawer's front); on a horizontal face (normal
+-z) x is the link's +y and y = z cross x (the box's lid). A rod frame's x runs along the rod.
"""

from __future__ import annotations

import io
import math
import os
import shutil
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh
import yourdfpy
from scipy.spatial.transform import Rotation

from learn.atomic_files import write_json_atomic
from learn.design_params import HandleParams, PrimitiveParams
from learn.mountability import MIN_WALL_M, mount_problem
from learn.object_layout import default_layout, lowest_point_m, site_poses_m
from learn.objects import ObjectError, Site

FACES = ("+x", "-x", "+y", "-y", "+z", "-z")
FACE_MARGIN_M = 0.005
"""kept free along each edge of a face: the usable extent is the face's less twice this"""
ON_FACE_M = 0.001
"""a collision surface's vertex this close to a face's plane lies on the face"""
TOLERANCE_FRACTION = 0.05
"""the default tolerance: this fraction of the target's range (from the start position 0) ..."""
MIN_TOLERANCE = {"m": 0.005, "rad": 0.02}
"""... and at least this"""
SMALLEST_DESIGN = PrimitiveParams(shape="cylinder", width_m=PrimitiveParams.WIDTH_M.low,
                                  length_m=PrimitiveParams.LENGTH_M.low)
"""a face that cannot carry this one (its flange and screws, `learn.mountability`) can carry no design"""
LARGEST_DESIGNS = (
    PrimitiveParams(shape="cuboid", width_m=PrimitiveParams.WIDTH_M.high, length_m=PrimitiveParams.LENGTH_M.high),
    HandleParams(r_major_m=HandleParams.R_MAJOR_M.high, r_minor_m=HandleParams.R_MINOR_M.high),
)
"""a face that carries these carries every primitive and handle design"""
MESH_DIR = "meshes"
SUPPORTED_JOINTS = ("revolute", "prismatic")


@dataclass(frozen=True)
class UrdfSource:
    """A parsed URDF: its XML tree (what is copied, with mesh names rewritten), the model yourdfpy makes
    of it, and the mesh files it names (the name as written -> the file on disk)."""

    path: Path
    root: ElementTree.Element
    robot: yourdfpy.URDF
    mesh_files: dict[str, Path]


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


@dataclass(frozen=True)
class ObjectPlan:
    """Everything `write_object_folder` writes: object.json's content, the URDF's XML and the mesh files
    to copy (name inside the folder -> source file)."""

    meta: dict
    urdf_name: str
    urdf_xml: bytes
    mesh_copies: dict[str, Path]
    notes: tuple[str, ...]


def read_urdf(path: Path, flip_joint: str | None = None) -> UrdfSource:
    """Parse a URDF strictly (a broken file is an error, not a guess) and find its mesh files.

    `flip_joint`: reverse that joint's axis and limits (`flip_joint_axis`) before the model is built."""
    path = Path(path)
    if not path.is_file():
        raise ObjectError(f"URDF {path} does not exist")
    try:
        root = ElementTree.fromstring(path.read_bytes())
    except (OSError, ElementTree.ParseError) as exc:
        raise ObjectError(f"URDF {path} does not parse: {exc}") from None
    if root.tag != "robot":
        raise ObjectError(f"URDF {path} does not parse: its root element is <{root.tag}>, not <robot>")
    if flip_joint is not None:
        flip_joint_axis(root, flip_joint)
    mesh_files = {}
    for mesh in root.iter("mesh"):
        name = mesh.get("filename", "")
        mesh_files[name] = _mesh_file(path, name)
    try:
        robot = yourdfpy.URDF.load(io.BytesIO(ElementTree.tostring(root)), build_scene_graph=True,
                                   load_meshes=False)
    except (ValueError, KeyError, IndexError, TypeError, AttributeError) as exc:
        raise ObjectError(f"URDF {path} does not parse as a robot description: {exc}") from None
    return UrdfSource(path=path, root=root, robot=robot, mesh_files=mesh_files)


def _mesh_file(urdf_path: Path, name: str) -> Path:
    if name.startswith("package://"):
        raise ObjectError(f"URDF {urdf_path}: mesh {name!r} is a ROS package path; write it as a path relative to "
                          "the URDF's folder")
    file = Path(name.removeprefix("file://")).expanduser()
    file = file if file.is_absolute() else urdf_path.parent / file
    if not name or not file.is_file():
        raise ObjectError(f"URDF {urdf_path}: mesh file {name!r} is missing (looked for {file})")
    return file


def flip_joint_axis(root: ElementTree.Element, joint_name: str) -> None:
    """Reverse a joint's direction in the XML tree: its axis, limits and soft limits negated, and the
    multiplier of every joint that mimics it. The object moves as before; only the joint's sign changes."""
    joint = next((j for j in root.findall("joint") if j.get("name") == joint_name), None)
    if joint is None:
        return  # `task_joint` names the missing joint
    axis = joint.find("axis")
    if axis is None:
        axis = ElementTree.SubElement(joint, "axis", xyz="1 0 0")  # the URDF default
    axis.set("xyz", " ".join(_number(-float(v)) for v in axis.get("xyz", "1 0 0").split()))
    for element, lower, upper in (("limit", "lower", "upper"), ("safety_controller", "soft_lower_limit",
                                                                 "soft_upper_limit")):
        node = joint.find(element)
        if node is not None:
            lo, hi = float(node.get(lower, 0.0)), float(node.get(upper, 0.0))
            node.set(lower, _number(-hi))
            node.set(upper, _number(-lo))
    for other in root.findall("joint"):
        mimic = other.find("mimic")
        if mimic is not None and mimic.get("joint") == joint_name:
            mimic.set("multiplier", _number(-float(mimic.get("multiplier", 1.0))))


def _number(value: float) -> str:
    return repr(0.0 if value == 0 else float(value))


def _names(names) -> str:
    return ", ".join(sorted(names)) or "none"


def check_link(source: UrdfSource, link: str) -> None:
    if link not in source.robot.link_map:
        raise ObjectError(f"--link {link!r} is not a link of {source.path.name}; it has: "
                          f"{_names(source.robot.link_map)}")


def task_joint(source: UrdfSource, joint: str, link: str) -> yourdfpy.Joint:
    """The task's joint, checked: revolute or prismatic with limits around 0, and moving `link`."""
    joints = source.robot.joint_map
    if joint not in joints:
        moving = [n for n, j in joints.items() if j.type != "fixed"]
        raise ObjectError(f"--joint {joint!r} is not a joint of {source.path.name}; its moving joints: "
                          f"{_names(moving)}")
    spec = joints[joint]
    if spec.type == "continuous":
        raise ObjectError(f"--joint {joint!r} is continuous (no limits): the task needs a range; make it "
                          "revolute with <limit lower=... upper=...>")
    if spec.type not in SUPPORTED_JOINTS:
        raise ObjectError(f"--joint {joint!r} is {spec.type}: the task moves a revolute or prismatic joint")
    if spec.limit is None or spec.limit.lower is None or spec.limit.upper is None:
        raise ObjectError(f"--joint {joint!r} has no <limit lower=... upper=...>: the task needs a range")
    lower, upper = float(spec.limit.lower), float(spec.limit.upper)
    if not lower <= 0.0 <= upper:
        raise ObjectError(f"--joint {joint!r}: its limits [{lower:g}, {upper:g}] do not include 0, where the "
                          "environment starts every moving joint")
    if joint not in _joints_above(source.robot, link):
        raise ObjectError(f"--joint {joint!r} does not move link {link!r} (it is not between the link and the "
                          f"base {source.robot.base_link!r})")
    return spec


def _joints_above(robot: yourdfpy.URDF, link: str) -> list[str]:
    """The joints from `link` up to the base."""
    parent_joint = {j.child: j for j in robot.joint_map.values()}
    out = []
    while link in parent_joint and len(out) <= len(parent_joint):
        out.append(parent_joint[link].name)
        link = parent_joint[link].parent
    return out


def task_state(joint: yourdfpy.Joint, target: float, tolerance: float | None, flipped: bool) -> dict:
    """object.json's "state" entry. The state grows from 0 toward the target (`learn.envs`): a target
    below 0 is refused with the way out (`--flip-axis`, which reverses the joint in the copy)."""
    unit = "m" if joint.type == "prismatic" else "rad"
    lower, upper = float(joint.limit.lower), float(joint.limit.upper)
    if not math.isfinite(target) or target == 0.0:
        raise ObjectError(f"--target must be a finite number other than 0 (the joint's start), got {target:g}")
    if target < 0:
        hint = ("flip the joint's <axis> in your URDF" if flipped else
                f"give --target {-target:g} with --flip-axis (the copied URDF then has the axis and limits of "
                f"joint {joint.name!r} reversed), or flip the joint's <axis> in your URDF")
        raise ObjectError(f"--target {target:g} {unit} is below the start position 0 of joint {joint.name!r}: the "
                          f"task state must grow from 0 toward its target; {hint}")
    if target > upper:
        raise ObjectError(f"--target {target:g} {unit} is outside the limits of joint {joint.name!r}: "
                          f"[{lower:g}, {upper:g}] {unit}")
    if tolerance is None:
        tolerance = max(TOLERANCE_FRACTION * target, MIN_TOLERANCE[unit])
    if not (math.isfinite(tolerance) and 0.0 < tolerance < target):
        raise ObjectError(f"--tolerance must be > 0 and below the target {target:g} {unit}, got {tolerance:g}")
    return {"kind": "joint", "joint": joint.name, "target": float(target), "tolerance": round(float(tolerance), 9),
            "unit": unit}


def geometry_mesh(geometry: yourdfpy.Geometry, mesh_files: dict[str, Path]) -> trimesh.Trimesh | None:
    """A URDF geometry as a mesh in its element's frame (metres); None for a geometry without volume."""
    if geometry.box is not None:
        return trimesh.creation.box(extents=geometry.box.size)
    if geometry.cylinder is not None:
        return trimesh.creation.cylinder(radius=geometry.cylinder.radius, height=geometry.cylinder.length,
                                         sections=32)
    if geometry.sphere is not None:
        return trimesh.creation.icosphere(subdivisions=2, radius=geometry.sphere.radius)
    if geometry.mesh is not None:
        file = mesh_files[geometry.mesh.filename]
        try:
            mesh = trimesh.load(file, force="mesh")
        except (ValueError, OSError, KeyError, IndexError) as exc:
            raise ObjectError(f"mesh file {file} does not load: {exc}") from None
        if not isinstance(mesh, trimesh.Trimesh) or len(mesh.vertices) == 0:
            raise ObjectError(f"mesh file {file} holds no triangles")
        scale = geometry.mesh.scale
        if scale is not None:
            mesh.apply_scale(np.broadcast_to(np.asarray(scale, dtype=float), (3,)))
        return mesh
    return None


def link_collision_meshes(source: UrdfSource, link: str) -> list[trimesh.Trimesh]:
    """The link's collision pieces as meshes in the link's frame (metres)."""
    pieces = []
    for collision in source.robot.link_map[link].collisions:
        mesh = geometry_mesh(collision.geometry, source.mesh_files)
        if mesh is not None:
            mesh.apply_transform(collision.origin if collision.origin is not None else np.eye(4))
            pieces.append(mesh)
    return pieces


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


def plan_object(urdf: Path, name: str, link: str, face: str | None, joint: str, target: float,
                tolerance: float | None = None, floating: bool = False, flip_axis: bool = False) -> ObjectPlan:
    """The object folder for a URDF, its site on `link` (`face`: one of FACES, or None for a rod) and its
    task (moving `joint` from 0 to `target`), checked; nothing is written."""
    if face is not None and face not in FACES:
        raise ObjectError(f"--face must be one of {list(FACES)}, got {face!r}")
    source = read_urdf(urdf, flip_joint=joint if flip_axis else None)
    check_link(source, link)
    joint_spec = task_joint(source, joint, link)
    state = task_state(joint_spec, target, tolerance, flipped=flip_axis)
    pieces = link_collision_meshes(source, link)
    frame = face_site(pieces, face, link) if face is not None else rod_site(pieces, link)
    values = np.linspace(0.0, state["target"], 21)
    poses = site_poses_m(source.robot, link, frame.transform(), joint, values)
    all_pieces = {name_: link_collision_meshes(source, name_) for name_ in source.robot.link_map}
    layout = default_layout(poses, frame.site["kind"], face, lowest_point_m(source.robot, all_pieces))
    urdf_name = source.path.name
    mesh_copies = _rename_meshes(source)
    meta = {
        "name": name,
        "urdf": urdf_name,
        "fixed_base": not floating,
        "self_collision": False,
        "attach_link": link,
        "attach_frame": {"xyz_m": list(frame.xyz_m), "rpy_rad": list(frame.rpy_rad)},
        "site": frame.site,
        "state": state,
        "layout": layout,
    }
    xml = ElementTree.tostring(source.root, encoding="utf-8", xml_declaration=True)
    flipped = (f"the axis and limits of joint {joint!r} are reversed in the copied URDF",) if flip_axis else ()
    notes = frame.notes + flipped
    return ObjectPlan(meta=meta, urdf_name=urdf_name, urdf_xml=xml, mesh_copies=mesh_copies, notes=notes)


def _rename_meshes(source: UrdfSource) -> dict[str, Path]:
    """Point every <mesh> of the XML tree at a copy under MESH_DIR; returns copy name -> source file."""
    copies: dict[str, Path] = {}
    by_source: dict[Path, str] = {}
    for mesh in source.root.iter("mesh"):
        file = source.mesh_files[mesh.get("filename", "")].resolve()
        if file not in by_source:
            stem, suffix, n = file.stem, file.suffix, 0
            candidate = f"{MESH_DIR}/{file.name}"
            while candidate in copies:
                n += 1
                candidate = f"{MESH_DIR}/{stem}_{n}{suffix}"
            by_source[file] = candidate
            copies[candidate] = file
        mesh.set("filename", by_source[file])
    return copies


def write_object_folder(plan: ObjectPlan, out: Path, force: bool = False) -> Path:
    """Write the folder: into a temporary sibling, then renamed onto `out` (replacing it if `force`)."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ObjectError(f"--out {out} exists and is not a folder")
    if out.is_dir() and any(out.iterdir()) and not force:
        raise ObjectError(f"--out {out} exists and is not empty: pass --force to replace it")
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.tmp{os.getpid()}")
    shutil.rmtree(tmp, ignore_errors=True)  # a killed run's
    tmp.mkdir()
    old = None
    try:
        (tmp / plan.urdf_name).write_bytes(plan.urdf_xml)
        for name, file in plan.mesh_copies.items():
            (tmp / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(file, tmp / name)
        write_json_atomic(tmp / "object.json", plan.meta)
        if out.exists():
            old = out.with_name(f"{tmp.name}.old")
            os.replace(out, old)
        os.replace(tmp, out)
    except BaseException:
        if old is not None and not out.exists():
            os.replace(old, out)
            old = None
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    finally:
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    return out
