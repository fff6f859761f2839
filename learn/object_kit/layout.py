"""The default layout of a new object (`learn object init`): where it stands in front of the robot and
where the hand starts. The user may edit it in object.json afterwards; `learn object check` says whether
the Panda reaches the site.

World frame: the robot's base at the origin, +x ahead of it, +z up; metres and radians. The rule:
- yaw: a vertical face's outward normal points at the robot (world -x); a horizontal rod runs across
  the reach (world +-y); a horizontal face or a vertical rod keeps yaw 0;
- position: the box around the site's positions over the task motion (joint from 0 to the target) is
  centred SITE_AHEAD_M ahead of the robot at y = 0; the object's lowest point rests on the floor
  unless the site would leave SITE_Z_M, then the object is lifted (or lowered) just enough;
- hand start, gripper down: a vertical face's VERTICAL_OUT_M out along the normal and VERTICAL_UP_M
  above the site, the fingers closing along the face's x axis (across a knob, as the drawer's
  DOWN_FINGERS_Y); over a horizontal face or a rod HORIZONTAL_UP_M above the site and
  HORIZONTAL_TOWARD_M toward the robot, the fingers closing along the face's y axis (across a
  handle's bar, as the box's DOWN_FINGERS_X) or across the rod.
"""

from __future__ import annotations

import math

import numpy as np
import trimesh
import yourdfpy
from scipy.spatial.transform import Rotation

from learn.objects.catalogue import frame_quaternion

SITE_AHEAD_M = 0.575
SITE_Z_M = (0.08, 0.75)
VERTICAL_OUT_M = 0.10
VERTICAL_UP_M = 0.12
HORIZONTAL_UP_M = 0.15
HORIZONTAL_TOWARD_M = 0.05
IS_VERTICAL = 0.7
"""a direction whose z component exceeds this (in magnitude) counts as vertical"""


def site_poses_m(robot: yourdfpy.URDF, link: str, attach_transform: np.ndarray, joint: str,
                 values) -> np.ndarray:
    """(n, 4, 4) poses of the attachment frame in the object's base frame with `joint` at each of
    `values` (every other joint at 0). The model's configuration is back at 0 afterwards."""
    poses = []
    try:
        for value in values:
            robot.update_cfg({joint: float(value)})
            poses.append(robot.get_transform(frame_to=link, frame_from=robot.base_link) @ attach_transform)
    finally:
        robot.update_cfg(np.zeros(len(robot.actuated_joint_names)))
    return np.asarray(poses)


def lowest_point_m(robot: yourdfpy.URDF, pieces_by_link: dict[str, list[trimesh.Trimesh]]) -> float:
    """The lowest z of the collision geometry (each link's pieces in its own frame) in the base frame,
    every joint at 0; 0 for an object without collision geometry."""
    lowest = math.inf
    for link, pieces in pieces_by_link.items():
        to_base = robot.get_transform(frame_to=link, frame_from=robot.base_link)
        for piece in pieces:
            lowest = min(lowest, float(trimesh.transform_points(piece.vertices, to_base)[:, 2].min()))
    return 0.0 if lowest == math.inf else lowest


def default_layout(poses_m: np.ndarray, site_kind: str, face: str | None, lowest_m: float) -> dict:
    """object.json's "layout" entry for the site poses `poses_m` ((n, 4, 4), base frame, the first at the
    joint's start) of a face or rod site; `lowest_m`: the object's lowest point in its base frame."""
    from learn.sim.envs import WORKSPACE_M

    start = poses_m[0]
    normal, x_axis, y_axis = start[:3, 2], start[:3, 0], start[:3, 1]
    is_vertical_face = site_kind == "face" and abs(normal[2]) < IS_VERTICAL
    yaw = 0.0
    if is_vertical_face:
        yaw = _wrap(math.pi - math.atan2(normal[1], normal[0]))
    elif site_kind == "rod" and abs(x_axis[2]) < IS_VERTICAL:
        heading = math.atan2(x_axis[1], x_axis[0])
        yaw = min((_wrap(math.pi / 2 - heading), _wrap(-math.pi / 2 - heading)), key=abs)
    turn = Rotation.from_euler("z", yaw).as_matrix()
    path = poses_m[:, :3, 3] @ turn.T
    centre = 0.5 * (path.min(axis=0) + path.max(axis=0))
    z = -lowest_m
    low, high = path[:, 2].min() + z, path[:, 2].max() + z
    if low < SITE_Z_M[0]:
        z += SITE_Z_M[0] - low
    elif high > SITE_Z_M[1]:
        z -= high - SITE_Z_M[1]
    object_xyz = np.array([SITE_AHEAD_M - centre[0], -centre[1], z])
    site = path[0] + object_xyz
    up = np.array([0.0, 0.0, 1.0])
    toward_robot = -np.array([site[0], site[1], 0.0]) / max(np.hypot(site[0], site[1]), 1e-9)
    if is_vertical_face:
        ee = site + VERTICAL_OUT_M * (turn @ normal) + VERTICAL_UP_M * up
        closing = turn @ x_axis
    else:
        ee = site + HORIZONTAL_UP_M * up + HORIZONTAL_TOWARD_M * toward_robot
        closing = turn @ y_axis if site_kind == "face" else np.cross(up, turn @ x_axis)
    ee = np.clip(ee, WORKSPACE_M[0], WORKSPACE_M[1])
    return {
        "object_xyz_m": _rounded(object_xyz),
        "object_yaw_rad": 0.0 if abs(yaw) < 1e-12 else float(yaw),
        "ee_start_m": _rounded(ee),
        "ee_start_xyzw": [round(q, 12) + 0.0 for q in gripper_down_xyzw(closing)],
    }


def gripper_down_xyzw(closing) -> tuple[float, ...]:
    """The hand pointing straight down with its fingers closing along the horizontal part of `closing`
    (world y if it has none), signed as the built-in start poses (+y, else +x)."""
    c = np.array([closing[0], closing[1], 0.0])
    c = c / np.linalg.norm(c) if np.linalg.norm(c) > 1e-6 else np.array([0.0, 1.0, 0.0])
    if c[1] < -1e-9 or (abs(c[1]) <= 1e-9 and c[0] < 0):
        c = -c
    down = np.array([0.0, 0.0, -1.0])
    return frame_quaternion(np.cross(c, down), c, down)


def _wrap(angle: float) -> float:
    return math.atan2(math.sin(angle), math.cos(angle))


def _rounded(values) -> list[float]:
    """Millimetre-rounded, for a file people edit by hand."""
    return [round(float(v), 4) + 0.0 for v in values]
