"""`learn object check`: can the Panda do an object folder's task where its layout puts it?

The checks, on the bare object in a simulator of their own (`Sim`), placed as the environment places it:
- the task joint's range holds the target, and a position motor (the joint's effort limit) drives the
  joint from 0 to the target: nothing blocks it (the floor, the object's other links);
- the attachment frame moves with the joint, and stays inside the environment's workspace
  (`learn.sim.envs.WORKSPACE_M`) from 0 to the target (beyond the target, up to the joint's upper limit,
  leaving it is a warning: the task does not need it);
- a sphere of PROBE_RADIUS_M GRASP_OUT_M in front of a face site, where a part on it is grasped, is
  clear of the object at the start and at the target (a face inside a cabinet is not);
- the Panda's IK (`PandaHand.reset`, as the environment's start) puts its end-effector point within
  REACH_TOLERANCE_M of the layout's start and of a pose GRASP_OUT_M in front of the site (out along a
  face's normal; on a rod, the rod), with the start's hand orientation, at the joint's start and at
  the target.
Then `render_check` draws the environment (robot, object, the primitive space's default part) at the
start and at the target, side by side.

Metres and radians, world frame (the robot's base at the origin).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from learn.objects.catalogue import ObjectError, ObjectSpec, load_object
from learn.sim import bullet_records as bullet
from learn.sim.simulator import Sim

REACH_TOLERANCE_M = 0.01
GRASP_OUT_M = 0.03
PROBE_RADIUS_M = 0.01
DRIVE_S = 2.0
DEFAULT_DRIVE_FORCE = 100.0  # N or N m, for a joint whose URDF gives no effort limit
MOVES_M = 0.005
MOVES_RAD = 0.05
SAMPLES = 21


@dataclass(frozen=True)
class CheckRow:
    """One line of the table: what was checked, what was measured, "ok" | "warn" | "FAIL", and for a
    FAIL the sentence that says why."""

    check: str
    value: str
    status: str
    reason: str = ""


@dataclass(frozen=True)
class ObjectCheck:
    spec: ObjectSpec
    rows: tuple[CheckRow, ...]

    @property
    def failures(self) -> tuple[CheckRow, ...]:
        return tuple(r for r in self.rows if r.status == "FAIL")


class _Scene:
    """The bare object where its layout puts it, the Panda loaded afterwards (`add_panda`)."""

    def __init__(self, spec: ObjectSpec):
        self.spec = spec
        self.sim = Sim()
        p = self.sim.p
        flags = p.URDF_USE_INERTIA_FROM_FILE
        if spec.self_collision:
            flags |= p.URDF_USE_SELF_COLLISION | p.URDF_USE_SELF_COLLISION_INCLUDE_PARENT
        self.body = p.loadURDF(str(spec.urdf_path), list(spec.layout.object_xyz_m), list(spec.layout.object_xyzw),
                               useFixedBase=spec.fixed_base, flags=flags)
        self.joints = bullet.joint_names(p, self.body)
        self.link = bullet.link_names(p, self.body)[spec.attach_link]
        self.joint = self.joints[spec.state.joint]
        self.moving = [j for j in range(p.getNumJoints(self.body))
                       if bullet.joint_info(p, self.body, j).type != p.JOINT_FIXED]
        self.hand = None
        self.set_joint(0.0)

    def set_joint(self, value: float) -> None:
        p = self.sim.p
        for j in self.moving:
            p.resetJointState(self.body, j, value if j == self.joint else 0.0, 0.0)
            p.setJointMotorControl2(self.body, j, p.VELOCITY_CONTROL, force=0.0)

    def site_pose(self) -> np.ndarray:
        """4 x 4 world pose of the attachment frame."""
        state = bullet.link_state(self.sim.p, self.body, self.link)
        link = np.eye(4)
        link[:3, :3] = np.asarray(self.sim.p.getMatrixFromQuaternion(state.frame_orientation)).reshape(3, 3)
        link[:3, 3] = state.frame_position
        return link @ self.spec.attach_transform()

    def covering_links(self, position_m, radius_m: float) -> list[str]:
        """The object's links that a sphere of `radius_m` at `position_m` touches or overlaps."""
        p = self.sim.p
        shape = p.createCollisionShape(p.GEOM_SPHERE, radius=radius_m)
        probe = p.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=shape, basePosition=list(position_m))
        try:
            hits = {c.link_b for c in bullet.closest_points(p, probe, self.body, 0.0)}
        finally:
            p.removeBody(probe)
        names = {index: name for name, index in bullet.link_names(p, self.body).items()}
        names[-1] = p.getBodyInfo(self.body)[0].decode()  # (base link name, body name)
        return sorted(names[i] for i in hits)

    def add_panda(self) -> None:
        from learn.sim.hands import PandaHand

        self.hand = PandaHand(self.sim)

    def reach_error_m(self, position_m, orientation_xyzw) -> float:
        """How far the Panda's end-effector point ends from `position_m` when reset to the pose."""
        self.hand.reset(np.asarray(position_m, dtype=float), orientation_xyzw)
        return float(np.linalg.norm(self.hand.state().position_m - np.asarray(position_m)))

    def close(self) -> None:
        self.sim.close()


