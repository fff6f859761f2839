#!/usr/bin/env python3
"""Run the verified trajectory on a Franka Panda with franky (`pip install franky-control`).

Reads trajectory_panda.json next to this file (written by `fab verify` with trajectory_panda.csv and
the ROS 2 trajectory_panda_ros2.yaml of the same motion). Then:
  1. moves the arm to the trajectory's start pose (JointMotion) and waits for Enter;
  2. follows the trajectory (JointWaypointMotion through the states its jerk-limited segments join,
     each segment given its planned duration as minimum time) under a low relative dynamics factor,
     and issues each gripper command at its time (grasp: close with force; open: to full opening);
  3. ends at rest at the last waypoint.

The trajectory was planned within `planning_fraction` (0.5) of every Franka limit, so the default
dynamics factor, that fraction, keeps its verified timing while capping the robot at half its limits.
A lower factor stretches the timing by planning_fraction / factor (gripper times too): gentler, but
not what was simulated (in simulation the drawer and bucket tasks fail when slowed 2x). Place the
object as report.json's `robot` section says before running. `--dry-run` prints what would happen and
moves nothing; it needs neither franky nor a robot. Written against franky-control 2.0.0.

    python run_on_franka.py --dry-run
    python run_on_franka.py --host 172.16.0.2
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
JSON_FILE = "trajectory_panda.json"
OPEN_WIDTH_M = 0.08  # the Franka Hand's full opening
GRIPPER_SPEED_M_S = 0.05
GRASP_EPSILON_M = 0.1  # grasp counts whatever the width the fingers close on
REST_TOLERANCE = 1e-9


class PlanError(Exception):
    """The trajectory file next to this script is missing or not what fab verify writes."""


def load_plan(folder: Path) -> dict:
    """Waypoints (times, positions, velocities), gripper events and placement from `folder`'s JSON."""
    path = folder / JSON_FILE
    if not path.is_file():
        raise PlanError(f"{path} is missing: run this script from the export folder fab verify wrote")
    try:
        meta = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise PlanError(f"cannot read {path}: {str(exc).splitlines()[0]}") from None
    waypoints = meta.get("franky_waypoints") if isinstance(meta, dict) else None
    events = meta.get("gripper_events") if isinstance(meta, dict) else None
    try:
        times, positions, velocities = (waypoints[k] for k in ("time_s", "positions_rad", "velocities_rad_s"))
        ok = (len(times) == len(positions) == len(velocities) >= 2 and all(len(q) == 7 for q in positions)
              and all(len(v) == 7 for v in velocities) and all(times[i + 1] > times[i] for i in range(len(times) - 1)))
    except (TypeError, KeyError):
        ok = False
    if not ok:
        raise PlanError(f"{path} has no franky_waypoints of 7 joints: re-run fab verify or fab robot-files")
    if not isinstance(events, list) or not events:
        raise PlanError(f"{path} has no gripper_events")
    if any(abs(v) > REST_TOLERANCE for v in velocities[0] + velocities[-1]):
        raise PlanError(f"{path}: the trajectory does not start and end at rest; refusing to run it")
    return {"times_s": times, "positions": positions, "velocities": velocities, "events": events,
            "planning_fraction": float(meta.get("planning_fraction", 0.5)),
            "object_pose": meta.get("object_pose_in_robot_base"), "duration_s": times[-1],
            "warnings": [c.get("where") or c.get("name") for c in meta.get("checks", [])
                         if isinstance(c, dict) and not c.get("passed", True)]}


def stretch_of(plan: dict, factor: float) -> float:
    """How much slower than planned (and verified) the robot runs at dynamics factor `factor`."""
    return max(1.0, plan["planning_fraction"] / factor)


def describe(plan: dict, factor: float, host: str | None, force_n: float) -> list[str]:
    stretch = stretch_of(plan, factor)
    timing = ("the timing verified in simulation" if stretch == 1.0 else
              f"{stretch:.2g}x slower than verified in simulation (not what was simulated)")
    lines = [f"robot {host or '(no --host given)'}, relative dynamics factor {factor:g}: "
             f"{plan['duration_s'] * stretch:.2f} s, {timing}"]
    if plan["object_pose"]:
        lines.append(f"object base in the robot base frame (m): {_row(plan['object_pose']['xyz_m'])}, "
                     f"quaternion xyzw {_row(plan['object_pose']['xyzw'])}")
    lines.append(f"1. move to the start pose {_row(plan['positions'][0])} rad (JointMotion), wait for Enter")
    lines.append(f"2. follow {len(plan['positions']) - 1} waypoints (JointWaypointMotion), gripper commands "
                 "on the way:")
    for event in plan["events"]:
        what = f"grasp (close with {force_n:g} N)" if event["command"] == "grasp" else f"open to {OPEN_WIDTH_M} m"
        lines.append(f"   at {event['time_s'] * stretch:6.2f} s: {what}")
    lines.append(f"3. end at rest at {_row(plan['positions'][-1])} rad")
    lines += [f"warning: {w}" for w in plan["warnings"]]
    return lines


def _row(values) -> str:
    return "[" + ", ".join(f"{v:.4f}" for v in values) + "]"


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
    stretch = stretch_of(plan, factor)
    waypoints = []
    for i in range(1, len(plan["positions"])):
        velocity = [v / stretch for v in plan["velocities"][i]]
        duration_ms = int(round((plan["times_s"][i] - plan["times_s"][i - 1]) * stretch * 1000.0))
        waypoints.append(franky.JointWaypoint(franky.JointState(plan["positions"][i], velocity),
                                              minimum_time=franky.Duration(duration_ms)))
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
    parser.add_argument("--dynamics-factor", type=float, default=None,
                        help="relative dynamics factor in (0, 1] [the trajectory's planning fraction, 0.5]")
    parser.add_argument("--grasp-force-n", type=float, default=40.0,
                        help="grasp force, N (the Franka Hand holds 70 N continuously) [40]")
    parser.add_argument("--dry-run", action="store_true", help="print what would happen; move nothing")
    parser.add_argument("--yes", action="store_true", help="do not wait for Enter at the start pose")
    parser.add_argument("--accept-warnings", action="store_true",
                        help="run even when the trajectory breaks a warning check (a joint past libfranka's range)")
    parser.add_argument("--folder", type=Path, default=HERE, help="where trajectory_panda.json is [this file's]")
    args = parser.parse_args(argv)
    try:
        plan = load_plan(args.folder)
        factor = plan["planning_fraction"] if args.dynamics_factor is None else args.dynamics_factor
        if not 0.0 < factor <= 1.0:
            raise PlanError(f"--dynamics-factor must be in (0, 1], got {factor:g}")
        if not 0.0 < args.grasp_force_n <= 70.0:
            raise PlanError(f"--grasp-force-n must be in (0, 70] N, got {args.grasp_force_n:g}")
        if args.dry_run:
            print("dry run: nothing moves")
            print("\n".join(describe(plan, factor, args.host, args.grasp_force_n)))
            return 0
        if not args.host:
            raise PlanError("--host is needed to run on the robot (or --dry-run)")
        if plan["warnings"] and not args.accept_warnings:
            # libfranka would stop the arm mid-task there (a reflex): better not to start
            raise PlanError(f"the trajectory breaks a check ({plan['warnings'][0]}): not run; "
                            "--accept-warnings runs it anyway")
        print("\n".join(describe(plan, factor, args.host, args.grasp_force_n)))
        run(plan, args.host, factor, args.grasp_force_n, confirm=not args.yes)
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
