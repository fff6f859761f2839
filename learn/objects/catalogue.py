"""Articulated objects as the environments see them: URDF, adaptation site, task state and layout.

An object is a folder holding `object.json` and the URDF it names (docs/reference.md has the format):
the built-in objects are the folders under `objects/` (written by `learn.object_kit.build_builtin`), a user's
own object is any such folder (`learn object init` makes one). `load_object(task)` takes a built-in
name or a folder's path and checks the description, so a hand-edited folder gets a one-line error
naming the field, from every command that reads it.

Frames: the attachment frame is given relative to the frame of `attach_link` (URDF link frame), in
metres and URDF roll-pitch-yaw radians; for a face its z axis is the face's outward normal and the
face spans its x and y. The layout places the object in the world (the robot's base is the origin)
and the hand at its start pose.
"""

from __future__ import annotations

import functools
import json
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from learn.common.folder_files import path_inside

# Naming and finding an object's folder needs no scipy, so it lives in learn.objects.folders (the command
# line's choices and messages import it); its names stay importable from here.
from learn.objects.folders import (  # noqa: F401 (re-exported)
    OBJECT_FILE,
    OBJECTS_DIR,
    ObjectError,
    is_builtin,
    object_folder,
    object_names,
    task_name,
)

TASKS = ("bucket", "drawer", "box")  # the paper's three objects (its campaign and figures)
SITE_KINDS = ("face", "rod")
STATE_KINDS = ("joint", "point_height")
NAME = re.compile(r"[A-Za-z0-9_]+")


@dataclass(frozen=True)
class Site:
    """Where the adaptation goes: a flat face (extent along the frame's x and y) or a thin rod along x."""

    kind: str  # "face" | "rod"
    face_size_m: tuple[float, float] | None = None
    rod_radius_m: float | None = None


@dataclass(frozen=True)
class TaskState:
    """The scalar task state and its target: a joint position, or the height of a point on a link.

    The state grows toward the target; the task is solved once it is within `tolerance` of it.
    """

    kind: str  # "joint" | "point_height"
    target: float
    tolerance: float
    unit: str
    joint: str | None = None
    link: str | None = None
    point_m: tuple[float, float, float] | None = None
    upright_joint: str | None = None  # success also needs this joint within the tolerance of 0
    upright_tolerance_rad: float | None = None


@dataclass(frozen=True)
class Layout:
    """Where the object stands in the world and where the hand starts (world frame, metres)."""

    object_xyz_m: tuple[float, float, float]
    ee_start_m: tuple[float, float, float]
    ee_start_xyzw: tuple[float, float, float, float]
    object_yaw_rad: float = 0.0

    @property
    def object_xyzw(self) -> tuple[float, float, float, float]:
        if self.object_yaw_rad == 0.0:
            return (0.0, 0.0, 0.0, 1.0)  # exactly: the built-in objects' episodes were simulated so
        half = self.object_yaw_rad / 2.0
        return (0.0, 0.0, math.sin(half), math.cos(half))


@dataclass(frozen=True)
class ObjectSpec:
    name: str
    urdf_path: Path
    fixed_base: bool
    self_collision: bool
    attach_link: str
    attach_xyz_m: tuple[float, float, float]
    attach_rpy_rad: tuple[float, float, float]
    site: Site
    state: TaskState
    rest_joint: dict | None
    dims: dict
    layout: Layout
    moving_joints: tuple[str, ...]
    """the URDF's non-fixed joints, in file order (the observation holds their positions and velocities)"""

    @property
    def folder(self) -> Path:
        return self.urdf_path.parent

    def attach_transform(self) -> np.ndarray:
        """4 x 4 pose of the attachment frame in the attach link's frame (metres)."""
        return pose_matrix(self.attach_xyz_m, self.attach_rpy_rad)


def pose_matrix(xyz_m, rpy_rad) -> np.ndarray:
    """4 x 4 transform from a position (metres) and URDF roll-pitch-yaw (radians)."""
    transform = np.eye(4)
    transform[:3, :3] = Rotation.from_euler("xyz", rpy_rad).as_matrix()
    transform[:3, 3] = xyz_m
    return transform


def frame_quaternion(x_axis, y_axis, z_axis) -> tuple[float, ...]:
    """The xyzw quaternion of the frame whose axes are the given world directions."""
    return tuple(float(q) for q in Rotation.from_matrix(np.column_stack([x_axis, y_axis, z_axis])).as_quat())