def check_object(folder: Path) -> ObjectCheck:
    """Run the checks on an object folder (or a built-in object's name); ObjectError if it does not load."""
    spec = load_object(str(folder))
    if spec.state.kind != "joint":
        raise ObjectError(f"{folder}: learn object check covers joint tasks (state.kind 'joint'), not "
                          f"{spec.state.kind!r}")
    scene = _Scene(spec)
    try:
        rows = [*_joint_rows(scene), *_workspace_rows(scene)]
        scene.add_panda()
        rows += _reach_rows(scene)
    finally:
        scene.close()
    return ObjectCheck(spec=spec, rows=tuple(rows))


def _joint_rows(scene: _Scene) -> list[CheckRow]:
    spec, p = scene.spec, scene.sim.p
    state, unit = spec.state, spec.state.unit
    info = bullet.joint_info(p, scene.body, scene.joint)
    lower, upper = info.lower_limit, info.upper_limit
    rows = []
    in_range = lower <= 0.0 < state.target <= upper
    rows.append(CheckRow("joint range", f"0 .. {state.target:g} {unit} of [{lower:g}, {upper:g}]",
                         "ok" if in_range else "FAIL",
                         "" if in_range else f"the target {state.target:g} {unit} is outside the range of joint "
                                             f"{state.joint!r}, 0 to {upper:g} {unit}"))
    scene.set_joint(0.0)
    force = info.max_force if info.max_force > 0 else DEFAULT_DRIVE_FORCE
    p.setJointMotorControl2(scene.body, scene.joint, p.POSITION_CONTROL, targetPosition=state.target, force=force)
    steps = int(round(DRIVE_S / scene.sim.physics.dt_s))
    reached_s = None
    value = 0.0
    for step in range(steps):
        scene.sim.step(1)
        value = bullet.joint_position(p, scene.body, scene.joint)
        if abs(value - state.target) <= state.tolerance:
            reached_s = (step + 1) * scene.sim.physics.dt_s
            break
    if reached_s is not None:
        rows.append(CheckRow("joint moves", f"within tolerance at {value:.3g} {unit} after {reached_s:.2f} s", "ok"))
    else:
        rows.append(CheckRow("joint moves", f"stuck at {value:.3g} {unit}", "FAIL",
                             f"joint {state.joint!r} driven toward {state.target:g} {unit} ({force:g} N or N m) "
                             f"stops at {value:.3g} {unit}: something blocks it (the floor? another link?)"))
    scene.set_joint(0.0)
    return rows


