"""`fab robot-files`: a committed Panda printout gets its robot files (ROS 2 trajectory, franky script,
report's robot section) for the very motion it verified; an export without a joint trajectory (the
Barrett hand) or one whose trajectory no longer plans the same gets a one-line error and nothing written."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import shutil
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from fab import ros2_trajectory as ros2
from fab import trajectory
from fab.robot_handoff import first_writable
from fab.robot_trajectory import OpenLoopVerdict, SeedReplay

REPO = Path(__file__).resolve().parent.parent
ROBOT_FILES = ("trajectory_panda_ros2.yaml", "run_on_franka.py")


def fab(*args, cwd):
    return subprocess.run([sys.executable, "-m", "fab.cli", *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, timeout=600)


def _snapshot(folder: Path) -> dict:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_a_barrett_printout_has_no_robot_files(tmp_path):
    folder = tmp_path / "box-barrett"
    shutil.copytree(REPO / "printouts" / "box-barrett", folder)
    before = _snapshot(folder)
    done = fab("robot-files", folder, cwd=tmp_path)
    assert done.returncode == 1 and "Traceback" not in done.stderr
    assert done.stderr.strip().count("\n") == 0, done.stderr
    assert "no joint trajectory" in done.stderr and "Barrett" in done.stderr and "nothing was written" in done.stderr
    assert _snapshot(folder) == before


def test_a_panda_printout_gets_the_files_of_the_trajectory_it_verified(tmp_path):
    folder = tmp_path / "box-panda"
    shutil.copytree(REPO / "printouts" / "box-panda", folder)
    csv_before = (folder / "trajectory_panda.csv").read_bytes()
    done = fab("robot-files", folder, cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    assert (folder / "trajectory_panda.csv").read_bytes() == csv_before  # the same motion, planned again
    message = ros2.read_message(folder / "trajectory_panda_ros2.yaml")
    assert all(c.passed for c in ros2.check_message(message, trajectory.JointLimits()) if c.severity == "error")
    report = json.loads((folder / "report.json").read_text())
    for name in ROBOT_FILES:
        assert report["files_sha256"][name] == hashlib.sha256((folder / name).read_bytes()).hexdigest()
    robot = report["robot"]
    first_row = [float(v) for v in csv_before.decode().splitlines()[1].split(",")[1:8]]
    assert all(abs(a - b) < 1e-6 for a, b in zip(robot["start_joints_rad"], first_row, strict=True))
    assert robot["versions"]["pybullet"] and robot["versions"]["torch"]
    assert report["trajectory"]["open_loop"]["verdict"] == "pass"  # verified with the open-loop replay
    dry = subprocess.run([sys.executable, str(folder / "run_on_franka.py"), "--dry-run"], capture_output=True,
                         text=True, timeout=60)
    assert dry.returncode == 0 and "1. move to the start pose" in dry.stdout, dry.stderr

    # A trajectory file that the run no longer plans is refused: the new files would describe another motion.
    edited = tmp_path / "edited"
    shutil.copytree(REPO / "printouts" / "box-panda", edited)
    csv = edited / "trajectory_panda.csv"
    lines = csv.read_text().splitlines()
    row = lines[1].split(",")
    row[1] = f"{float(row[1]) + 1e-3:.6f}"  # joint 1 at the start, a milliradian off (inside its range)
    csv.write_text("\n".join([lines[0], ",".join(row), *lines[2:]]) + "\n")
    before = _snapshot(edited)
    done = fab("robot-files", edited, cwd=tmp_path)
    assert done.returncode == 1 and "no longer plans to" in done.stderr and "Traceback" not in done.stderr
    assert _snapshot(edited) == before


def test_a_report_naming_no_seed_for_its_trajectory_is_refused(tmp_path):
    folder = tmp_path / "drawer-panda"
    shutil.copytree(REPO / "printouts" / "drawer-panda", folder)
    report = json.loads((folder / "report.json").read_text())
    report["trajectory"]["source"]["seed"] = "3059370217; rm -rf"
    (folder / "report.json").write_text(json.dumps(report))
    before = _snapshot(folder)
    done = fab("robot-files", folder, cwd=tmp_path)
    assert done.returncode == 1 and "names no seed" in done.stderr and "Traceback" not in done.stderr
    assert _snapshot(folder) == before


def test_a_trajectory_whose_ros2_file_breaks_a_limit_is_passed_over_and_without_another_the_verdict_fails():
    waypoints = np.tile([0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8], (9, 1))
    waypoints[:, 1] += np.linspace(0.0, 0.6, 9)
    plan, _ = trajectory.plan(waypoints, np.full(9, 0.08), np.arange(8) >= 4, 0.125)
    too_fast = plan.qd_rad_s.copy()
    too_fast[len(too_fast) // 20 * 10, 1] = 5.0  # one of the 10 ms points at 2.3x joint 2's velocity limit
    bad = dataclasses.replace(plan, qd_rad_s=too_fast)
    run = SimpleNamespace(config=SimpleNamespace(env=SimpleNamespace(task="drawer", init_noise_m=0.02)))
    replays = [SeedReplay(1, bad, (), True, np.eye(4), 8), SeedReplay(2, plan, (), True, np.eye(4), 8)]
    verdict = OpenLoopVerdict(1.0, 1.0, 0.8)
    files, why = first_writable(replays, verdict, run, 0.125)
    assert why is None and files.trajectory["source"]["seed"] == 2
    files, why = first_writable(replays[:1], verdict, run, 0.125)
    assert files is None and "seed 1 breaks" in why and "joint2_velocity" in why
    failed = dataclasses.replace(verdict, no_file=why)
    assert failed.passed is False and failed.reason.startswith("no trajectory file for the robot: ")
