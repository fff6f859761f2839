"""PyBullet's query results by field name: `joint_info(p, body, j).axis`, not `getJointInfo(...)[13]`.

PyBullet returns plain tuples whose field order is documented only in its quickstart guide; these
named tuples spell that order out once (pybullet 3.2's layout). `p` is a `learn.sim.simulator.Client`.
"""

from __future__ import annotations

from typing import NamedTuple


class JointInfo(NamedTuple):
    index: int
    name: bytes
    type: int
    q_index: int
    u_index: int
    flags: int
    damping: float
    friction: float
    lower_limit: float
    upper_limit: float
    max_force: float
    max_velocity: float
    link_name: bytes  # the joint's child link
    axis: tuple  # in the child link's frame
    parent_frame_position: tuple
    parent_frame_orientation: tuple
    parent_index: int


class JointState(NamedTuple):
    position: float
    velocity: float
    reaction_forces: tuple
    applied_motor_torque: float


class LinkState(NamedTuple):
    com_position: tuple
    com_orientation: tuple
    local_inertial_position: tuple
    local_inertial_orientation: tuple
    frame_position: tuple  # the link's URDF frame, world coordinates
    frame_orientation: tuple


class ContactPoint(NamedTuple):
    """One row of getContactPoints or getClosestPoints."""

    flag: int
    body_a: int
    body_b: int
    link_a: int
    link_b: int
    position_on_a: tuple
    position_on_b: tuple
    normal_on_b: tuple  # points from B toward A
    distance: float  # negative: penetration
    normal_force: float
    lateral_friction_1: float
    lateral_friction_dir_1: tuple
    lateral_friction_2: float
    lateral_friction_dir_2: tuple


class DynamicsInfo(NamedTuple):
    mass: float
    lateral_friction: float
    local_inertia_diagonal: tuple
    local_inertial_position: tuple
    local_inertial_orientation: tuple
    restitution: float
    rolling_friction: float
    spinning_friction: float
    contact_damping: float
    contact_stiffness: float
    body_type: int
    collision_margin: float


def joint_info(p, body: int, joint: int) -> JointInfo:
    return JointInfo._make(p.getJointInfo(body, joint))


def joint_names(p, body: int) -> dict[str, int]:
    """Joint name -> joint index, for every joint of `body`."""
    return {joint_info(p, body, j).name.decode(): j for j in range(p.getNumJoints(body))}


def link_names(p, body: int) -> dict[str, int]:
    """Link name -> link index (a link's index is that of the joint above it)."""
    return {joint_info(p, body, j).link_name.decode(): j for j in range(p.getNumJoints(body))}


def joint_states(p, body: int, joints) -> list[JointState]:
    return [JointState._make(s) for s in p.getJointStates(body, list(joints))]


def joint_position(p, body: int, joint: int) -> float:
    return float(JointState._make(p.getJointState(body, joint)).position)


def link_state(p, body: int, link: int) -> LinkState:
    """The link's state with forward kinematics run on the current joint positions."""
    return LinkState._make(p.getLinkState(body, link, computeForwardKinematics=True))


def contact_points(p, **query) -> list[ContactPoint]:
    return [ContactPoint._make(c) for c in p.getContactPoints(**query)]


def closest_points(p, *args, **query) -> list[ContactPoint]:
    return [ContactPoint._make(c) for c in p.getClosestPoints(*args, **query)]


def dynamics_info(p, body: int, link: int) -> DynamicsInfo:
    return DynamicsInfo._make(p.getDynamicsInfo(body, link))
