"""The files a Franka Panda user runs, from the exported trajectory, and the report's `trajectory` and
`robot` sections that describe them.

    trajectory_panda.csv        1 kHz samples: time, 7 joint angles, gripper width and command
    trajectory_panda.json       how it was made, its limits and checks, the gripper events, the placement
    trajectory_panda_ros2.yaml  the same motion as a ROS 2 trajectory_msgs/JointTrajectory (`fab.ros2_trajectory`)
    run_on_franka.py            a franky script that runs it (`fab/franka/run_on_franka.py`, copied)

All are written together or not at all (`learn.common.atomic_files.replacing_all`). Frames: the robot's base
(panda_link0) and the object's base (its URDF root link); metres, radians, seconds.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from learn.common.atomic_files import replacing_all
from learn.common.package_version import package_version
from learn.objects.catalogue import load_object

from . import ros2_trajectory, trajectory
from .errors import FabError
from .robot_trajectory import OpenLoopVerdict, SeedReplay, export_candidates

TRAJECTORY_CSV_FILE = "trajectory_panda.csv"
TRAJECTORY_JSON_FILE = "trajectory_panda.json"
FRANKY_SCRIPT_FILE = "run_on_franka.py"
FRANKY_SCRIPT_SOURCE = Path(__file__).resolve().parent / "franka" / FRANKY_SCRIPT_FILE
ROBOT_FILES = (TRAJECTORY_CSV_FILE, TRAJECTORY_JSON_FILE, ros2_trajectory.ROS2_TRAJECTORY_FILE, FRANKY_SCRIPT_FILE)
VERSIONED_PACKAGES = ("pybullet", "numpy", "torch", "ruckig", "pyyaml")


class RobotFilesError(FabError):
    """The robot files cannot be made: no trajectory, or one that breaks its checks once written."""


@dataclass(frozen=True)
class RobotFiles:
    trajectory: dict  # report.json's `trajectory` section
    robot: dict  # report.json's `robot` section
    texts: dict  # file name -> its text, for `write_robot_files`


def build_robot_files(replays: list[SeedReplay], chosen: SeedReplay, verdict: OpenLoopVerdict | dict, run,
                      step_s: float, seeds_tried: list[int] | None = None) -> RobotFiles:
    """The files and sections of the exported trajectory `chosen` (one of `replays`); `verdict` is the
    open-loop verdict over `replays`, or (`fab robot-files`) the report section it was recorded as."""
    options = trajectory.TrajectoryOptions()
    plan, limits = chosen.plan, options.limits
    try:
        trajectory.refuse_outside_range(plan.q_rad, limits, f"the trajectory of seed {chosen.seed}")
    except trajectory.TrajectoryError as exc:
        raise RobotFilesError(str(exc)) from exc
    message = ros2_trajectory.to_message(plan)
    ros2_checks = ros2_trajectory.check_message(message, limits)
    broken = [c for c in ros2_checks if not c.passed and c.severity == "error"]
    if broken:
        raise RobotFilesError(f"the ROS 2 trajectory of seed {chosen.seed} breaks "
                              f"{', '.join(c.name for c in broken)}: {'; '.join(c.where for c in broken)}")
    moved = plan.moved_into_range_rad
    events = ros2_trajectory.gripper_events(plan)
    placement = object_placement(chosen.object_pose)
    section = {
        "file": TRAJECTORY_CSV_FILE,
        "ros2_file": ros2_trajectory.ROS2_TRAJECTORY_FILE,
        "script": FRANKY_SCRIPT_FILE,
        "columns": ["time_s", *[f"q{j + 1}_rad" for j in range(7)], "gripper_width_m", "gripper_closed"],
        "units": {"time": "s", "joints": "rad", "gripper_width": "m (measured opening in simulation)",
                  "gripper_closed": "1: grasp (close with force), 0: open"},
        "rate_hz": options.rate_hz, "duration_s": round(plan.duration_s, 4),
        "source": {"condition": "exported", "seed": chosen.seed,
                   "seeds_tried": seeds_tried or [r.seed for r in replays], "control_steps": chosen.steps,
                   "simulated_step_s": step_s,
                   "waypoints": "start angles, then the commanded joint targets"},
        "time_scale": round(plan.time_scale, 4),
        "rollout_duration_s": round(step_s * chosen.steps, 4),
        "generator": "ruckig (jerk-limited, one state-to-state segment per control step)",
        "planning_fraction": options.planning_fraction,
        "limits": {"q_min_rad": list(limits.q_min_rad), "q_max_rad": list(limits.q_max_rad),
                   "q_source": limits.source,
                   "velocity_rad_s": list(limits.velocity_rad_s),
                   "acceleration_rad_s2": list(limits.acceleration_rad_s2), "jerk_rad_s3": list(limits.jerk_rad_s3),
                   "source": limits.source},
        "waypoints_moved_into_range_rad": None if moved is None else [round(float(v), 6) for v in moved],
        "joint7_turn_rad": round(plan.joint7_turn_rad, 6),
        "waypoints_moved_note": "libfranka's position range is 0.0698 rad narrower than the simulated arm's: "
                                "joint7_turn_rad was added to joint 7 of every waypoint (pi: the hand half turned, "
                                "its fingers swapped), then each joint moved into the range by at most "
                                "waypoints_moved_into_range_rad; the open-loop replay judged that motion",
        "checks": [c.to_json() for c in chosen.checks],
        "passed": all(c.passed for c in chosen.checks if c.severity == "error"),
        "open_loop_replay_success": chosen.success,
        "open_loop": verdict if isinstance(verdict, dict) else {
            **verdict.to_json(), "replays": {str(r.seed): r.success for r in replays},
            "note": "per seed the exported part solves closed loop: its trajectory, timed as this file is, "
                    "replayed open loop in simulation; success over all verification seeds"},
        "ros2": {"point_rate_hz": ros2_trajectory.POINT_RATE_HZ, "points": len(message["points"]),
                 "interpolation": "quintic (positions, velocities, accelerations), checked at "
                                  f"{ros2_trajectory.CHECK_RATE_HZ:g} Hz",
                 "checks": [c.to_json() for c in ros2_checks]},
        "gripper_events": events,
        "franky_waypoints": franky_waypoints(plan),
        "object_pose_in_robot_base": placement["object_pose_in_robot_base"],
    }
    robot = robot_section(run, plan, placement)
    return RobotFiles(section, robot, {
        TRAJECTORY_CSV_FILE: trajectory.to_csv(plan),
        TRAJECTORY_JSON_FILE: _json_text(section),
        ros2_trajectory.ROS2_TRAJECTORY_FILE: ros2_trajectory.to_yaml(message),
        FRANKY_SCRIPT_FILE: FRANKY_SCRIPT_SOURCE.read_text(),
    })


def first_writable(replays: list[SeedReplay], verdict: OpenLoopVerdict, run, step_s: float,
                   ) -> tuple[RobotFiles | None, str | None]:
    """The robot files of the first export candidate whose files pass their checks (its ROS 2 file
    within every limit), or None and why the last one failed (None, None: no trajectory was planned)."""
    reason = None
    for candidate in export_candidates(replays):
        try:
            return build_robot_files(replays, candidate, verdict, run, step_s), None
        except RobotFilesError as exc:
            reason = str(exc)
    return None, reason


def franky_waypoints(plan: trajectory.JointTrajectory) -> dict:
    """The states the plan's segments join, for run_on_franka.py: franky's JointWaypointMotion plans
    with Ruckig between waypoints too, so at the planning fraction's dynamics factor and each segment's
    duration as its minimum time it can follow the verified motion (accelerations there are zero)."""
    times = np.concatenate([[0.0], np.cumsum(plan.segment_s)])
    return {"time_s": [round(float(t), 6) for t in times],
            "positions_rad": [[round(float(v), 7) for v in q] for q in plan.waypoints_rad],
            "velocities_rad_s": [[round(float(v), 7) for v in qd] for qd in plan.waypoint_velocities_rad_s]}


def object_placement(object_pose: np.ndarray) -> dict:
    """The object's base in the robot's base frame, and the robot's base in the object's."""
    inverse = np.linalg.inv(object_pose)
    return {"object_pose_in_robot_base": _pose_json(object_pose), "robot_base_in_object_frame": _pose_json(inverse)}


def _pose_json(pose: np.ndarray) -> dict:
    xyzw = Rotation.from_matrix(pose[:3, :3]).as_quat()
    return {"xyz_m": [round(float(v), 6) for v in pose[:3, 3]], "xyzw": [round(float(v), 6) for v in xyzw]}


def robot_section(run, plan: trajectory.JointTrajectory, placement: dict) -> dict:
    """Where the robot stands, where it starts and what the files were made with."""
    env = run.config.env
    layout = load_object(env.task).layout
    return {
        "frames": "robot base: panda_link0; object base: the object URDF's root link",
        **placement,
        "placement_source": "the exported trajectory's verification seed (the nominal layout moved in x and y)",
        "layout": {"object_xyz_m": list(layout.object_xyz_m), "object_xyzw": list(layout.object_xyzw),
                   "placement_noise_xy_m": env.init_noise_m / 2.0,
                   "note": "nominal: the object at object_xyz_m, robot base at the origin; each episode moves the "
                           "object by up to placement_noise_xy_m in x and y"},
        "start_joints_rad": [round(float(v), 6) for v in plan.q_rad[0]],
        "files": {"ros2": ros2_trajectory.ROS2_TRAJECTORY_FILE, "franky": FRANKY_SCRIPT_FILE,
                  "csv": TRAJECTORY_CSV_FILE},
        "versions": library_versions(),
    }


def library_versions() -> dict:
    """The versions the trajectory was simulated and planned with (None: not installed)."""
    versions = {}
    for package in VERSIONED_PACKAGES:
        try:
            versions[package] = metadata.version(package)
        except metadata.PackageNotFoundError:
            versions[package] = None
    return {**versions, "robot-adaptations": package_version(),
            "franky-control": "2.0.0 (the API run_on_franka.py is written against)"}


def write_robot_files(folder: Path, files: RobotFiles) -> None:
    """Every robot file into `folder`, all or none."""
    names = list(files.texts)
    with replacing_all([Path(folder) / name for name in names]) as tmps:
        for tmp, name in zip(tmps, names, strict=True):
            tmp.write_text(files.texts[name])


def _json_text(data: dict) -> str:
    return json.dumps(data, indent=2, allow_nan=False) + "\n"


__all__ = ["build_robot_files", "write_robot_files", "RobotFiles", "RobotFilesError", "ROBOT_FILES"]
