"""The Panda's joint trajectory for the real robot: the verified rollout, time-parameterised with
Ruckig (jerk-limited, as motion stacks do) and checked against the Franka limits.

Waypoints are the measured arm joint angles after every control step of the rollout (8 Hz in
simulation). Each segment between two waypoints is one Ruckig state-to-state trajectory (the
community version cannot take intermediate waypoints offline), ending at the waypoint with the
central-difference velocity and zero acceleration, and lasting at least the segment's time. It is
planned within `planning_fraction` of every limit; if the sampled result still breaks one (Ruckig's
segments can overshoot between waypoints), the whole timing is slowed by `SLOWDOWN` and planned
again. Units: rad, rad/s, rad/s^2, rad/s^3, seconds, metres for the gripper.

Joint positions are held to libfranka's range, not the simulation's. The simulated Panda
(pybullet_data's panda.urdf) has hard limits 0.0698 rad (4 deg) wider than libfranka's on every joint
(its <safety_controller> soft limits are libfranka's); the arm's IK targets are clipped to those hard
limits, and contact can push a joint against its URDF stop even past its target (the committed
drawer-panda run: joint 6 at 3.8227 rad, libfranka allows 3.7525). Clipping the simulation to
libfranka's range instead changes the episodes of the committed runs (`benchmarks/return_check.py`:
random-action Panda episodes up to 0.64 apart; the drawer-panda export's seed 124.6518 -> 124.6528),
so the simulation stays as trained and the export commands an equivalent inside libfranka's range,
which the open-loop replay in simulation judges (`fab.robot_trajectory` tries `joint7_turns` in order):
first, where joint 7 leaves the range, the whole motion with joint 7 turned by a half turn (the Franka
Hand's two fingers are alike, so the grasp is the same with them swapped) if that keeps it inside;
else the nearest angles inside, every waypoint moved `POSITION_MARGIN_RAD` inside the range (how far,
per joint: `JointTrajectory.moved_into_range_rad`). `check_limits` refuses any sample outside the
range, as an error.
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field, replace

import numpy as np

from .errors import FabError
from .printability import Check

# libfranka's published Franka Panda limits (Franka Control Interface documentation, "Robot and
# interface specifications", the limits libfranka enforces; /work/shared/REFERENCE.md), joints 1-7.
FRANKA_Q_MIN_RAD = (-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973)
FRANKA_Q_MAX_RAD = (2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973)
FRANKA_VELOCITY_RAD_S = (2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61)
FRANKA_ACCELERATION_RAD_S2 = (15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0)
FRANKA_JERK_RAD_S3 = (7500.0, 3750.0, 5000.0, 6250.0, 7500.0, 10000.0, 10000.0)
POSITION_MARGIN_RAD = 1e-4
"""how far inside libfranka's position range the waypoints are moved: the ROS 2 file's interpolation
strays a few microradians from the plan where that rides a limit (measured: 4e-6 rad on joint 7)"""
SLOWDOWN = 1.25
MAX_TIME_SCALE = 16.0


class TrajectoryError(FabError):
    """No trajectory within the limits could be planned from the rollout."""


@dataclass(frozen=True)
class JointLimits:
    """The limits a trajectory is planned within and checked against: libfranka's (joints 1-7)."""

    q_min_rad: tuple[float, ...] = FRANKA_Q_MIN_RAD
    q_max_rad: tuple[float, ...] = FRANKA_Q_MAX_RAD
    velocity_rad_s: tuple[float, ...] = FRANKA_VELOCITY_RAD_S
    acceleration_rad_s2: tuple[float, ...] = FRANKA_ACCELERATION_RAD_S2
    jerk_rad_s3: tuple[float, ...] = FRANKA_JERK_RAD_S3
    source: str = "libfranka's published Franka Panda limits (Franka Control Interface documentation)"


@dataclass(frozen=True)
class TrajectoryOptions:
    rate_hz: float = 1000.0
    """output rate: the Panda is commanded at 1 kHz"""
    planning_fraction: float = 0.5
    """plan within this fraction of each velocity, acceleration and jerk limit"""
    limits: JointLimits = field(default_factory=JointLimits)


@dataclass(frozen=True)
class JointTrajectory:
    """Samples at `rate_hz`: t (n,), q (n, 7), qd, qdd (n, 7), jerk (n - 1, 7), gripper width (n,) and
    grasp command (n,) (True: close)."""

    t_s: np.ndarray
    q_rad: np.ndarray
    qd_rad_s: np.ndarray
    qdd_rad_s2: np.ndarray
    jerk_rad_s3: np.ndarray
    gripper_width_m: np.ndarray
    gripper_closed: np.ndarray
    time_scale: float
    segment_s: np.ndarray  # (T,) duration of each segment
    waypoints_rad: np.ndarray | None = None  # (T + 1, 7) the states each segment joins (at rest in
    waypoint_velocities_rad_s: np.ndarray | None = None  # acceleration); None for a resampled trajectory
    moved_into_range_rad: np.ndarray | None = None  # (7,) the most each joint's waypoints were moved
    #                                                 into libfranka's range (0: none was outside it)
    joint7_turn_rad: float = 0.0  # added to joint 7 of every waypoint (+-pi: the hand half turned)

    @property
    def duration_s(self) -> float:
        return float(self.t_s[-1])


