"""End effectors: the Franka Panda (parallel-jaw gripper on its 7-DoF arm) and a Barrett-like hand.

Both take the same command each control step: a desired end-effector pose (world frame, metres and
an xyzw quaternion) and a binary gripper command, and both report per-finger contact flags. The
end-effector point is the Panda's grasp target (0.105 m past the hand) and, for the Barrett hand,
the point between its closed fingertips (0.05 m above the palm).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learn.common.names import HANDS
from learn.objects.folders import OBJECTS_DIR
from learn.sim import bullet_records as bullet
from learn.sim.barrett_model import FINGERS, PALM_HEIGHT_M
from learn.sim.simulator import Sim

FINGER_FRICTION = 1.0  # PyBullet multiplies the two bodies' coefficients; the adaptation sets the product


class HandError(ValueError):
    """An unknown hand."""


@dataclass
class HandState:
    position_m: np.ndarray  # (3,)
    orientation_xyzw: np.ndarray  # (4,)
    gripper_closed: bool


@dataclass(frozen=True)
class HandCommand:
    """What a hand was last told, in its own low-level terms, so that it can be replayed open loop.

    Panda: the 7 arm joint targets (rad) from IK; Barrett: the palm's target position (3, m) and
    orientation (4, xyzw). `close` is the gripper command.
    """

    targets: tuple[float, ...]
    close: bool


class Hand:
    name: str
    n_fingers: int

    def __init__(self, sim: Sim):
        self.sim = sim
        self.closed = False
        self.last_command: HandCommand | None = None

    def apply(self, command: HandCommand) -> None:
        """Send a recorded low-level command again (open-loop replay)."""
        raise NotImplementedError

    def finger_links(self) -> list[tuple[int, ...]]:
        raise NotImplementedError

    def finger_contacts(self, body: int, links: set[int]) -> np.ndarray:
        """(n_fingers,) flags: does each finger touch any of `links` of `body`?"""
        flags = np.zeros(self.n_fingers, dtype=bool)
        fingers = self.finger_links()
        for contact in bullet.contact_points(self.sim.p, bodyA=self.body, bodyB=body):
            if contact.link_b in links:
                for i, finger in enumerate(fingers):
                    if contact.link_a in finger:
                        flags[i] = True
        return flags


class PandaHand(Hand):
    """The Panda arm from pybullet_data, driven by inverse kinematics and joint PD (position) control.

    PyBullet ignores the finger <mimic>, so a gear constraint (ratio -1) couples the two fingers.
    """

    name = "panda"
    n_fingers = 2
    ARM_JOINTS = tuple(f"panda_joint{i}" for i in range(1, 8))
    FINGER_JOINT_NAMES = ("panda_finger_joint1", "panda_finger_joint2")
    EE_LINK_NAME = "panda_grasptarget"
    ARM_FORCES_N_M = [87.0] * 4 + [12.0] * 3
    GRIP_FORCE_N = 40.0
    GEAR_FORCE_N = 50.0  # the finger coupling's strength, above the grip force so it holds
    GEAR_ERP = 0.1
    IK_ITERATIONS = 20  # each control step starts from the last solution, 4 cm away at most
    OPEN_M = 0.04
    SEED = [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785]  # elbow up, hand down: reset's IK starts here

    def __init__(self, sim: Sim):
        super().__init__(sim)
        p = sim.p
        self.body = p.loadURDF("franka_panda/panda.urdf", useFixedBase=True, flags=p.URDF_USE_INERTIA_FROM_FILE)
        joints = bullet.joint_names(p, self.body)
        self.arm_joints = [joints[name] for name in self.ARM_JOINTS]
        self.finger_joints = tuple(joints[name] for name in self.FINGER_JOINT_NAMES)
        self.ee_link = bullet.link_names(p, self.body)[self.EE_LINK_NAME]
        left, right = self.finger_joints  # a finger's link has its joint's index
        gear = p.createConstraint(self.body, left, self.body, right, p.JOINT_GEAR, [1, 0, 0], [0, 0, 0], [0, 0, 0])
        p.changeConstraint(gear, gearRatio=-1, erp=self.GEAR_ERP, maxForce=self.GEAR_FORCE_N)
        info = [bullet.joint_info(p, self.body, j) for j in self.arm_joints]
        self.lower = [i.lower_limit for i in info]
        self.upper = [i.upper_limit for i in info]
        for link in self.finger_joints:
            p.changeDynamics(self.body, link, lateralFriction=FINGER_FRICTION)

    def finger_links(self):
        return [(link,) for link in self.finger_joints]

    def reset(self, position_m, orientation_xyzw) -> None:
        """Teleport the arm to joint angles that put the grasp target at the given pose, gripper open."""
        p = self.sim.p
        q = list(self.SEED)
        for _ in range(10):
            for j, angle in zip(self.arm_joints, q, strict=True):
                p.resetJointState(self.body, j, angle)
            q = self._ik(position_m, orientation_xyzw)
        for j in self.finger_joints:
            p.resetJointState(self.body, j, self.OPEN_M)
        self.closed = False
        self.command(position_m, orientation_xyzw, False, q=q)

    def _ik(self, position_m, orientation_xyzw) -> list[float]:
        """Joint angles for the pose, found from the arm's current angles and clipped to the limits.

        PyBullet's null-space IK ignores the limits near the base and jumps between branches, so the
        local solve from the current state (continuous from step to step) is used instead.
        """
        q = self.sim.p.calculateInverseKinematics(
            self.body, self.ee_link, list(position_m), list(orientation_xyzw),
            maxNumIterations=self.IK_ITERATIONS, residualThreshold=1e-4,
        )[:7]
        return list(np.clip(q, self.lower, self.upper))

    def command(self, position_m, orientation_xyzw, close: bool, q=None) -> None:
        if q is None:
            q = self._ik(position_m, orientation_xyzw)
        self.command_joints(q, close)

    def command_joints(self, q, close: bool) -> None:
        """Joint PD targets for the arm (7, rad) and the gripper command."""
        p = self.sim.p
        q = [float(v) for v in q]
        p.setJointMotorControlArray(self.body, self.arm_joints, p.POSITION_CONTROL, targetPositions=q,
                                    forces=self.ARM_FORCES_N_M)
        self.closed = bool(close)
        target = 0.0 if close else self.OPEN_M
        p.setJointMotorControlArray(self.body, list(self.finger_joints), p.POSITION_CONTROL,
                                    targetPositions=[target, target], forces=[self.GRIP_FORCE_N] * 2)
        self.last_command = HandCommand(tuple(q), self.closed)

    def apply(self, command: HandCommand) -> None:
        self.command_joints(command.targets, command.close)

    def joint_positions(self) -> np.ndarray:
        """(7,) measured arm joint angles, rad."""
        return np.asarray([s.position for s in bullet.joint_states(self.sim.p, self.body, self.arm_joints)])

    def finger_width_m(self) -> float:
        """Measured opening between the two fingers, metres (each finger travels 0 .. OPEN_M)."""
        return float(sum(s.position for s in bullet.joint_states(self.sim.p, self.body, self.finger_joints)))

    def state(self) -> HandState:
        link = bullet.link_state(self.sim.p, self.body, self.ee_link)
        return HandState(np.asarray(link.frame_position), np.asarray(link.frame_orientation), self.closed)


class BarrettHand(Hand):
    """The BH8-like hand of `objects/barrett`, floating: a fixed constraint to the world carries the palm.

    The spread joint is held at 0 (the two spread fingers face the fixed one), so the hand closes
    like a wide three-finger gripper; the gripper command drives the proximal joints to 0 or
    CLOSED_RAD and the distal joints to a third of that.
    """

    name = "barrett"
    n_fingers = 3
    EE_OFFSET_M = PALM_HEIGHT_M + 0.05
    # Proximal target when closed: 92 deg meets a 4 cm sleeve or an 8 mm bar with the fingers' force;
    # 2.2 rad (126 deg) slammed the fingers past the part and tipped the bucket over at closing
    # (its scripted demonstration 1/8 -> 8/8; drawer and box 8/8 either way).
    CLOSED_RAD = 1.6
    CARRY_FORCE_N = 400.0
    FLEX_FORCE_N_M = 8.0  # proximal joints; the distal ones get half
    SPREAD_FORCE_N_M = 5.0  # holds the spread joints at 0

    def __init__(self, sim: Sim):
        super().__init__(sim)
        p = sim.p
        self.body = p.loadURDF(str(OBJECTS_DIR / "barrett" / "barrett_hand.urdf"), basePosition=[0, 0, 1])
        names = bullet.joint_names(p, self.body)
        self.spread = [names[f"{f}_spread"] for f in FINGERS]
        self.proximal = [names[f"{f}_flex"] for f in FINGERS]
        self.distal = [names[f"{f}_tip"] for f in FINGERS]
        self._fingers = [(names[f"{f}_flex"], names[f"{f}_tip"]) for f in FINGERS]
        for link in self.proximal + self.distal:
            p.changeDynamics(self.body, link, lateralFriction=FINGER_FRICTION)
        self.carrier = p.createConstraint(self.body, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0], [0, 0, 1])

    def finger_links(self):
        return self._fingers

    def _palm_pose(self, position_m, orientation_xyzw):
        rot = np.asarray(self.sim.p.getMatrixFromQuaternion(orientation_xyzw)).reshape(3, 3)
        return np.asarray(position_m) - rot[:, 2] * self.EE_OFFSET_M

    def reset(self, position_m, orientation_xyzw) -> None:
        p = self.sim.p
        palm = self._palm_pose(position_m, orientation_xyzw)
        p.resetBasePositionAndOrientation(self.body, palm.tolist(), list(orientation_xyzw))
        p.resetBaseVelocity(self.body, [0, 0, 0], [0, 0, 0])
        for j in self.spread + self.proximal + self.distal:
            p.resetJointState(self.body, j, 0.0)
        self.command(position_m, orientation_xyzw, False)

    def command(self, position_m, orientation_xyzw, close: bool) -> None:
        p = self.sim.p
        palm = self._palm_pose(position_m, orientation_xyzw)
        p.changeConstraint(self.carrier, palm.tolist(), list(orientation_xyzw), maxForce=self.CARRY_FORCE_N)
        self.closed = bool(close)
        flex = self.CLOSED_RAD if close else 0.0
        p.setJointMotorControlArray(self.body, self.spread, p.POSITION_CONTROL, targetPositions=[0.0] * 3,
                                    forces=[self.SPREAD_FORCE_N_M] * 3)
        p.setJointMotorControlArray(self.body, self.proximal, p.POSITION_CONTROL, targetPositions=[flex] * 3,
                                    forces=[self.FLEX_FORCE_N_M] * 3)
        p.setJointMotorControlArray(self.body, self.distal, p.POSITION_CONTROL, targetPositions=[flex / 3] * 3,
                                    forces=[self.FLEX_FORCE_N_M / 2] * 3)
        self.last_command = HandCommand(tuple(float(v) for v in (*position_m, *orientation_xyzw)), self.closed)

    def apply(self, command: HandCommand) -> None:
        self.command(command.targets[:3], command.targets[3:], command.close)

    def state(self) -> HandState:
        p = self.sim.p
        pos, orn = p.getBasePositionAndOrientation(self.body)
        rot = np.asarray(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        return HandState(np.asarray(pos) + rot[:, 2] * self.EE_OFFSET_M, np.asarray(orn), self.closed)


HAND_CLASSES: dict[str, type[Hand]] = {"panda": PandaHand, "barrett": BarrettHand}
"""every hand of `learn.common.names.HANDS`, by name"""


def make_hand(name: str, sim: Sim) -> Hand:
    if name not in HAND_CLASSES:
        raise HandError(f"unknown hand {name!r}; choose one of {list(HANDS)}")
    return HAND_CLASSES[name](sim)
