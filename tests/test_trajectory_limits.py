"""Joint positions are held to libfranka's range, not the simulated URDF's wider one: a hand-made
trajectory past it fails its check as an error naming the joint, the value and the limit; the robot's
files are not made from it; `plan` moves waypoints the simulation allowed into the range and says how
far; `fab robot-files` refuses a folder whose trajectory leaves it, with nothing written."""

from __future__ import annotations

import dataclasses
import shutil
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from fab import trajectory
from fab.robot_handoff import first_writable
from fab.robot_trajectory import OpenLoopVerdict, SeedReplay

REPO = Path(__file__).resolve().parent.parent
URDF_JOINT6_MAX_RAD = 3.8223  # pybullet_data's panda.urdf: 0.0698 rad past libfranka's 3.7525


def _waypoints(joint6_end_rad: float) -> np.ndarray:
    """(9, 7) a small wrist motion that ends with joint 6 at `joint6_end_rad`."""
    waypoints = np.tile([0.0, -0.3, 0.0, -2.0, 0.0, 3.3, 0.8], (9, 1))
    waypoints[:, 5] = np.linspace(3.3, joint6_end_rad, 9)
    return waypoints


def _timed(q_rad: np.ndarray, dt_s: float = 0.001) -> trajectory.JointTrajectory:
    """Positions (n, 7) as a trajectory sampled every `dt_s`, without dynamics (zero derivatives)."""
    n = len(q_rad)
    zeros = np.zeros_like(q_rad)
    return trajectory.JointTrajectory(np.arange(n) * dt_s, q_rad, zeros, zeros, zeros[1:], np.full(n, 0.08),
                                      np.zeros(n, bool), 1.0, np.full(n - 1, dt_s))


def test_the_limits_are_libfranka_s():
    limits = trajectory.JointLimits()
    assert limits.q_max_rad[5] == 3.7525 and limits.q_min_rad[5] == -0.0175 and limits.q_max_rad[3] == -0.0698
    assert limits.q_min_rad == trajectory.FRANKA_Q_MIN_RAD and limits.q_max_rad == trajectory.FRANKA_Q_MAX_RAD
    assert "libfranka" in limits.source


@pytest.mark.parametrize("joint, value, says", [
    (5, URDF_JOINT6_MAX_RAD, "panda_joint6 reaches 3.8223 rad, above libfranka's upper limit 3.7525 rad"),
    (0, -2.95, "panda_joint1 reaches -2.9500 rad, below libfranka's lower limit -2.8973 rad"),
])
def test_a_joint_past_libfranka_s_range_fails_as_an_error_naming_it(joint, value, says):
    q = np.tile([0.0, -0.3, 0.0, -2.0, 0.0, 3.3, 0.8], (5, 1))
    q[-1, joint] = value
    failed = [c for c in trajectory.check_limits(_timed(q), trajectory.JointLimits()) if not c.passed]
    assert [c.name for c in failed] == [f"joint{joint + 1}_position"]
    assert failed[0].severity == "error" and failed[0].where == says
    with pytest.raises(trajectory.TrajectoryError, match=f"the test motion leaves libfranka's joint range.*{says}"):
        trajectory.refuse_outside_range(q, trajectory.JointLimits(), "the test motion")
    trajectory.refuse_outside_range(q[:-1], trajectory.JointLimits(), "the test motion")  # inside: no error


def test_plan_moves_waypoints_the_simulation_allowed_into_libfranka_s_range():
    plan, checks = trajectory.plan(_waypoints(URDF_JOINT6_MAX_RAD), np.full(9, 0.08), np.zeros(8, bool), 0.125)
    assert all(c.passed for c in checks) and all(c.severity == "error" for c in checks)
    assert plan.q_rad[:, 5].max() <= 3.7525 - trajectory.POSITION_MARGIN_RAD + 1e-12
    assert plan.q_rad[-1, 5] == pytest.approx(3.7525 - trajectory.POSITION_MARGIN_RAD)
    assert plan.moved_into_range_rad[5] == pytest.approx(URDF_JOINT6_MAX_RAD - 3.7525 + trajectory.POSITION_MARGIN_RAD)
    assert np.all(plan.moved_into_range_rad[[0, 1, 2, 3, 4, 6]] == 0.0)
    inside, _ = trajectory.plan(_waypoints(3.7), np.full(9, 0.08), np.zeros(8, bool), 0.125)
    assert np.all(inside.moved_into_range_rad == 0.0) and inside.q_rad[-1, 5] == pytest.approx(3.7)