def joint7_turns(waypoints_rad: np.ndarray, limits: JointLimits) -> list[float]:
    """The turns of joint 7 (rad) to plan the waypoints (T + 1, 7) with, in the order to try: [0.0] when
    joint 7 stays inside libfranka's range; else first a half turn (+pi or -pi) of the whole motion
    where that keeps joint 7 inside, then 0.0 (`plan` then moves the waypoints into the range)."""
    q7 = np.asarray(waypoints_rad, dtype=float)[:, 6]
    low, high = limits.q_min_rad[6] + POSITION_MARGIN_RAD, limits.q_max_rad[6] - POSITION_MARGIN_RAD
    if low <= q7.min() and q7.max() <= high:
        return [0.0]
    return [turn for turn in (np.pi, -np.pi) if low <= q7.min() + turn and q7.max() + turn <= high] + [0.0]


def plan(waypoints_rad: np.ndarray, widths_m: np.ndarray, closed: np.ndarray, step_s: float,
         options: TrajectoryOptions = TrajectoryOptions(), joint7_turn_rad: float = 0.0,
         ) -> tuple[JointTrajectory, list[Check]]:
    """The slowest-needed timing of the waypoints (T + 1, 7) that passes every limit check.

    `closed[i]` is the gripper command during segment i (T,); `widths_m` the measured opening at
    each waypoint (T + 1,); `joint7_turn_rad` is added to joint 7 of every waypoint (`joint7_turns`)."""
    waypoints = np.asarray(waypoints_rad, dtype=float)
    if waypoints.ndim != 2 or waypoints.shape[1] != 7 or len(waypoints) < 2:
        raise TrajectoryError(f"need at least two 7-joint waypoints, got shape {waypoints.shape}")
    waypoints = waypoints + np.array([0.0] * 6 + [joint7_turn_rad])
    # The simulation's range is wider than libfranka's (see the module docstring): the robot is
    # commanded the nearest angles inside libfranka's, and the replay in simulation judges them.
    inside = np.clip(waypoints, np.asarray(options.limits.q_min_rad) + POSITION_MARGIN_RAD,
                     np.asarray(options.limits.q_max_rad) - POSITION_MARGIN_RAD)
    moved = np.abs(inside - waypoints).max(axis=0)
    waypoints = inside
    scale = 1.0
    while scale <= MAX_TIME_SCALE:
        trajectory = _plan_at(waypoints, np.asarray(widths_m, float), np.asarray(closed, bool), step_s * scale,
                              scale, options)
        checks = check_limits(trajectory, options.limits)
        if all(c.passed for c in checks if c.severity == "error"):
            return replace(trajectory, moved_into_range_rad=moved, joint7_turn_rad=float(joint7_turn_rad)), checks
        scale *= SLOWDOWN
    broken = "; ".join(c.where for c in checks if not c.passed and c.severity == "error")
    raise TrajectoryError(f"no timing up to {MAX_TIME_SCALE:g}x slower keeps the rollout within the limits: {broken}")


def _plan_at(waypoints, widths, closed, step_s, scale, options: TrajectoryOptions) -> JointTrajectory:
    from ruckig import InputParameter, Result, Ruckig, Trajectory

    limits = options.limits
    fraction = options.planning_fraction
    v_max = np.asarray(limits.velocity_rad_s) * fraction
    velocities = waypoint_velocities(waypoints, step_s, v_max, limits)
    otg, segments = Ruckig(7), []
    for i in range(len(waypoints) - 1):
        inp = InputParameter(7)
        inp.current_position, inp.target_position = waypoints[i].tolist(), waypoints[i + 1].tolist()
        inp.current_velocity, inp.target_velocity = velocities[i].tolist(), velocities[i + 1].tolist()
        inp.current_acceleration = inp.target_acceleration = [0.0] * 7
        inp.max_velocity = v_max.tolist()
        inp.max_acceleration = (np.asarray(limits.acceleration_rad_s2) * fraction).tolist()
        inp.max_jerk = (np.asarray(limits.jerk_rad_s3) * fraction).tolist()
        inp.minimum_duration = step_s
        segment = Trajectory(7)
        result = otg.calculate(inp, segment)
        if result not in (Result.Working, Result.Finished):
            raise TrajectoryError(f"Ruckig could not plan segment {i}: {result}")
        segments.append(segment)
    durations = np.array([s.duration for s in segments])
    starts = np.concatenate([[0.0], np.cumsum(durations)])
    t = np.arange(0.0, starts[-1], 1.0 / options.rate_hz)
    t = np.append(t, starts[-1]) if starts[-1] - t[-1] > 1e-9 else t
    index = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(segments) - 1)
    q, qd, qdd = (np.empty((len(t), 7)) for _ in range(3))
    for k, (tk, i) in enumerate(zip(t, index, strict=True)):
        q[k], qd[k], qdd[k] = (np.asarray(v) for v in segments[i].at_time(min(tk - starts[i], durations[i])))
    fraction_in = np.clip((t - starts[index]) / durations[index], 0.0, 1.0)
    width = widths[index] + fraction_in * (widths[index + 1] - widths[index])
    return JointTrajectory(t, q, qd, qdd, np.diff(qdd, axis=0) * options.rate_hz, width, closed[index], scale,
                           durations, waypoints, velocities)


