#!/usr/bin/env python3
"""Run the verified trajectory on a Franka Panda with franky (`pip install franky-control pyyaml`).

Reads, next to this file, trajectory_panda_ros2.yaml (the joint trajectory: a ROS 2 JointTrajectory)
and trajectory_panda.json (its gripper commands and the object placement it was verified for). Then:
  1. moves the arm to the trajectory's start pose (JointMotion) and waits for Enter;
  2. follows the trajectory (JointWaypointMotion through its points) under a low relative dynamics
     factor: the timing is stretched by 1 / factor, and each gripper command is issued at its
     stretched time (grasp: close with force; open: back to the opening);
  3. ends at rest at the last point.

Place the object as report.json's `robot` section says (the object's base in the robot's base frame)
before running. `--dry-run` prints what would happen and moves nothing; it needs neither franky nor a
robot. Simulation verified the trajectory at its own timing (factor 1); slower is gentler but not
what was simulated. Written against franky-control 2.0.0 (libfranka's FCI at 1 kHz).

    python run_on_franka.py --dry-run
    python run_on_franka.py --host 172.16.0.2 --dynamics-factor 0.2
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
YAML_FILE = "trajectory_panda_ros2.yaml"
JSON_FILE = "trajectory_panda.json"
JOINT_NAMES = [f"panda_joint{j}" for j in range(1, 8)]
WAYPOINT_SPACING_S = 0.1
"""time between the waypoints given to franky (at the verified timing): its own Ruckig joins them, so
every 10 ms point would only add segments"""
OPEN_WIDTH_M = 0.08  # the Franka Hand's full opening
GRIPPER_SPEED_M_S = 0.05
GRASP_EPSILON_M = 0.1  # grasp counts whatever the width the fingers close on


class PlanError(Exception):
    """The trajectory files next to this script are missing or not what fab verify writes."""


def load_plan(folder: Path) -> dict:
    """Points (times, positions, velocities) and gripper events from the files in `folder`."""
    yaml_path, json_path = folder / YAML_FILE, folder / JSON_FILE
    for path in (yaml_path, json_path):
        if not path.is_file():
            raise PlanError(f"{path} is missing: run this script from the export folder fab verify wrote")
    try:
        import yaml
    except ImportError:
        raise PlanError("reading the trajectory needs PyYAML: pip install pyyaml") from None
    try:
        message = yaml.safe_load(yaml_path.read_text())
        meta = json.loads(json_path.read_text())
    except (yaml.YAMLError, json.JSONDecodeError) as exc:
        raise PlanError(f"cannot parse the trajectory files: {str(exc).splitlines()[0]}") from None
    if not isinstance(message, dict) or message.get("joint_names") != JOINT_NAMES or len(message.get("points", [])) < 2:
        raise PlanError(f"{yaml_path} is not a JointTrajectory of {', '.join(JOINT_NAMES)}")
    points = message["points"]
    times = [p["time_from_start"]["sec"] + p["time_from_start"]["nanosec"] * 1e-9 for p in points]
    for end in (points[0], points[-1]):
        if any(abs(v) > 1e-9 for v in end["velocities"] + end["accelerations"]):
            raise PlanError(f"{yaml_path} does not start and end at rest: refusing to run it")
    events = meta.get("gripper_events")
    if not isinstance(events, list) or not events:
        raise PlanError(f"{json_path} has no gripper_events")
    return {"times_s": times, "positions": [p["positions"] for p in points],
            "velocities": [p["velocities"] for p in points], "events": events,
            "object_pose": meta.get("object_pose_in_robot_base"), "duration_s": times[-1],
            "warnings": [c.get("where") or c.get("name") for c in meta.get("checks", [])
                         if isinstance(c, dict) and not c.get("passed", True)]}


def waypoint_indices(times_s: list[float], spacing_s: float = WAYPOINT_SPACING_S) -> list[int]:
    """Points at least `spacing_s` apart after the first, always ending with the last."""
    chosen, last = [], times_s[0]
    for i, t in enumerate(times_s[1:-1], start=1):
        if t - last >= spacing_s - 1e-9:
            chosen.append(i)
            last = t
    return chosen + [len(times_s) - 1]


def describe(plan: dict, factor: float, host: str | None, force_n: float) -> list[str]:
    stretch = 1.0 / factor
    lines = [f"robot {host or '(no --host given)'}, relative dynamics factor {factor:g}: the trajectory's "
             f"{plan['duration_s']:.2f} s take about {plan['duration_s'] * stretch:.1f} s"]
    if plan["object_pose"]:
        lines.append(f"object base in the robot base frame (m): {_row(plan['object_pose']['xyz_m'], 4)}, "
                     f"quaternion xyzw {_row(plan['object_pose']['xyzw'], 4)}")
    lines.append(f"1. move to the start pose {_row(plan['positions'][0], 4)} rad (JointMotion), wait for Enter")
    indices = waypoint_indices(plan["times_s"])
    lines.append(f"2. follow {len(indices)} waypoints (JointWaypointMotion), gripper commands on the way:")
    for event in plan["events"]:
        what = f"grasp (close with {force_n:g} N)" if event["command"] == "grasp" else f"open to {OPEN_WIDTH_M} m"
        lines.append(f"   at {event['time_s'] * stretch:6.2f} s: {what}")
    lines.append(f"3. end at rest at {_row(plan['positions'][-1], 4)} rad")
    lines += [f"warning: {w}" for w in plan["warnings"]]
    return lines


def _row(values, digits: int) -> str:
    return "[" + ", ".join(f"{v:.{digits}f}" for v in values) + "]"


def run(plan: dict, host: str, factor: float, force_n: float, confirm: bool) -> None:
    try:
        import franky
    except ImportError:
        raise PlanError("running on the robot needs franky: pip install franky-control") from None

    robot = franky.Robot(host)
    robot.recover_from_errors()
    robot.relative_dynamics_factor = factor
    gripper = franky.Gripper(host)
    robot.move(franky.JointMotion(franky.JointState(plan["positions"][0])))
    if confirm:
        input("at the start pose; place the object, then press Enter to run the trajectory (Ctrl-C aborts) ")
    stretch = 1.0 / factor
    waypoints, previous = [], 0.0
    for i in waypoint_indices(plan["times_s"]):
        velocity = [v * factor for v in plan["velocities"][i]]  # slowed in time by 1 / factor
        duration_ms = int(round((plan["times_s"][i] - previous) * stretch * 1000.0))
        waypoints.append(franky.JointWaypoint(franky.JointState(plan["positions"][i], velocity),
                                              minimum_time=franky.Duration(duration_ms)))
        previous = plan["times_s"][i]
    robot.move(franky.JointWaypointMotion(waypoints), asynchronous=True)
    start, pending = time.monotonic(), []
    for event in plan["events"]:
        time.sleep(max(0.0, start + event["time_s"] * stretch - time.monotonic()))
        if event["command"] == "grasp":
            pending.append(gripper.grasp_async(0.0, GRIPPER_SPEED_M_S, force_n, epsilon_outer=GRASP_EPSILON_M))
        else:
            pending.append(gripper.move_async(OPEN_WIDTH_M, GRIPPER_SPEED_M_S))
    robot.join_motion()
    for future in pending:
        future.wait()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--host", help="the robot's FCI address (needed unless --dry-run)")
    parser.add_argument("--dynamics-factor", type=float, default=0.2,
                        help="relative dynamics factor in (0, 1]: velocity, acceleration and jerk scale [0.2]")
    parser.add_argument("--grasp-force-n", type=float, default=40.0,
                        help="grasp force, N (the Franka Hand holds 70 N continuously) [40]")
    parser.add_argument("--dry-run", action="store_true", help="print what would happen; move nothing")
    parser.add_argument("--yes", action="store_true", help="do not wait for Enter at the start pose")
    parser.add_argument("--folder", type=Path, default=HERE, help="where the trajectory files are [this file's]")
    args = parser.parse_args(argv)
    try:
        if not 0.0 < args.dynamics_factor <= 1.0:
            raise PlanError(f"--dynamics-factor must be in (0, 1], got {args.dynamics_factor:g}")
        if not 0.0 < args.grasp_force_n <= 70.0:
            raise PlanError(f"--grasp-force-n must be in (0, 70] N, got {args.grasp_force_n:g}")
        plan = load_plan(args.folder)
        if args.dry_run:
            print("dry run: nothing moves")
            print("\n".join(describe(plan, args.dynamics_factor, args.host, args.grasp_force_n)))
            return 0
        if not args.host:
            raise PlanError("--host is needed to run on the robot (or --dry-run)")
        print("\n".join(describe(plan, args.dynamics_factor, args.host, args.grasp_force_n)))
        run(plan, args.host, args.dynamics_factor, args.grasp_force_n, confirm=not args.yes)
    except PlanError as exc:
        print(f"Error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("Error: aborted", file=sys.stderr)
        return 1
    except Exception as exc:  # franky's network, control and reflex errors: one line, not a traceback
        print(f"Error: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
