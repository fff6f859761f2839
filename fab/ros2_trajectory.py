"""The Panda's trajectory as a ROS 2 `trajectory_msgs/JointTrajectory` (YAML), and that file read back.

The message holds points every 1 / `POINT_RATE_HZ` s, each an exact sample (positions, velocities,
accelerations) of the jerk-limited plan of `fab.trajectory`, plus its last sample. A ROS 2
joint_trajectory_controller given positions, velocities and accelerations interpolates between points
with quintic splines; `interpolate` does the same, so the checks (`check_message`) and the simulated
replay see the motion the controller would command, not the points alone. The trajectory starts and
ends at rest: the robot is moved to the first point first and stops at the last.

Units: rad, rad/s, rad/s^2, rad/s^3; time_from_start as {sec, nanosec}. The gripper is not part of the
message (JointTrajectory has no gripper): its commands are in trajectory_panda.json (`gripper_events`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .errors import FabError
from .printability import Check
from .trajectory import JointLimits, JointTrajectory, check_limits

ROS2_TRAJECTORY_FILE = "trajectory_panda_ros2.yaml"
JOINT_NAMES = tuple(f"panda_joint{j}" for j in range(1, 8))
POINT_RATE_HZ = 100.0
"""points per second in the message: the controller interpolates between points, so the plan's 1 kHz
samples would only make the file ten times larger (about 2 MB for 5 s)"""
CHECK_RATE_HZ = 1000.0
"""rate the interpolated motion is sampled at for the limit checks and the replay: the robot's 1 kHz"""
POSITION_TOLERANCE_RAD = 0.0
"""how far past libfranka's position limits the interpolated motion may pass: none. A quintic between
10 ms points strays a few microradians from the plan where that rides a limit (measured: 4e-6 rad on
joint 7); the plan keeps `fab.trajectory.POSITION_MARGIN_RAD` (1e-4 rad) inside them for that."""
REST_TOLERANCE = 1e-9
"""|velocity| (rad/s) and |acceleration| (rad/s^2) below which an end point counts as at rest"""


class Ros2TrajectoryError(FabError):
    """A ROS 2 trajectory file is missing, unreadable or not a Panda JointTrajectory."""


def to_message(plan: JointTrajectory, rate_hz: float = POINT_RATE_HZ) -> dict:
    """The JointTrajectory message (a dict, as ROS 2 YAML writes one) of `plan`, sampled at `rate_hz`."""
    step = max(1, int(round(1.0 / (rate_hz * float(np.median(np.diff(plan.t_s)))))))
    index = list(range(0, len(plan.t_s), step))
    last = len(plan.t_s) - 1
    if index[-1] != last:
        # The end replaces a grid point less than half a step before it: a quintic over a sliver of an
        # interval turns the points' rounding (1e-7 rad) into a jerk over the limit.
        if last - index[-1] < step / 2 and len(index) > 1:
            index.pop()
        index.append(last)
    points = [{
        "positions": [round(float(v), 7) for v in plan.q_rad[k]],
        "velocities": [round(float(v), 7) for v in plan.qd_rad_s[k]],
        "accelerations": [round(float(v), 6) for v in plan.qdd_rad_s2[k]],
        "effort": [],
        "time_from_start": _duration(float(plan.t_s[k])),
    } for k in index]
    return {"header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""},
            "joint_names": list(JOINT_NAMES), "points": points}