def test_no_robot_files_are_made_from_a_trajectory_past_libfranka_s_range():
    plan, _ = trajectory.plan(_waypoints(3.7), np.full(9, 0.08), np.zeros(8, bool), 0.125)
    q = plan.q_rad.copy()
    q[-200:, 5] = URDF_JOINT6_MAX_RAD  # as the simulated arm may end: resting on the URDF's stop
    bad = dataclasses.replace(plan, q_rad=q)
    run = SimpleNamespace(config=SimpleNamespace(env=SimpleNamespace(task="drawer", init_noise_m=0.02)))
    replays = [SeedReplay(1, bad, (), True, np.eye(4), 8), SeedReplay(2, plan, (), True, np.eye(4), 8)]
    files, why = first_writable(replays[:1], OpenLoopVerdict(1.0, 1.0, 0.8), run, 0.125)
    assert files is None and "seed 1 leaves libfranka's joint range" in why
    assert "panda_joint6 reaches 3.8223 rad, above libfranka's upper limit 3.7525 rad" in why
    files, why = first_writable(replays, OpenLoopVerdict(1.0, 1.0, 0.8), run, 0.125)
    assert why is None and files.trajectory["source"]["seed"] == 2  # the next candidate is taken
    limits = files.trajectory["limits"]
    assert limits["q_max_rad"][5] == 3.7525 and "libfranka" in limits["q_source"]


def test_robot_files_refuses_a_folder_whose_trajectory_leaves_libfranka_s_range(tmp_path):
    """A committed printout's trajectory file with joint 6 moved past the range in its last rows."""
    folder = tmp_path / "box-panda"
    shutil.copytree(REPO / "printouts" / "box-panda", folder)
    csv = folder / "trajectory_panda.csv"
    lines = csv.read_text().splitlines()
    row = lines[-1].split(",")
    row[6] = f"{URDF_JOINT6_MAX_RAD:.6f}"  # columns: time_s, q1 .. q7
    csv.write_text("\n".join([*lines[:-1], ",".join(row)]) + "\n")
    before = {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}
    done = subprocess.run([sys.executable, "-m", "fab.cli", "robot-files", str(folder)], cwd=tmp_path,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 1 and "Traceback" not in done.stderr and done.stderr.count("\n") == 1, done.stderr
    assert "panda_joint6 reaches 3.8223 rad, above libfranka's upper limit 3.7525 rad" in done.stderr
    assert "fab verify" in done.stderr and "nothing was written" in done.stderr
    assert {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()} == before


def test_a_wrist_past_the_range_is_half_turned_when_that_fits_else_moved_into_it():
    limits = trajectory.JointLimits()
    waypoints = _waypoints(3.3)
    waypoints[:, 6] = np.linspace(-2.5, -2.9671, 9)  # joint 7 to the URDF's lower stop
    assert trajectory.joint7_turns(waypoints, limits) == [np.pi, 0.0]
    turned, checks = trajectory.plan(waypoints, np.full(9, 0.08), np.zeros(8, bool), 0.125,
                                     joint7_turn_rad=np.pi)
    assert all(c.passed for c in checks) and turned.joint7_turn_rad == np.pi
    assert turned.q_rad[-1, 6] == pytest.approx(-2.9671 + np.pi) and np.all(turned.moved_into_range_rad == 0.0)
    wide = waypoints.copy()
    wide[0, 6] = 0.5  # a wrist sweep over 3.4 rad: no half turn keeps it inside
    assert trajectory.joint7_turns(wide, limits) == [0.0]
    assert trajectory.joint7_turns(_waypoints(3.3), limits) == [0.0]  # inside: as it is
