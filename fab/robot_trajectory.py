"""What the Panda runs, checked in simulation: timed trajectories replayed open loop, and their verdict.

For every verification seed the exported part solves closed loop, the rollout's commanded joint
targets are timed by `fab.trajectory.plan` (jerk-limited, within the Franka limits) and replayed open
loop on the exported part at their own timing, a joint target every physics step, as the robot's
1 kHz controller follows a file. Open-loop success is the fraction of all verification seeds whose
trajectory succeeds so; the verdict compares it with the exported part's closed-loop success
(`TRAJECTORY_FRACTION`). The exported trajectory is tried in `export_candidates` order (successes
first); `fab.robot_handoff.first_writable` takes the first whose files pass their checks. The
Barrett hand is driven floating, without joints: it has no trajectory and no open-loop verdict.
Frame: the Panda's base frame is the world's (the environment loads the arm at the origin,
unrotated); metres, radians, seconds.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from learn.sim import bullet_records as bullet

from . import trajectory
from .printability import Check
from .verdicts import TRAJECTORY_FRACTION
from .verify import Condition, Parity, exported_adaptation, make_env

REPLAY_HOLD_S = 1.0
"""after the trajectory ends the robot holds its last pose this long (the task may finish settling)"""
NO_TRAJECTORY_REASON = "the Barrett hand is driven floating: no joint trajectory"


@dataclass(frozen=True)
class SeedReplay:
    """One verification seed's trajectory and its open-loop replay on the exported part."""

    seed: int
    plan: trajectory.JointTrajectory | None  # None: no timing within the limits
    checks: tuple[Check, ...]
    success: bool
    object_pose: np.ndarray | None  # (4, 4) the object's base in the robot's base frame, metres
    steps: int  # control steps of the closed-loop rollout
    error: str | None = None


@dataclass(frozen=True)
class OpenLoopVerdict:
    """Whether the robot's open-loop replay keeps up with the closed-loop policy."""

    success: float | None  # open-loop success of the timed trajectories over all seeds; None: not measured
    closed_success: float
    fraction: float
    reason_unmeasured: str | None = None
    no_file: str | None = None  # why no trajectory could be written for the robot (then it fails)

    @property
    def passed(self) -> bool | None:
        """None: not part of the verdict (no trajectory, or the exported part solves nothing)."""
        if self.no_file is not None:
            return False
        if self.success is None:
            return None
        return self.success >= self.fraction * self.closed_success - 1e-12

    @property
    def reason(self) -> str:
        if self.no_file is not None:
            return f"no trajectory file for the robot: {self.no_file}"
        if self.success is None:
            return f"open-loop trajectory not judged: {self.reason_unmeasured}"
        side = ">=" if self.passed else "<"
        return (f"open-loop success of the timed trajectories {self.success:.2f} {side} {self.fraction:g} x "
                f"closed-loop success {self.closed_success:.2f}")

    def to_json(self) -> dict:
        return {"success": self.success, "closed_loop_success": self.closed_success, "fraction": self.fraction,
                "verdict": {True: "pass", False: "fail", None: "not applicable"}[self.passed], "reason": self.reason}


def replay_solved_seeds(folder: Path, run, parity: Parity) -> list[SeedReplay]:
    """Plan and replay the trajectory of every seed the exported part solves closed loop (in seed order)."""
    return [plan_and_replay(folder, run, seed, outcome)
            for seed, outcome in zip(parity.seeds, parity.result("exported").outcomes, strict=True) if outcome.success]


