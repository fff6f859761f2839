"""Scripted demonstrations: waypoints, not learning, to show each task is solvable in simulation.

Each script reads the adaptation's pose from the environment after the design step and drives the
end effector through pre-grasp, approach, close and a task motion (pull, lift along the lid's arc,
swing the bail up and lift), always through the environment's own control action (deltas clipped to
[-1, 1]), so a demonstration obeys exactly the limits a learned policy has.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from learn.design.params import HandleParams, Params, PrimitiveParams
from learn.design.spaces import space_of
from learn.sim.envs import MAX_DP_M, MAX_DROT_RAD, AdaptationEnv

# Hand-picked adaptations that a parallel-jaw gripper can hold, per task.
DEMO_DESIGNS: dict[str, tuple[str, Params]] = {
    "drawer": ("primitive", PrimitiveParams(shape="cylinder", width_m=0.03, length_m=0.07)),
    "box": ("handle", HandleParams(r_major_m=0.05, r_minor_m=0.008)),
    "bucket": ("primitive", PrimitiveParams(shape="cylinder", width_m=0.04, length_m=0.08)),
}
# Where the practical objective (learn.design.print_cost.PRACTICAL) refuses the design above, the design the
# script still succeeds with inside its budgets, per (task, hand): the drawer knob of 18 x 45 mm opens
# the drawer 8 of 8 times for the Panda (the Barrett fingers need 16 x 50 mm). Elsewhere a demonstration
# start under the objective records the script with the run's own start design.
PRACTICAL_DEMO_DESIGNS: dict[tuple[str, str], tuple[str, Params]] = {
    ("drawer", "panda"): ("primitive", PrimitiveParams(shape="cylinder", width_m=0.018, length_m=0.045)),
    ("drawer", "barrett"): ("primitive", PrimitiveParams(shape="cylinder", width_m=0.016, length_m=0.05)),
}


class DemoError(ValueError):
    """An object without a scripted demonstration."""


@dataclass
class DemoResult:
    success: bool
    steps: int
    episode_return: float
    final_state: float
    observations: np.ndarray  # (steps, obs_dim) the observation before each control action
    actions: np.ndarray  # (steps, 7) the script's action there (before any execution noise)
    rewards: np.ndarray  # (steps,)


class _Episode:
    """Steps the environment with the script's actions, optionally executed with Gaussian noise on the
    arm (never on the gripper: a flicker of the binary command is not an error the script recovers
    from), and keeps (observation, script action, reward) of every control step."""

    def __init__(self, env: AdaptationEnv, obs: np.ndarray, noise_std: float, rng: np.random.Generator):
        self.env, self.obs, self.noise_std, self.rng = env, obs, noise_std, rng
        self.observations, self.actions, self.rewards = [], [], []
        self.info: dict = {}
        self.done = False

    def step(self, action: np.ndarray) -> None:
        executed = action.copy()
        if self.noise_std > 0.0:
            executed[:6] = np.clip(executed[:6] + self.noise_std * self.rng.standard_normal(6), -1.0, 1.0)
        self.observations.append(self.obs)
        self.actions.append(action)
        self.obs, reward, terminated, truncated, self.info = self.env.step({"control": executed})
        self.rewards.append(reward)
        self.done = terminated or truncated

    def result(self) -> DemoResult:
        return DemoResult(bool(self.info["success"]), len(self.rewards), float(np.sum(self.rewards)),
                          self.info["task_state"], np.asarray(self.observations, np.float32),
                          np.asarray(self.actions, np.float32), np.asarray(self.rewards, np.float32))


def grasp_offset_m(params: Params, site_kind: str) -> float:
    """How far along the site normal to hold the adaptation (metres): near its outer end, as its
    design space says."""
    return space_of(params).grasp_offset_m(params, site_kind)


def action_toward(env: AdaptationEnv, position_m, rotation: Rotation | None, close: bool) -> np.ndarray:
    state = env.hand.state()
    dp = (np.asarray(position_m) - state.position_m) / MAX_DP_M
    if rotation is None:
        drot = np.zeros(3)
    else:
        drot = (rotation * Rotation.from_quat(state.orientation_xyzw).inv()).as_rotvec() / MAX_DROT_RAD
    return np.clip(np.concatenate([dp, drot, [1.0 if close else -1.0]]), -1.0, 1.0)


def run_demo(env: AdaptationEnv, design_action, seed: int = 0, noise_std: float = 0.0,
             noise_seed: int = 0) -> DemoResult:
    """Run one scripted episode with the given design action; `noise_std` > 0 executes the script's
    arm actions with that much Gaussian noise (`learn.training.demo_start` clones such episodes)."""
    if not _scriptable(env.config.task, env.spec_obj.state):
        raise DemoError(f"{env.config.task} has no scripted demonstration: its task state is not a joint's position")
    env.reset(seed=seed)
    obs, _, _, _, _ = env.step({"design": np.asarray(design_action, dtype=float).reshape(-1) if len(design_action)
                                else np.zeros(1)})
    episode = _Episode(env, obs, noise_std, np.random.default_rng(noise_seed))
    site = env.site_pose()
    normal, origin = site[:3, 2], site[:3, 3]
    grasp = origin + normal * grasp_offset_m(env.params, env.spec_obj.site.kind)
    start_rot = Rotation.from_quat(env.hand.state().orientation_xyzw)
    approach = start_rot.as_matrix()[:, 2]
    plan = [(grasp - approach * 0.10, False, 8), (grasp, False, 6), (grasp, True, 3)]
    for target, close, n in plan:
        for _ in range(n):
            episode.step(action_toward(env, target, start_rot, close))
            if episode.done:
                return episode.result()
    motion = task_motion(env)
    grasped_at_rad = env.joint_angle(env.first_moving_joint)
    while not episode.done:
        target, rotation = motion(env, start_rot, grasped_at_rad)
        episode.step(action_toward(env, target, rotation, True))
    return episode.result()


def _pull_drawer(env: AdaptationEnv, start_rot: Rotation, grasped_at_rad: float):
    state = env.hand.state()
    return state.position_m + env.site_pose()[:3, 2] * MAX_DP_M, start_rot


def _rotate_about(env: AdaptationEnv, joint_name: str, step_rad: float, start_rot: Rotation):
    """Carry the hand around a joint axis: the grasp point turned `step_rad` further, hand turned with it."""
    pivot, axis = env.joint_pivot_axis(joint_name)
    angle = env.joint_angle(joint_name)
    turn = Rotation.from_rotvec(axis * step_rad)
    hand = env.hand.state().position_m
    return pivot + turn.apply(hand - pivot), Rotation.from_rotvec(axis * angle) * start_rot


TURN_LEAD_RAD = 0.6
"""how far the hand leads a lid or any revolute joint it turns (`_open_lid`'s figures)"""


def _open_lid(env: AdaptationEnv, start_rot: Rotation, grasped_at_rad: float):
    # The hand cannot turn with the lid to 90 deg (it would point back at the robot): it keeps its
    # orientation and lets the handle's bar roll between the fingers. It leads the lid by 0.6 rad:
    # 0.5-0.6 (6/8 Panda seeds; the others stall near 83 deg), 0.65 4/8 since the part weighs what
    # its print does, from 0.75 the grasp slips.
    target, _ = _rotate_about(env, "lid_hinge", TURN_LEAD_RAD, start_rot)
    return target, start_rot


def _lift_bucket(env: AdaptationEnv, start_rot: Rotation, grasped_at_rad: float):
    """Swing the bail up around its pivots, then lift straight up.

    The hand turns with the bail by half its angle: a hand that keeps its orientation twists the
    sleeve against the bail and drags the bucket over; one that follows fully runs out of wrist.
    """
    angle = env.joint_angle("bail_pivot")
    _, axis = env.joint_pivot_axis("bail_pivot")
    rotation = Rotation.from_rotvec(axis * 0.5 * (angle - grasped_at_rad)) * start_rot
    if angle < -0.15:
        target, _ = _rotate_about(env, "bail_pivot", min(0.35, -angle), start_rot)
        return target, rotation
    # Lift toward the target height, not past it: success is the bail's top within 1 cm of it, and a
    # hand that moves a full step (4 cm) at a time can jump over that window.
    rise = env.spec_obj.state.target - env.task_state()
    return env.hand.state().position_m + np.array([0.0, 0.0, rise]), rotation


TASK_MOTIONS = {"drawer": _pull_drawer, "box": _open_lid, "bucket": _lift_bucket}


def _turn_joint(env: AdaptationEnv, start_rot: Rotation, grasped_at_rad: float):
    """Any object's revolute task joint: the hand leads it toward its target along the joint's arc,
    keeping its orientation (the part turns between the fingers), as on the box's lid."""
    state = env.spec_obj.state
    lead = float(np.sign(state.target - env.joint_angle(state.joint))) * TURN_LEAD_RAD
    target, _ = _rotate_about(env, state.joint, lead, start_rot)
    return target, start_rot


def _slide_joint(env: AdaptationEnv, start_rot: Rotation, grasped_at_rad: float):
    """Any object's prismatic task joint: the hand pulls along the joint's axis toward its target."""
    state = env.spec_obj.state
    _, axis = env.joint_pivot_axis(state.joint)
    toward = float(np.sign(state.target - env.joint_angle(state.joint)))
    return env.hand.state().position_m + toward * axis * MAX_DP_M, start_rot


def _scriptable(task: str, state) -> bool:
    """A built-in task's own script, or any object whose task state is a joint's position (turned or
    slid by `_turn_joint` / `_slide_joint`, read from its description)."""
    return task in TASK_MOTIONS or state.kind == "joint"


def has_demonstration(task: str) -> bool:
    """Can `task` be scripted (checked before an environment exists, e.g. by a training config)?"""
    from learn.objects.catalogue import load_object

    return _scriptable(task, load_object(task).state)


def task_motion(env: AdaptationEnv):
    """The script's motion after the grasp (a scriptable task's): its own, else its joint kind's."""
    if env.config.task in TASK_MOTIONS:
        return TASK_MOTIONS[env.config.task]
    return _slide_joint if env.joint_is_prismatic(env.spec_obj.state.joint) else _turn_joint
