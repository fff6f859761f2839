"""`learn object init`: an object folder (object.json, the URDF and its meshes) from a user's URDF.

The pieces are pure functions of the parsed URDF (`read_urdf`): the task joint and state (`task_joint`,
`task_state`), the site's attachment frame on the link's collision geometry (`learn.object_kit.site`), then
the layout that places the object and the hand (`learn.object_kit.layout`). `plan_object` puts them together
and `write_object_folder` writes the folder atomically (a temporary sibling folder renamed onto the
name; nothing is left behind on an error). The URDF is copied with every mesh it names (under
`meshes/`, the names rewritten), so the folder is portable.

Units (as `learn.objects.catalogue`): metres and radians; geometry at every joint's position 0, where the
environment starts them. `--flip-axis` reverses the task joint in the copy (`flip_joint_axis`).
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
import yourdfpy

from learn.common.atomic_files import write_json_atomic
from learn.common.names import FACES
from learn.object_kit.layout import default_layout, lowest_point_m, site_poses_m
from learn.object_kit.site import face_site, link_collision_meshes, rod_site
from learn.objects.catalogue import OBJECT_FILE, ObjectError

TOLERANCE_FRACTION = 0.05
"""the default tolerance: this fraction of the target's range (from the start position 0) ..."""
MIN_TOLERANCE = {"m": 0.005, "rad": 0.02}
"""... and at least this"""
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
    """object.json's "state" entry. The state grows from 0 toward the target (`learn.sim.envs`): a target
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
    pieces = link_collision_meshes(source.robot, link, source.mesh_files, source.path)
    frame = face_site(pieces, face, link) if face is not None else rod_site(pieces, link)
    values = np.linspace(0.0, state["target"], 21)
    poses = site_poses_m(source.robot, link, frame.transform(), joint, values)
    all_pieces = {other: link_collision_meshes(source.robot, other, source.mesh_files, source.path)
                  for other in source.robot.link_map}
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
    massless = sorted(name_ for name_, link_ in source.robot.link_map.items()
                      if link_.inertial is None and (floating or name_ != source.robot.base_link))
    unweighed = (f"links without <inertial>, which PyBullet gives 1 kg: {', '.join(massless)}",) if massless else ()
    notes = frame.notes + flipped + unweighed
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


def check_out_folder(out: Path, force: bool = False) -> None:
    """Refuse to write onto a file, or onto a folder with something in it unless `force`."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ObjectError(f"--out {out} exists and is not a folder")
    if out.is_dir() and any(out.iterdir()) and not force:
        raise ObjectError(f"--out {out} exists and is not empty: pass --force to replace it")


def write_object_folder(plan: ObjectPlan, out: Path, force: bool = False) -> Path:
    """Write the folder: into a temporary sibling, then renamed onto `out` (the folder there, with
    `force`, is moved aside first and removed once the new one is in place; put back on an error)."""
    check_out_folder(out, force)
    target = Path(out).resolve()  # `--out .` has no name to put a sibling beside
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_name(f".{target.name}.tmp{os.getpid()}")
    aside = target.with_name(f".{target.name}.old{os.getpid()}")
    for leftover in (tmp, aside):  # a killed run's
        shutil.rmtree(leftover, ignore_errors=True)
    tmp.mkdir()
    moved_aside = False
    try:
        (tmp / plan.urdf_name).write_bytes(plan.urdf_xml)
        for name, file in plan.mesh_copies.items():
            (tmp / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(file, tmp / name)
        write_json_atomic(tmp / OBJECT_FILE, plan.meta)
        if target.exists():
            os.replace(target, aside)
            moved_aside = True
        os.replace(tmp, target)
        moved_aside = False
        shutil.rmtree(aside, ignore_errors=True)
    finally:
        if moved_aside:  # the new folder did not arrive: the old one goes back
            os.replace(aside, target)
        shutil.rmtree(tmp, ignore_errors=True)
    return Path(out)