def plan_and_replay(folder: Path, run, seed: int, outcome) -> SeedReplay:
    """The timed trajectory of one closed-loop rollout (`fab.verify.EpisodeOutcome`) and its replay.

    Waypoints are the start pose and then the joint targets the rollout commanded at each control
    step (what the arm was told to reach in 0.125 s), not the lagging measured angles."""
    env_cfg = run.config.env
    step_s = env_cfg.episode_s / env_cfg.control_steps
    closed = np.array([c.close for c in outcome.commands], dtype=bool)
    waypoints = np.vstack([outcome.joints_rad[:1], [c.targets for c in outcome.commands]])
    options = trajectory.TrajectoryOptions()
    replay = None
    # Where the rollout leaves libfranka's range, its equivalents inside it in turn (`fab.trajectory`):
    # the first the replay succeeds with, else the last.
    for turn in trajectory.joint7_turns(waypoints, options.limits):
        try:
            plan, checks = trajectory.plan(waypoints, outcome.widths_m, closed, step_s, options, turn)
        except trajectory.TrajectoryError as exc:
            replay = SeedReplay(seed, None, (), False, None, int(outcome.steps), str(exc))
            continue
        success, pose = replay_in_sim(folder, run, seed, plan)
        replay = SeedReplay(seed, plan, tuple(checks), success, pose, int(outcome.steps))
        if success:
            break
    return replay


def export_candidates(replays: list[SeedReplay]) -> list[SeedReplay]:
    """The planned replays in the order their trajectory is tried for export: successes first."""
    planned = [r for r in replays if r.plan is not None]
    return [r for r in planned if r.success] + [r for r in planned if not r.success]


def open_loop_verdict(hand: str, parity: Parity, replays: list[SeedReplay], fraction: float) -> OpenLoopVerdict:
    closed = parity.exported
    if hand != "panda":
        return OpenLoopVerdict(None, closed, fraction, NO_TRAJECTORY_REASON)
    if closed == 0:
        return OpenLoopVerdict(None, closed, fraction, "the exported part solved no verification episode")
    return OpenLoopVerdict(sum(r.success for r in replays) / len(parity.seeds), closed, fraction)


def replay_in_sim(folder: Path, run, seed: int, plan: trajectory.JointTrajectory) -> tuple[bool, np.ndarray]:
    """Follow the timed trajectory open loop on the exported part, a joint target every physics step.

    Returns whether the task succeeds and the object's base pose (4, 4) in the robot's base frame as
    this seed placed it (the placement the trajectory is for)."""
    env = make_env(run.config.env, Condition("exported", "open", exported_adaptation(folder)))
    try:
        env.reset(seed=seed)
        env.step({"design": run.design_action})
        if plan.joint7_turn_rad != 0.0:  # the robot turns its hand at the start pose, before the motion
            env.sim.p.resetJointState(env.hand.body, env.hand.arm_joints[6], float(plan.q_rad[0, 6]), 0.0)
        pose = np.linalg.inv(_base_pose(env.sim.p, env.hand.body)) @ _base_pose(env.sim.p, env.object_body)
        dt_s = env.config.physics.dt_s
        check_every = env.config.substeps
        ticks = int(np.ceil((plan.duration_s + REPLAY_HOLD_S) / dt_s))
        for tick in range(ticks):
            k = min(int(round(tick * dt_s * (len(plan.t_s) - 1) / plan.duration_s)), len(plan.t_s) - 1)
            env.hand.command_joints(plan.q_rad[k], bool(plan.gripper_closed[k]))
            env.sim.step(1)
            if tick % check_every == check_every - 1 and env.is_success():
                return True, pose
        return bool(env.is_success()), pose
    finally:
        env.close()


def _base_pose(p, body: int) -> np.ndarray:
    """(4, 4) pose of a body's base link frame (its URDF frame) in the world, metres.

    PyBullet reports a base at its centre of mass: the link's inertial offset is taken back off."""
    position, orientation_xyzw = p.getBasePositionAndOrientation(body)
    inertial = bullet.dynamics_info(p, body, -1)
    com = _matrix(position, orientation_xyzw)
    return com @ np.linalg.inv(_matrix(inertial.local_inertial_position, inertial.local_inertial_orientation))


def _matrix(position, orientation_xyzw) -> np.ndarray:
    pose = np.eye(4)
    pose[:3, :3] = Rotation.from_quat(orientation_xyzw).as_matrix()
    pose[:3, 3] = position
    return pose


__all__ = ["TRAJECTORY_FRACTION", "SeedReplay", "OpenLoopVerdict", "replay_solved_seeds", "open_loop_verdict",
           "export_candidates",
           "replay_in_sim"]
