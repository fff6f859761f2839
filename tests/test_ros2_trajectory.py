"""The ROS 2 JointTrajectory file: what a Franka user loads keeps every limit, starts and ends at rest,
reads back as written, and a bad file gets a one-line error (planned from synthetic waypoints: no
simulation here; the replay of a verified export's file is in tests/test_fab_verify.py)."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from fab import ros2_trajectory as ros2
from fab import trajectory


@pytest.fixture(scope="module")
def plan() -> trajectory.JointTrajectory:
    """A reach of joints 2 and 4 over 8 control steps, the gripper closing half way."""
    waypoints = np.tile([0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8], (9, 1))
    waypoints[:, 1] += np.linspace(0.0, 0.6, 9)
    waypoints[:, 3] += 0.4 * np.sin(np.linspace(0.0, np.pi, 9))
    closed = np.arange(8) >= 4
    planned, checks = trajectory.plan(waypoints, np.full(9, 0.08), closed, 0.125)
    assert all(c.passed for c in checks if c.severity == "error")
    return planned


def test_message_reads_back_as_a_panda_joint_trajectory_at_rest_at_both_ends(plan, tmp_path):
    path = tmp_path / ros2.ROS2_TRAJECTORY_FILE
    path.write_text(ros2.to_yaml(ros2.to_message(plan)))
    message = ros2.read_message(path)
    assert message["joint_names"] == [f"panda_joint{j}" for j in range(1, 8)]
    points = message["points"]
    for end in (points[0], points[-1]):
        assert end["velocities"] == [0.0] * 7 and end["accelerations"] == [0.0] * 7
    assert points[0]["positions"] == pytest.approx(plan.q_rad[0], abs=1e-7)
    assert points[-1]["positions"] == pytest.approx(plan.q_rad[-1], abs=1e-7)
    stamps = [p["time_from_start"] for p in points]
    assert all(isinstance(s["sec"], int) and 0 <= s["nanosec"] < 1_000_000_000 for s in stamps)
    times = ros2.point_times_s(message)
    assert times[0] == 0.0 and times[-1] == pytest.approx(plan.duration_s, abs=1e-9)
    assert np.allclose(np.diff(times)[:-1], 1.0 / ros2.POINT_RATE_HZ)
    assert 0.5 / ros2.POINT_RATE_HZ <= np.diff(times)[-1] < 1.5 / ros2.POINT_RATE_HZ  # no sliver at the end
    checks = ros2.check_message(message, trajectory.JointLimits())
    assert all(c.passed for c in checks if c.severity == "error"), [c.name for c in checks if not c.passed]
    assert {"start_at_rest", "end_at_rest"} <= {c.name for c in checks}


def test_the_interpolated_motion_keeps_the_franka_limits_and_follows_the_plan(plan):
    """What the controller commands between points (quintic splines), at 1 kHz, against libfranka's
    velocity, acceleration and jerk limits, and against the planned motion itself."""
    t, q, qd, qdd, jerk = ros2.interpolate(ros2.to_message(plan))
    assert np.all(np.abs(qd) <= np.asarray(trajectory.FRANKA_VELOCITY_RAD_S))
    assert np.all(np.abs(qdd) <= np.asarray(trajectory.FRANKA_ACCELERATION_RAD_S2))
    assert np.all(np.abs(jerk) <= np.asarray(trajectory.FRANKA_JERK_RAD_S3))
    planned = np.column_stack([np.interp(t, plan.t_s, plan.q_rad[:, j]) for j in range(7)])
    assert np.abs(q - planned).max() < 1e-4  # rad


def test_quintic_interpolation_is_exact_for_a_quintic():
    """Hand check: q(t) = t^5 - 2 t^3 + t on [0, 1], given by its ends only, is reproduced everywhere."""
    def state(t):
        return t ** 5 - 2 * t ** 3 + t, 5 * t ** 4 - 6 * t ** 2 + 1, 20 * t ** 3 - 12 * t

    points = [{"positions": [state(t)[0]] * 7, "velocities": [state(t)[1]] * 7, "accelerations": [state(t)[2]] * 7,
               "time_from_start": {"sec": int(t), "nanosec": 0}} for t in (0.0, 1.0)]
    t, q, qd, qdd, jerk = ros2.interpolate({"points": points}, rate_hz=100.0)
    assert np.allclose(q[:, 0], state(t)[0]) and np.allclose(qd[:, 0], state(t)[1])
    assert np.allclose(jerk[:, 0], 60 * t ** 2 - 12)


def test_an_end_a_sliver_after_the_last_grid_point_keeps_the_jerk_limit(plan):
    """A motion whose last sample comes 20 us after a 10 ms grid point (as the committed drawer
    printout's did): a quintic over those 20 us would turn the points' rounding (1e-7 rad) into jerks
    far over the limit; the last sample takes the grid point's place instead."""
    k, h = len(plan.t_s) // 20 * 10, 2e-5  # mid-motion, on the grid
    jerk_k = plan.jerk_rad_s3[k]
    q_end = plan.q_rad[k] + plan.qd_rad_s[k] * h + plan.qdd_rad_s2[k] * h ** 2 / 2 + jerk_k * h ** 3 / 6
    qd_end = plan.qd_rad_s[k] + plan.qdd_rad_s2[k] * h + jerk_k * h ** 2 / 2

    def upto(values, end):
        return np.vstack([values[:k + 1], end])

    sliver = trajectory.JointTrajectory(
        np.append(plan.t_s[:k + 1], plan.t_s[k] + h), upto(plan.q_rad, q_end), upto(plan.qd_rad_s, qd_end),
        upto(plan.qdd_rad_s2, plan.qdd_rad_s2[k] + jerk_k * h), plan.jerk_rad_s3[:k + 1],
        np.append(plan.gripper_width_m[:k + 1], 0.08), np.append(plan.gripper_closed[:k + 1], False), 1.0,
        plan.segment_s)
    _, _, _, _, jerk = ros2.interpolate(ros2.to_message(sliver))
    assert np.all(np.abs(jerk) <= np.asarray(trajectory.FRANKA_JERK_RAD_S3))


def test_an_end_in_motion_fails_its_rest_check(plan):
    message = ros2.to_message(plan)
    message["points"][-1]["velocities"][2] = 0.05
    failed = [c.name for c in ros2.check_message(message, trajectory.JointLimits()) if not c.passed]
    assert "end_at_rest" in failed and "start_at_rest" not in failed


def test_gripper_events_mark_every_change_of_command(plan):
    events = ros2.gripper_events(plan)
    assert [e["command"] for e in events] == ["open", "grasp"]
    assert events[0]["time_s"] == 0.0 and 0.0 < events[1]["time_s"] < plan.duration_s
    assert np.array_equal(ros2.gripper_closed_at(plan.t_s, events), plan.gripper_closed)


@pytest.mark.parametrize("content, says", [
    (None, "cannot read"),
    ("points: [1, 2", "is not YAML"),
    (yaml.safe_dump({"joint_names": ["j1"], "points": []}), "is not a JointTrajectory"),
])
def test_a_bad_file_gets_a_one_line_error(tmp_path, content, says):
    path = tmp_path / ros2.ROS2_TRAJECTORY_FILE
    if content is not None:
        path.write_text(content)
    with pytest.raises(ros2.Ros2TrajectoryError, match=says) as info:
        ros2.read_message(path)
    assert "\n" not in str(info.value)
