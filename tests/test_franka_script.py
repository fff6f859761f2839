"""run_on_franka.py, the script an export folder hands a Franka user: it compiles, its dry run prints
the plan from the files beside it without franky or a robot, bad input gets a one-line error, and
the franky calls it makes exist with the arguments it passes (when franky-control is installed)."""

from __future__ import annotations

import json
import py_compile
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fab import ros2_trajectory as ros2
from fab import trajectory
from fab.robot_handoff import FRANKY_SCRIPT_FILE, FRANKY_SCRIPT_SOURCE, TRAJECTORY_JSON_FILE, franky_waypoints

OBJECT_POSE = {"xyz_m": [0.82, 0.004, 0.0], "xyzw": [0.0, 0.0, 0.0, 1.0]}


@pytest.fixture(scope="module")
def export(tmp_path_factory) -> Path:
    """A folder with the script and the JSON of a trajectory planned from synthetic waypoints."""
    folder = tmp_path_factory.mktemp("export")
    waypoints = np.tile([0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8], (9, 1))
    waypoints[:, 1] += np.linspace(0.0, 0.6, 9)
    plan, _ = trajectory.plan(waypoints, np.full(9, 0.08), np.arange(8) >= 4, 0.125)
    meta = {"gripper_events": ros2.gripper_events(plan), "franky_waypoints": franky_waypoints(plan),
            "planning_fraction": 0.5, "object_pose_in_robot_base": OBJECT_POSE, "checks": []}
    (folder / TRAJECTORY_JSON_FILE).write_text(json.dumps(meta))
    shutil.copy(FRANKY_SCRIPT_SOURCE, folder / FRANKY_SCRIPT_FILE)
    return folder


def script(folder: Path, *args) -> subprocess.CompletedProcess:
    # -I: isolated, without this checkout on the path, as on the robot's computer
    return subprocess.run([sys.executable, "-I", str(folder / FRANKY_SCRIPT_FILE), *args], capture_output=True,
                          text=True, timeout=60, cwd=folder)


def test_the_script_compiles():
    py_compile.compile(str(FRANKY_SCRIPT_SOURCE), doraise=True)


def test_dry_run_prints_the_plan_and_moves_nothing(export):
    done = script(export, "--dry-run")
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert out.startswith("dry run: nothing moves") and "1. move to the start pose" in out
    assert "factor 0.5" in out and "the timing verified in simulation" in out  # the planning fraction
    assert "JointWaypointMotion" in out and "3. end at rest" in out
    assert "[0.8200, 0.0040, 0.0000]" in out  # where the object goes
    meta = json.loads((export / TRAJECTORY_JSON_FILE).read_text())
    assert f"follow {len(meta['franky_waypoints']['time_s']) - 1} waypoints" in out
    lines = [line for line in out.splitlines() if line.strip().startswith("at ")]
    assert len(lines) == len(meta["gripper_events"]) and "open" in lines[0] and "grasp" in lines[1]
    assert float(lines[1].split("at")[1].split("s:")[0]) == pytest.approx(meta["gripper_events"][1]["time_s"], abs=0.01)


def test_a_factor_below_the_planning_fraction_stretches_the_timing_and_says_so(export):
    done = script(export, "--dry-run", "--dynamics-factor", "0.25")
    assert done.returncode == 0, done.stderr
    assert "2x slower than verified in simulation" in done.stdout
    events = json.loads((export / TRAJECTORY_JSON_FILE).read_text())["gripper_events"]
    lines = [line for line in done.stdout.splitlines() if line.strip().startswith("at ")]
    assert float(lines[1].split("at")[1].split("s:")[0]) == pytest.approx(2 * events[1]["time_s"], abs=0.01)


def test_dry_run_does_not_import_franky(export, tmp_path):
    """A `franky` that fails on import stands in for a machine without it."""
    (tmp_path / "franky.py").write_text("raise ImportError('franky is not installed here')\n")
    done = subprocess.run([sys.executable, str(export / FRANKY_SCRIPT_FILE), "--dry-run"], capture_output=True,
                          text=True, timeout=60, cwd=export, env={"PYTHONPATH": str(tmp_path), "PATH": ""})
    assert done.returncode == 0, done.stderr


@pytest.mark.parametrize("args, remove, says", [
    ((), None, "--host is needed"),
    (("--dry-run",), TRAJECTORY_JSON_FILE, "trajectory_panda.json is missing"),
    (("--dry-run", "--dynamics-factor", "1.5"), None, "--dynamics-factor must be in (0, 1]"),
])
def test_bad_input_gets_a_one_line_error(export, tmp_path, args, remove, says):
    folder = tmp_path / "copy"
    shutil.copytree(export, folder)
    if remove:
        (folder / remove).unlink()
    done = script(folder, *args)
    assert done.returncode == 1 and says in done.stderr and done.stderr.count("\n") == 1, done.stderr
    assert "Traceback" not in done.stderr