# Hand start orientations (the Panda's IK is exact for these over the workspace): from above with
# the fingers closing along x (box lid) or along y (drawer knob), and pitched 45 deg down toward
# the bucket so that one finger can reach behind the dropped bail.
_S = math.sqrt(0.5)
DOWN_FINGERS_X = frame_quaternion((0, 1, 0), (1, 0, 0), (0, 0, -1))
DOWN_FINGERS_Y = frame_quaternion((-1, 0, 0), (0, 1, 0), (0, 0, -1))
PITCHED_45 = frame_quaternion((0, -1, 0), (-_S, 0, -_S), (_S, 0, -_S))


def task_label(task: str) -> str:
    """The object's short name, as run names and tables give it: a built-in name as it is, a folder's
    object.json `name`."""
    return str(task) if is_builtin(task) else load_object(task).name


def load_object(task: str) -> ObjectSpec:
    """The checked description of a built-in object or an object folder (cached per file version)."""
    folder = object_folder(task)
    meta_path = folder / OBJECT_FILE
    urdf_hint = _read_meta(meta_path).get("urdf", f"{folder.name}.urdf") if meta_path.is_file() else ""
    urdf_path = folder / str(urdf_hint)
    stamp = tuple(p.stat().st_mtime_ns if p.exists() else 0 for p in (meta_path, urdf_path))
    return _load(str(folder.resolve()), stamp)


@functools.lru_cache(maxsize=32)
def _load(folder_text: str, _stamp: tuple[int, ...]) -> ObjectSpec:
    folder = Path(folder_text)
    meta_path = folder / OBJECT_FILE
    meta = _read_meta(meta_path)
    fields = _Fields(meta, meta_path)
    urdf_path = path_inside(folder, fields.text("urdf", f"{folder.name}.urdf"), ObjectError, "urdf")
    links, joints = _urdf_names(urdf_path)
    attach_link = fields.name_in("attach_link", links, "link")
    frame = fields.table("attach_frame")
    site = _site(_Fields(fields.table("site"), meta_path, "site."))
    state = _state(_Fields(fields.table("state"), meta_path, "state."), links, joints)
    layout = _Fields(fields.table("layout"), meta_path, "layout.")
    rest = meta.get("rest_joint")
    if rest is not None and (not isinstance(rest, dict) or rest.get("name") not in joints):
        raise ObjectError(f"{meta_path}: rest_joint must name a moving joint of the URDF, one of {sorted(joints)}")
    name = fields.text("name")
    if not NAME.fullmatch(name):
        raise fields.error("name", f"{name!r} must be letters, digits and underscores (run names are built from it)")
    return ObjectSpec(
        name=name,
        urdf_path=urdf_path,
        fixed_base=fields.flag("fixed_base"),
        self_collision=fields.flag("self_collision"),
        attach_link=attach_link,
        attach_xyz_m=_Fields(frame, meta_path, "attach_frame.").vector("xyz_m", 3),
        attach_rpy_rad=_Fields(frame, meta_path, "attach_frame.").vector("rpy_rad", 3),
        site=site,
        state=state,
        rest_joint=rest,
        dims=meta.get("dims", {}),
        layout=Layout(
            object_xyz_m=layout.vector("object_xyz_m", 3),
            ee_start_m=layout.vector("ee_start_m", 3),
            ee_start_xyzw=_unit_quaternion(layout.vector("ee_start_xyzw", 4), meta_path),
            object_yaw_rad=layout.number("object_yaw_rad", default=0.0),
        ),
        moving_joints=tuple(name for name, (kind, _) in joints.items() if kind != "fixed"),
    )


