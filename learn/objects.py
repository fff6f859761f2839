"""Articulated objects as the environments see them: URDF path, adaptation site and task state.

The numbers come from `objects/<name>/object.json`, written by `objects.build_objects` next to the
URDF, so dimensions live in one place. Frames: the attachment frame is given relative to the frame
of `attach_link` (URDF link frame), in metres and URDF roll-pitch-yaw radians.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

OBJECTS_DIR = Path(__file__).resolve().parent.parent / "objects"
TASKS = ("bucket", "drawer", "box")


class ObjectError(ValueError):
    """An unknown object or a broken object description."""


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

    def attach_transform(self) -> np.ndarray:
        """4 x 4 pose of the attachment frame in the attach link's frame (metres)."""
        return pose_matrix(self.attach_xyz_m, self.attach_rpy_rad)


def pose_matrix(xyz_m, rpy_rad) -> np.ndarray:
    """4 x 4 transform from a position (metres) and URDF roll-pitch-yaw (radians)."""
    transform = np.eye(4)
    transform[:3, :3] = Rotation.from_euler("xyz", rpy_rad).as_matrix()
    transform[:3, 3] = xyz_m
    return transform


def load_object(name: str) -> ObjectSpec:
    if name not in TASKS:
        raise ObjectError(f"unknown object/task {name!r}; choose one of {list(TASKS)}")
    folder = OBJECTS_DIR / name
    meta_path = folder / "object.json"
    if not meta_path.exists():
        raise ObjectError(f"{meta_path} is missing: run `python -m objects.build_objects`")
    meta = json.loads(meta_path.read_text())
    site = meta["site"]
    state = meta["state"]
    return ObjectSpec(
        name=name,
        urdf_path=folder / f"{name}.urdf",
        fixed_base=bool(meta["fixed_base"]),
        self_collision=bool(meta["self_collision"]),
        attach_link=meta["attach_link"],
        attach_xyz_m=tuple(meta["attach_frame"]["xyz_m"]),
        attach_rpy_rad=tuple(meta["attach_frame"]["rpy_rad"]),
        site=Site(
            kind=site["kind"],
            face_size_m=tuple(site["face_size_m"]) if "face_size_m" in site else None,
            rod_radius_m=site.get("rod_radius_m"),
        ),
        state=TaskState(
            kind=state["kind"], target=float(state["target"]), tolerance=float(state["tolerance"]),
            unit=state["unit"], joint=state.get("joint"), link=state.get("link"),
            point_m=tuple(state["point_m"]) if "point_m" in state else None,
            upright_joint=state.get("upright_joint"),
            upright_tolerance_rad=state.get("upright_tolerance_rad"),
        ),
        rest_joint=meta.get("rest_joint"),
        dims=meta["dims"],
    )
