"""`fab robot-files`: the robot's files of a verified Panda export, made again without verifying again.

The exported trajectory's seed (report.json's `trajectory.source.seed`) is rolled out closed loop on
the exported part (deterministic), planned and replayed as `fab verify` does; the plan must reproduce
the folder's trajectory_panda.csv exactly, so the new files describe the motion that was verified. An
export without a joint trajectory (the Barrett hand, or a part that solved nothing) is refused with
one line and nothing written, and so is a trajectory_panda.csv outside libfranka's joint range (its
seed now plans to another motion, which `fab verify` must judge). The report's open-loop verdict is
kept as recorded (a report from before it says so): measuring it takes every seed, which is `fab
verify`'s job.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from learn.common.atomic_files import write_json_atomic

from . import assembly
from .export import REPORT_FILE, file_hashes
from .handoff import check_unchanged, resolve_run
from .robot_handoff import TRAJECTORY_CSV_FILE, RobotFiles, RobotFilesError, build_robot_files, write_robot_files
from .robot_trajectory import NO_TRAJECTORY_REASON, plan_and_replay
from .trajectory import JointLimits, TrajectoryError, refuse_outside_range, to_csv
from .verify import Condition, exported_adaptation, load_run, make_env, read_report, run_closed_loop

UNRECORDED_VERDICT = {"verdict": "not measured",
                      "reason": "this report predates the open-loop verdict: `fab verify` measures it"}


def refresh_robot_files(folder: Path, run_dir: Path | None = None) -> RobotFiles:
    """Write the robot files into `folder` and their sections into its report.json; RobotFilesError
    (nothing written) when the folder has no trajectory or the trajectory cannot be made again."""
    folder = Path(folder)
    report = read_report(folder)
    section = report.get("trajectory")
    if not isinstance(section, dict):
        raise RobotFilesError(f"{folder} is not verified (report.json has no trajectory): run fab verify first; "
                              "nothing was written")
    if report["hand"] != "panda":
        raise RobotFilesError(f"{folder} has no joint trajectory ({NO_TRAJECTORY_REASON}): no robot files; "
                              "nothing was written")
    if not section.get("file"):
        raise RobotFilesError(f"{folder} has no joint trajectory ({section.get('reason', 'none was made')}): "
                              "no robot files; nothing was written")
    source = section.get("source") if isinstance(section.get("source"), dict) else {}
    seed, tried = source.get("seed"), source.get("seeds_tried")
    if not isinstance(seed, int) or isinstance(seed, bool):
        raise RobotFilesError(f"{folder / REPORT_FILE} names no seed for its trajectory (trajectory.source.seed): "
                              "run fab verify instead; nothing was written")
    tried = tried if isinstance(tried, list) and all(isinstance(s, int) for s in tried) else None
    check_unchanged(folder, report)
    csv_path = folder / TRAJECTORY_CSV_FILE
    _refuse_committed_outside_range(csv_path)
    run = load_run(resolve_run(report, run_dir, folder), report)
    replay = plan_and_replay(folder, run, seed, _rollout(folder, run, seed))
    if replay.plan is None or not csv_path.is_file() or to_csv(replay.plan) != csv_path.read_text():
        raise RobotFilesError(f"seed {seed} no longer plans to {csv_path} (the run, simulator or planner changed): "
                              "run fab verify instead; nothing was written")
    step_s = run.config.env.episode_s / run.config.env.control_steps
    recorded = section.get("open_loop")
    files = build_robot_files([replay], replay, recorded if isinstance(recorded, dict) else UNRECORDED_VERDICT, run,
                              step_s, seeds_tried=tried)
    write_robot_files(folder, files)
    report["trajectory"], report["robot"] = files.trajectory, files.robot
    assembly.write_assembly(folder, report)  # the page shows the placement and start angles
    report["files_sha256"] = file_hashes(folder)
    write_json_atomic(folder / REPORT_FILE, report)
    return files


def _refuse_committed_outside_range(csv_path: Path) -> None:
    """RobotFilesError when the folder's trajectory_panda.csv leaves libfranka's joint range (an export
    from before positions were held to it): a new one is planned inside it, which only `fab verify`
    can judge, so the old one is not kept under new files."""
    if not csv_path.is_file():
        return
    q_rad = np.loadtxt(csv_path, delimiter=",", skiprows=1, ndmin=2)[:, 1:8]
    try:
        refuse_outside_range(q_rad, JointLimits(), str(csv_path))
    except TrajectoryError as exc:
        raise RobotFilesError(f"{exc}. fab verify plans and judges one within it; nothing was written") from exc


def _rollout(folder: Path, run, seed: int):
    torch.set_num_threads(1)  # as verification's workers ran it: the same actions to the last bit
    policy = run.net_spec.build()
    policy.load_state_dict({k: torch.from_numpy(v) for k, v in run.weights.items()})
    env = make_env(run.config.env, Condition("exported", "closed", exported_adaptation(folder)))
    try:
        return run_closed_loop(env, policy, run.design_action, seed)
    finally:
        env.close()