def _read_meta(meta_path: Path) -> dict:
    try:
        meta = json.loads(meta_path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ObjectError(f"{meta_path} is not a readable object description (JSON): {exc}") from None
    if not isinstance(meta, dict):
        raise ObjectError(f"{meta_path} must hold a JSON object (a table of fields)")
    return meta


def _urdf_names(urdf_path: Path) -> tuple[set[str], dict[str, tuple[str, tuple[float, float] | None]]]:
    """The URDF's link names and its joints (type, limits) — read with the XML parser, which is cheap."""
    import xml.etree.ElementTree as ElementTree

    try:
        root = ElementTree.fromstring(urdf_path.read_bytes())
    except (OSError, ElementTree.ParseError) as exc:
        raise ObjectError(f"{urdf_path} does not load: it is not a readable URDF ({exc})") from None
    links = {link.get("name") for link in root.findall("link")}
    joints = {}
    for joint in root.findall("joint"):
        limit = joint.find("limit")
        bounds = None
        if limit is not None and limit.get("lower") is not None and limit.get("upper") is not None:
            bounds = (float(limit.get("lower")), float(limit.get("upper")))
        joints[joint.get("name")] = (joint.get("type"), bounds)
    return links, joints


def _site(fields: _Fields) -> Site:
    kind = fields.choice("kind", SITE_KINDS)
    if kind == "face":
        size = fields.vector("face_size_m", 2)
        if min(size) <= 0:
            raise fields.error("face_size_m", "must be two positive extents in metres")
        return Site(kind=kind, face_size_m=size)
    radius = fields.number("rod_radius_m")
    if radius <= 0:
        raise fields.error("rod_radius_m", "must be a positive radius in metres")
    return Site(kind=kind, rod_radius_m=radius)


def _state(fields: _Fields, links: set[str], joints: dict) -> TaskState:
    kind = fields.choice("kind", STATE_KINDS)
    target, tolerance = fields.number("target"), fields.number("tolerance")
    if tolerance <= 0:
        raise fields.error("tolerance", "must be > 0")
    common = dict(kind=kind, target=target, tolerance=tolerance, unit=fields.text("unit"))
    if kind == "joint":
        joint = fields.name_in("joint", {n for n, (t, _) in joints.items() if t != "fixed"}, "moving joint")
        limits = joints[joint][1]
        if target <= 0:
            raise fields.error("target", f"{target:g} must be > 0: every joint starts at 0 and the task moves it "
                                         "toward the target (flip the joint's axis in the URDF)")
        if limits is not None and not (limits[0] <= target <= limits[1]):
            raise fields.error("target", f"{target:g} is outside the joint's limits [{limits[0]:g}, {limits[1]:g}]")
        return TaskState(**common, joint=joint)
    upright = fields.raw.get("upright_joint")
    if upright is not None and upright not in joints:
        raise fields.error("upright_joint", f"{upright!r} is not a joint of the URDF; it has {sorted(joints)}")
    return TaskState(**common, link=fields.name_in("link", links, "link"), point_m=fields.vector("point_m", 3),
                     upright_joint=upright,
                     upright_tolerance_rad=fields.number("upright_tolerance_rad") if upright else None)


def _unit_quaternion(q: tuple[float, ...], meta_path: Path) -> tuple[float, ...]:
    if abs(math.sqrt(sum(v * v for v in q)) - 1.0) > 1e-6:
        raise ObjectError(f"{meta_path}: layout.ee_start_xyzw must be a unit quaternion (x, y, z, w)")
    return q


class _Fields:
    """Typed reads of an object.json table, each failure a one-line error naming the field."""

    def __init__(self, raw, path: Path, prefix: str = ""):
        if not isinstance(raw, dict):
            raise ObjectError(f"{path}: {prefix.rstrip('.')} must be a table of fields")
        self.raw, self.path, self.prefix = raw, path, prefix

    def error(self, key: str, problem: str) -> ObjectError:
        return ObjectError(f"{self.path}: {self.prefix}{key} {problem}")

    def _get(self, key: str, default=None):
        if key not in self.raw:
            if default is not None:
                return default
            raise self.error(key, "is missing")
        return self.raw[key]

    def table(self, key: str) -> dict:
        value = self._get(key)
        if not isinstance(value, dict):
            raise self.error(key, "must be a table of fields")
        return value

    def text(self, key: str, default: str | None = None) -> str:
        value = self._get(key, default)
        if not isinstance(value, str) or not value:
            raise self.error(key, "must be a non-empty string")
        return value

    def flag(self, key: str) -> bool:
        value = self._get(key)
        if not isinstance(value, bool):
            raise self.error(key, "must be true or false")
        return value

    def number(self, key: str, default: float | None = None) -> float:
        value = self._get(key, default)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise self.error(key, f"must be a finite number, got {value!r}")
        return float(value)

    def vector(self, key: str, n: int) -> tuple[float, ...]:
        value = self._get(key)
        if (not isinstance(value, list) or len(value) != n
                or not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value)):
            raise self.error(key, f"must be a list of {n} finite numbers, got {value!r}")
        return tuple(float(v) for v in value)

    def choice(self, key: str, choices: tuple[str, ...]) -> str:
        value = self._get(key)
        if value not in choices:
            raise self.error(key, f"must be one of {list(choices)}, got {value!r}")
        return value

    def name_in(self, key: str, names: set[str], what: str) -> str:
        value = self.text(key)
        if value not in names:
            raise self.error(key, f"{value!r} is not a {what} of the URDF; it has {sorted(n for n in names if n)}")
        return value