def _duration(t_s: float) -> dict:
    nanoseconds = int(round(t_s * 1e9))
    return {"sec": nanoseconds // 1_000_000_000, "nanosec": nanoseconds % 1_000_000_000}


def to_yaml(message: dict) -> str:
    """The message as YAML that `ros2 topic pub` and a launch file's parameter loader both read."""
    import yaml

    head = ("# trajectory_msgs/JointTrajectory for the Franka Panda (rad, rad/s, rad/s^2), written by fab verify.\n"
            "# Starts and ends at rest; move the robot to the first point before sending it.\n")
    return head + yaml.safe_dump(message, default_flow_style=None, sort_keys=False, width=200)


def read_message(path: Path) -> dict:
    """The message in `path`, checked to be a 7-joint Panda JointTrajectory with increasing times."""
    import yaml

    try:
        message = yaml.safe_load(Path(path).read_text())
    except OSError as exc:
        raise Ros2TrajectoryError(f"cannot read {path}: {exc.strerror or exc}") from None
    except yaml.YAMLError as exc:
        raise Ros2TrajectoryError(f"{path} is not YAML: {str(exc).splitlines()[0]}") from None
    if not isinstance(message, dict) or message.get("joint_names") != list(JOINT_NAMES):
        raise Ros2TrajectoryError(f"{path} is not a JointTrajectory of {', '.join(JOINT_NAMES)}")
    points = message.get("points")
    if not isinstance(points, list) or len(points) < 2:
        raise Ros2TrajectoryError(f"{path} has fewer than two points")
    for i, point in enumerate(points):
        fields = [point.get(k) if isinstance(point, dict) else None for k in ("positions", "velocities",
                                                                                 "accelerations")]
        if not all(isinstance(f, list) and len(f) == 7 for f in fields):
            raise Ros2TrajectoryError(f"{path}: point {i} needs 7 positions, velocities and accelerations")
    times = point_times_s(message)
    if np.any(np.diff(times) <= 0.0):
        raise Ros2TrajectoryError(f"{path}: time_from_start does not increase from point to point")
    return message


def point_times_s(message: dict) -> np.ndarray:
    stamps = [p["time_from_start"] for p in message["points"]]
    return np.array([float(s["sec"]) + float(s["nanosec"]) * 1e-9 for s in stamps])


def interpolate(message: dict, rate_hz: float = CHECK_RATE_HZ) -> tuple[np.ndarray, ...]:
    """Quintic Hermite interpolation between the points, as a joint_trajectory_controller does:
    t (n,), q, qd, qdd (n, 7) and the spline's own jerk (n, 7), sampled at `rate_hz`."""
    t_points = point_times_s(message)
    q, qd, qdd = (np.array([p[k] for p in message["points"]], dtype=float)
                  for k in ("positions", "velocities", "accelerations"))
    t = np.arange(t_points[0], t_points[-1], 1.0 / rate_hz)
    t = np.append(t, t_points[-1]) if t_points[-1] - t[-1] > 1e-9 else t
    i = np.clip(np.searchsorted(t_points, t, side="right") - 1, 0, len(t_points) - 2)
    h = (t_points[i + 1] - t_points[i])[:, None]
    s = (t - t_points[i])[:, None]
    c = _quintic_coefficients(q[i], qd[i], qdd[i], q[i + 1], qd[i + 1], qdd[i + 1], h)
    powers = np.stack([s ** k for k in range(6)])
    position = sum(c[k] * powers[k] for k in range(6))
    velocity = sum(k * c[k] * powers[k - 1] for k in range(1, 6))
    acceleration = sum(k * (k - 1) * c[k] * powers[k - 2] for k in range(2, 6))
    jerk = 6.0 * c[3] + 24.0 * c[4] * s + 60.0 * c[5] * s ** 2
    return t, position, velocity, acceleration, jerk


def _quintic_coefficients(q0, v0, a0, q1, v1, a1, h) -> list[np.ndarray]:
    """Coefficients c0..c5 of the quintic through (q0, v0, a0) at 0 and (q1, v1, a1) at h."""
    dq = q1 - q0
    c3 = (20 * dq - (8 * v1 + 12 * v0) * h - (3 * a0 - a1) * h ** 2) / (2 * h ** 3)
    c4 = (-30 * dq + (14 * v1 + 16 * v0) * h + (3 * a0 - 2 * a1) * h ** 2) / (2 * h ** 4)
    c5 = (12 * dq - 6 * (v1 + v0) * h - (a0 - a1) * h ** 2) / (2 * h ** 5)
    return [q0, v0, a0 / 2.0, c3, c4, c5]


def as_joint_trajectory(message: dict, gripper_events: list[dict], rate_hz: float = CHECK_RATE_HZ) -> JointTrajectory:
    """The motion the controller would command from `message`, with the gripper as `gripper_events` say."""
    t, q, qd, qdd, jerk = interpolate(message, rate_hz)
    closed = gripper_closed_at(t, gripper_events)
    widths = np.full(len(t), np.nan)  # the message holds no gripper width: the replay commands only grasp or open
    return JointTrajectory(t, q, qd, qdd, jerk[:-1], widths, closed, 1.0, np.diff(point_times_s(message)))


def gripper_events(plan: JointTrajectory) -> list[dict]:
    """The gripper commands of `plan`: the first at t = 0, then one at every change (grasp: close with force)."""
    closed = np.asarray(plan.gripper_closed, dtype=bool)
    changes = [0, *(np.flatnonzero(np.diff(closed)) + 1).tolist()]
    return [{"time_s": round(float(plan.t_s[k]), 4), "command": "grasp" if closed[k] else "open"} for k in changes]


def gripper_closed_at(t_s: np.ndarray, events: list[dict]) -> np.ndarray:
    """(n,) bool: the gripper command in force at each time (the last event at or before it)."""
    times = np.array([e["time_s"] for e in events], dtype=float)
    grasp = np.array([e["command"] == "grasp" for e in events], dtype=bool)
    index = np.clip(np.searchsorted(times, np.asarray(t_s) + 1e-9, side="right") - 1, 0, len(events) - 1)
    return grasp[index]


def check_message(message: dict, limits: JointLimits) -> list[Check]:
    """The limit checks of `fab.trajectory` on the interpolated motion, and rest at both ends."""
    t, q, qd, qdd, jerk = interpolate(message)
    sampled = JointTrajectory(t, q, qd, qdd, jerk, np.zeros(len(t)), np.zeros(len(t), bool), 1.0,
                              np.diff(point_times_s(message)))
    checks = check_limits(sampled, limits, POSITION_TOLERANCE_RAD)
    for name, point in (("start", message["points"][0]), ("end", message["points"][-1])):
        moving = max(max(abs(v) for v in point["velocities"]), max(abs(a) for a in point["accelerations"]))
        ok = moving <= REST_TOLERANCE
        checks.append(Check(f"{name}_at_rest", moving, REST_TOLERANCE, "rad/s, rad/s^2", "<=", ok,
                            where="" if ok else f"the trajectory does not {name} at rest (the robot would jerk)"))
    return checks