def test_a_trajectory_past_libfranka_s_range_is_not_run_but_its_dry_run_warns(export, tmp_path):
    folder = tmp_path / "copy"
    shutil.copytree(export, folder)
    path = folder / TRAJECTORY_JSON_FILE
    meta = json.loads(path.read_text())
    meta["checks"] = [{"name": "joint6_position_libfranka", "passed": False, "severity": "warning",
                       "where": "joint 6 passes libfranka's range (the robot would stop)"}]
    path.write_text(json.dumps(meta))
    dry = script(folder, "--dry-run")
    assert dry.returncode == 0 and "warning: joint 6 passes libfranka's range" in dry.stdout
    done = script(folder, "--host", "192.0.2.1")  # refused before franky is imported or the host contacted
    assert done.returncode == 1 and "--accept-warnings" in done.stderr and done.stderr.count("\n") == 1


def test_an_end_in_motion_is_refused(export, tmp_path):
    folder = tmp_path / "copy"
    shutil.copytree(export, folder)
    path = folder / TRAJECTORY_JSON_FILE
    meta = json.loads(path.read_text())
    meta["franky_waypoints"]["velocities_rad_s"][-1][0] = 0.1
    path.write_text(json.dumps(meta))
    done = script(folder, "--dry-run")
    assert done.returncode == 1 and "does not start and end at rest" in done.stderr


def test_the_franky_calls_exist_with_the_arguments_the_script_passes():
    """Builds the motions the script builds, offline (no robot is contacted without Robot(host))."""
    franky = pytest.importorskip("franky")
    waypoint = franky.JointWaypoint(franky.JointState([0.0] * 7, [0.01] * 7), minimum_time=franky.Duration(100))
    franky.JointWaypointMotion([waypoint])
    franky.JointMotion(franky.JointState([0.0] * 7))
    for name in ("grasp_async", "move_async"):
        assert callable(getattr(franky.Gripper, name))
    assert any(isinstance(c.__dict__.get("relative_dynamics_factor"), property) for c in franky.Robot.__mro__)
    assert all(callable(getattr(franky.Robot, n)) for n in ("move", "join_motion", "recover_from_errors"))


def _parameters(builtin) -> list[str]:
    """Parameter names of a pybind11 method, from its signature line (no inspect.signature for those)."""
    line = builtin.__doc__.splitlines()[0]
    inside = line[line.index("(") + 1:line.rindex(") ->")]
    return [part.split(":")[0].strip() for part in inside.split(", ") if ":" in part][1:]  # without self


def test_the_script_builds_its_motions_with_the_real_franky_and_its_dry_run_passes(export, monkeypatch):
    """The script imported beside the installed franky: its dry run, then `run` with every motion and
    gripper call built by the real franky, only the robot and gripper connections stood in for."""
    import importlib.util

    franky = pytest.importorskip("franky")
    spec = importlib.util.spec_from_file_location("run_on_franka", export / FRANKY_SCRIPT_FILE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    done = subprocess.run([sys.executable, str(export / FRANKY_SCRIPT_FILE), "--dry-run"], capture_output=True,
                          text=True, timeout=60, cwd=export)  # franky importable here
    assert done.returncode == 0 and "dry run: nothing moves" in done.stdout, done.stderr

    moves, gripper_calls = [], []

    class Robot:
        def __init__(self, host):
            self.host = host

        def recover_from_errors(self):
            pass

        def move(self, motion, asynchronous=False):
            moves.append((motion, asynchronous))

        def join_motion(self):
            pass

    class Future:
        def wait(self):
            return True

    class Gripper:
        def __init__(self, host):
            pass

        def grasp_async(self, *args, **kwargs):
            gripper_calls.append(("grasp_async", args, kwargs))
            return Future()

        def move_async(self, *args, **kwargs):
            gripper_calls.append(("move_async", args, kwargs))
            return Future()

    real = franky.Gripper
    monkeypatch.setattr(franky, "Robot", Robot)
    monkeypatch.setattr(franky, "Gripper", Gripper)
    monkeypatch.setattr(module.time, "sleep", lambda _s: None)
    plan = module.load_plan(export)
    module.run(plan, "192.0.2.1", 0.5, 40.0, confirm=False)
    assert [type(m) for m, _ in moves] == [franky.JointMotion, franky.JointWaypointMotion]
    assert [a for _, a in moves] == [False, True]
    assert [name for name, _, _ in gripper_calls] == [
        "grasp_async" if e["command"] == "grasp" else "move_async" for e in plan["events"]]
    for name, args, kwargs in gripper_calls:
        names = _parameters(getattr(real, name))
        assert len(args) + len(kwargs) <= len(names) and set(kwargs) <= set(names[len(args):]), (name, names)