def waypoint_velocities(waypoints: np.ndarray, step_s: float, v_max: np.ndarray, limits: JointLimits,
                        margin_rad: float = 1e-3) -> np.ndarray:
    """Velocities through the waypoints: the central difference where a joint keeps its direction,
    zero where it turns or rests at a position limit (a segment then cannot overshoot past it)."""
    before, after = np.diff(waypoints, axis=0)[:-1], np.diff(waypoints, axis=0)[1:]
    inner = np.clip((before + after) / (2.0 * step_s), -v_max, v_max)
    inner[np.sign(before) != np.sign(after)] = 0.0
    near_limit = (waypoints[1:-1] <= np.asarray(limits.q_min_rad) + margin_rad) | (
        waypoints[1:-1] >= np.asarray(limits.q_max_rad) - margin_rad)
    inner[near_limit] = 0.0
    velocities = np.zeros_like(waypoints)
    velocities[1:-1] = inner
    return velocities


def check_limits(trajectory: JointTrajectory, limits: JointLimits, position_tolerance_rad: float = 0.0) -> list[Check]:
    """One check per limit and joint, each an error: position range (libfranka's, to within
    `position_tolerance_rad`), |velocity|, |acceleration|, |jerk| (sampled). A failed check's `where`
    names the joint, the value and the limit."""
    checks = position_checks(trajectory.q_rad, limits, position_tolerance_rad)
    for name, values, bound, unit in (
        ("velocity", trajectory.qd_rad_s, limits.velocity_rad_s, "rad/s"),
        ("acceleration", trajectory.qdd_rad_s2, limits.acceleration_rad_s2, "rad/s^2"),
        ("jerk", trajectory.jerk_rad_s3, limits.jerk_rad_s3, "rad/s^3"),
    ):
        for j in range(7):
            peak = float(np.max(np.abs(values[:, j]))) if len(values) else 0.0
            ok = peak <= bound[j] * (1.0 + 1e-6)
            checks.append(Check(f"joint{j + 1}_{name}", round(peak, 4), bound[j], unit, "<=", ok,
                                where="" if ok else f"panda_joint{j + 1} reaches {peak:.4f} {unit}, over its "
                                                    f"{name} limit {bound[j]:g} {unit}"))
    return checks


def position_checks(q_rad: np.ndarray, limits: JointLimits, tolerance_rad: float = 0.0) -> list[Check]:
    """One error check per joint of the positions `q_rad` (n, 7) against the range of `limits`."""
    q = np.asarray(q_rad, dtype=float)
    checks = []
    for j in range(7):
        low, high = float(q[:, j].min()), float(q[:, j].max())
        lower, upper = limits.q_min_rad[j], limits.q_max_rad[j]
        where = ""
        if low < lower - tolerance_rad:
            where = f"panda_joint{j + 1} reaches {low:.4f} rad, below libfranka's lower limit {lower:g} rad"
        elif high > upper + tolerance_rad:
            where = f"panda_joint{j + 1} reaches {high:.4f} rad, above libfranka's upper limit {upper:g} rad"
        checks.append(Check(f"joint{j + 1}_position", [round(low, 4), round(high, 4)], [lower, upper], "rad",
                            "within", not where, where=where))
    return checks


def refuse_outside_range(q_rad: np.ndarray, limits: JointLimits, what: str) -> None:
    """TrajectoryError naming every joint of `q_rad` (n, 7) outside libfranka's range (`what`: the motion)."""
    broken = [c.where for c in position_checks(q_rad, limits) if not c.passed]
    if broken:
        raise TrajectoryError(f"{what} leaves libfranka's joint range, which the robot refuses: {'; '.join(broken)}")


def to_csv(trajectory: JointTrajectory) -> str:
    """time_s, q1_rad .. q7_rad, gripper_width_m, gripper_closed (1: grasp) per row."""
    buffer = io.StringIO()
    header = ["time_s", *[f"q{j + 1}_rad" for j in range(7)], "gripper_width_m", "gripper_closed"]
    buffer.write(",".join(header) + "\n")
    for k in range(len(trajectory.t_s)):
        values = [f"{trajectory.t_s[k]:.4f}", *[f"{v:.6f}" for v in trajectory.q_rad[k]],
                  f"{trajectory.gripper_width_m[k]:.5f}", str(int(trajectory.gripper_closed[k]))]
        buffer.write(",".join(values) + "\n")
    return buffer.getvalue()