def _workspace_rows(scene: _Scene) -> list[CheckRow]:
    from learn.sim.envs import WORKSPACE_M

    spec = scene.spec
    state, unit = spec.state, spec.state.unit
    upper = bullet.joint_info(scene.sim.p, scene.body, scene.joint).upper_limit
    task = np.linspace(0.0, state.target, SAMPLES)
    beyond = np.linspace(state.target, max(upper, state.target), SAMPLES // 2)
    poses = {}
    for value in np.concatenate([task, beyond]):
        scene.set_joint(float(value))
        poses[float(value)] = scene.site_pose()
    scene.set_joint(0.0)
    start, end = poses[0.0], poses[float(state.target)]
    moved_m = float(np.linalg.norm(end[:3, 3] - start[:3, 3]))
    turned_rad = float(np.arccos(np.clip((np.trace(start[:3, :3].T @ end[:3, :3]) - 1.0) / 2.0, -1.0, 1.0)))
    moves = moved_m >= MOVES_M or turned_rad >= MOVES_RAD
    reason = "" if moves else (f"the site does not move when joint {state.joint!r} goes to {state.target:g} {unit}: "
                               f"is attach_link {spec.attach_link!r} the link the joint moves?")
    rows = [CheckRow("site moves", f"{moved_m * 1e3:.0f} mm, {np.degrees(turned_rad):.0f} deg",
                     "ok" if moves else "FAIL", reason)]
    for label, values, status in (("site in workspace", task, "FAIL"), ("... up to the upper limit", beyond, "warn")):
        worst = max(((_outside_m(poses[float(v)][:3, 3], WORKSPACE_M), float(v)) for v in values))
        if worst[0] <= 0.0:
            rows.append(CheckRow(label, "inside", "ok"))
            continue
        where = poses[worst[1]][:3, 3]
        rows.append(CheckRow(label, f"{worst[0] * 1e3:.0f} mm out at {worst[1]:.3g} {unit}", status,
                             f"the site at joint {worst[1]:.3g} {unit} ({_v(where)} m) is {worst[0]:.2f} m outside "
                             f"the workspace {_v(WORKSPACE_M[0])} .. {_v(WORKSPACE_M[1])} m: move "
                             "layout.object_xyz_m"))
    return rows


def _outside_m(point: np.ndarray, box: np.ndarray) -> float:
    """How far a point lies outside an axis-aligned box (0 inside), metres."""
    return float(np.linalg.norm(np.maximum(box[0] - point, 0.0) + np.maximum(point - box[1], 0.0)))


def _reach_rows(scene: _Scene) -> list[CheckRow]:
    spec = scene.spec
    layout = spec.layout
    rows = [_reach_row(scene, "hand start", layout.ee_start_m, "the layout's hand start")]
    for when, value in (("start", 0.0), ("target", spec.state.target)):
        scene.set_joint(value)
        site = scene.site_pose()
        if spec.site.kind == "face":
            goal = site[:3, 3] + GRASP_OUT_M * site[:3, 2]
            covering = scene.covering_links(goal, PROBE_RADIUS_M)
            rows.append(CheckRow(f"site clear at {when}", ", ".join(covering) or "clear", "FAIL" if covering else "ok",
                                 f"the point {GRASP_OUT_M * 1e3:.0f} mm in front of the site at the {when} ({_v(goal)} "
                                 f"m) is within {PROBE_RADIUS_M * 1e3:.0f} mm of link {', '.join(covering)}: the face "
                                 "is covered (is it the face you meant?)"))
        else:
            goal = site[:3, 3]
        rows.append(_reach_row(scene, f"reach site at {when}", goal, f"the pose in front of the site at the {when}"))
    scene.set_joint(0.0)
    return rows


def _reach_row(scene: _Scene, label: str, goal, what: str) -> CheckRow:
    error = scene.reach_error_m(goal, scene.spec.layout.ee_start_xyzw)
    if error <= REACH_TOLERANCE_M:
        return CheckRow(label, f"{error * 1e3:.1f} mm off", "ok")
    shoulder = bullet.link_state(scene.sim.p, scene.hand.body, scene.hand.arm_joints[1]).frame_position
    distance = float(np.linalg.norm(np.asarray(goal) - np.asarray(shoulder)))
    return CheckRow(label, f"{error * 1e3:.0f} mm off", "FAIL",
                    f"the Panda's hand, oriented as at its start, ends {error:.2f} m from {what} ({_v(goal)} m, "
                    f"{distance:.2f} m from its shoulder): beyond its reach; move layout.object_xyz_m (or "
                    "layout.ee_start_m, layout.ee_start_xyzw)")


def _v(values) -> str:
    return "[" + ", ".join(f"{round(float(v), 2) + 0.0:.2f}" for v in values) + "]"


def render_check(spec: ObjectSpec, out: Path, width: int = 480, height: int = 360) -> None:
    """Write a PNG of the environment at the start (robot at its start pose, the primitive space's
    default part on the site) and at the target (the joint at the target, the hand in front of the
    site). Raises DesignError if the environment refuses the default part or the start."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from learn.common.atomic_files import replace_into
    from learn.design.print_cost import PAPER
    from learn.sim.envs import AdaptationEnv, EnvConfig

    env = AdaptationEnv(EnvConfig(task=str(spec.folder), hand="panda", design_space="primitive", cost=PAPER,
                                  init_noise_m=0.0))
    try:
        env.reset(seed=0)
        env.step({"design": np.zeros(env.space.dim)})
        images = [env.render(width, height)]
        p, body = env.sim.p, env.object_body
        joint = bullet.joint_names(p, body)[spec.state.joint]
        p.resetJointState(body, joint, spec.state.target, 0.0)
        site = env.site_pose()
        env.hand.reset(site[:3, 3] + GRASP_OUT_M * site[:3, 2], spec.layout.ee_start_xyzw)
        images.append(env.render(width, height))
    finally:
        env.close()
    state = spec.state
    figure, axes = plt.subplots(1, 2, figsize=(2 * width / 100, height / 100 + 0.4), dpi=100)
    for ax, image, title in zip(axes, images, (f"start: {state.joint} = 0 {state.unit}",
                                               f"target: {state.joint} = {state.target:g} {state.unit}"),
                                strict=True):
        ax.imshow(image)
        ax.set_title(title, fontsize=10)
        ax.axis("off")
    figure.suptitle(f"{spec.name}", fontsize=11)
    figure.tight_layout()
    try:
        replace_into(out, lambda tmp: figure.savefig(tmp, format="png"))
    finally:
        plt.close(figure)
