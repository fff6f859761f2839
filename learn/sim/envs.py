"""The dual-MDP environment: one design step, then 40 control steps over 5 s (paper III-A, III-B).

`AdaptationEnv(EnvConfig(task, hand, design_space))` covers the six environments of the paper
(bucket | drawer | box) x (panda | barrett), for every design space (none | primitive | handle | mesh |
mesh_axes | chain).

Episode
    reset() -> observation with phase = 1 (design phase); nothing is simulated yet.
    step({"design": a_D, ...})  builds the adaptation from a_D in [-1, 1]^d, attaches it to the
        object's link with a fixed joint (a new URDF, as in the paper), places object and robot in
        their initial state and returns reward 0 (minus the print's price, when priced). A design that
        `fab export` could not mount on the site or print (`learn.design.mountability`) or one over the
        print-time budget is refused with a DesignError, which training scores as an invalid design.
        The "control" entry is ignored.
    step({"control": a_C, ...}) x 40: a_C = [dx, dy, dz, drx, dry, drz, grip] in [-1, 1]^7; the
        desired end-effector pose is the current one moved by (dx, dy, dz) * MAX_DP_M (world frame)
        and turned by the rotation vector (drx, dry, drz) * MAX_DROT_RAD; grip > 0 closes the
        gripper. A PD (position) controller tracks that pose for 0.125 s. The "design" entry is
        ignored.

Action space: Dict(design=Box(-1, 1, (max(d, 1),)), control=Box(-1, 1, (7,))); the "none" space
takes a one-element dummy design vector. Out-of-range values are clipped (reported in
info["clipped"]); NaN is refused with a DesignError / ValueError.

Observation (flat float32 vector; `env.obs_layout`, learn/sim/observations.py, says where each field is):
    phase (1: design step pending, 0: control), time fraction t / 5 s, end-effector position (3, m),
    orientation (4, xyzw), gripper command (1 closed), finger contact flags (n_fingers),
    object base position (3, m) and orientation (4), object joint positions (n_j) and velocities
    (n_j), the design action used (d, normalised).

Reward (control steps; paper III-B), terms also in info:
    r_obj     = -min_{p in link and adaptation} ||p_end - p||      every step
    r_holding = 10   the first time every finger touches the link or its adaptation; the episode
                     then switches from the approaching to the manipulation phase
    r_target  = 100 * (d_prev - d)   in the manipulation phase, d = distance of the task state to
                     its target. The paper prints 100 * (d - d_prev), which would punish progress;
                     we reward progress, as its text says.
    r_success = 100  when d <= tolerance; the episode terminates.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import gymnasium as gym
import numpy as np
import trimesh
from scipy.spatial.transform import Rotation

from learn.design.geometry import build_mesh, collision_parts
from learn.design.mountability import check_mountable
from learn.design.params import DesignError, Params, params_to_json
from learn.design.print_cost import PRACTICAL, PrintCostConfig, check_design
from learn.design.spaces import get_design_space
from learn.objects.catalogue import DOWN_FINGERS_X, DOWN_FINGERS_Y, PITCHED_45, ObjectSpec, load_object  # noqa: F401 (re-exported)
from learn.objects.urdf_geometry import link_collision_mesh
from learn.sim import bullet_records as bullet
from learn.sim.adapted_urdf import ADAPTATION_LINK, Adaptation, PrintedMass, write_adapted_urdf
from learn.sim.hands import HANDS, HandCommand, HandError, HandState, make_hand
from learn.sim.observations import ObservationLayout
from learn.sim.simulator import PhysicsConfig, Sim

MAX_DP_M = 0.04
MAX_DROT_RAD = 0.15
HOLDING_REWARD = 10.0
PROGRESS_WEIGHT = 100.0
SUCCESS_REWARD = 100.0

# What each control entry and reward term means, beside the constants they name: docs/reference.md's
# tables are made from these (learn.sim.spec_tables), so the reference cannot drift from the code.
CONTROL_ENTRIES = (
    ("0-2 `dx, dy, dz`", f"end-effector translation, x {MAX_DP_M:g} m per step (world frame), clipped to the "
                         "workspace"),
    ("3-5 `drx, dry, drz`", f"end-effector rotation vector, x {MAX_DROT_RAD:g} rad per step (world frame)"),
    ("6 `grip`", "> 0 closes the gripper (with `gripper_deadband` B: closes above +B, opens below -B, keeps "
                 "its state between)"),
)
REWARD_TERMS = (
    ("r_obj", "-min over points p of the link and its adaptation of the distance from the end effector to p, "
              "every control step"),
    ("r_holding", f"{HOLDING_REWARD:g}, the first time every finger touches the link or its adaptation; the "
                  "episode then switches from the approaching to the manipulation phase"),
    ("r_target", f"{PROGRESS_WEIGHT:g} x (d_prev - d) in the manipulation phase, d = how far the task state is "
                 "short of its target"),
    ("r_success", f"{SUCCESS_REWARD:g} when d <= the object's tolerance (and the bail upright, for the bucket); "
                  "the episode terminates"),
)
WORKSPACE_M = np.array([[0.10, -0.45, 0.03], [0.90, 0.45, 0.85]])
LINK_POINTS = 250
ADAPTATION_POINTS = 150

# The Barrett fingers stand 0.09 m further out than the Panda's when open: start further back.
START_BACKOFF_M = {"panda": 0.0, "barrett": 0.09}
START_RETREAT_STEP_M = 0.02  # a start pose touching the adaptation backs off by this, up to 20 times


@dataclass(frozen=True)
class EnvConfig:
    """Everything that defines an environment; serialisable to JSON for run folders."""

    task: str = "box"
    """a built-in object (bucket | drawer | box, or another folder under objects/) or an object folder's
    absolute path (`learn.objects.catalogue`)"""
    hand: str = "panda"
    """panda | barrett"""
    design_space: str = "primitive"
    """none | primitive | handle | mesh | mesh_axes | chain (the default: the one space whose parts meet
    the practical objective on every task)"""
    friction: float = 1.0
    """Coulomb friction between adaptation and fingers (the paper's low-friction setting: 0.3)."""
    init_noise_m: float = 0.02
    """Uniform noise of the robot start position (per axis) and half of it on the object's x, y."""
    control_steps: int = 40
    episode_s: float = 5.0
    physics: PhysicsConfig = field(default_factory=PhysicsConfig)
    cost: PrintCostConfig = PRACTICAL
    """what the design step asks of the print (learn.design.print_cost): by default `PRACTICAL` (90 min,
    20 g, three times the hand's load); `PAPER` is the paper's free design step"""
    mass: PrintedMass = field(default_factory=PrintedMass)
    """the part's mass as printed (shell and infill), the same model `fab export` writes"""
    refuse_unmountable: bool = True
    """refuse, in the design step, a design that `fab export` could not mount or print
    (`learn.design.mountability`); mesh run folders written before it load with it off, as they were trained
    (`learn.runs.migrations`)"""
    gripper_deadband: float = 0.0
    """the gripper action's hysteresis: above +band it closes, below -band it opens, in between the
    gripper keeps its state. 0: the paper's binary command (closes when the action is > 0), which a
    policy whose gripper mean sits near 0 turns into a close/open flicker"""

    def validate(self) -> None:
        load_object(self.task)
        get_design_space(self.design_space)
        if self.hand not in HANDS:
            raise HandError(f"unknown hand {self.hand!r}; choose one of {list(HANDS)}")
        if not (0.0 <= self.friction <= 5.0):
            raise ValueError(f"friction must be in [0, 5], got {self.friction}")
        if self.init_noise_m < 0:
            raise ValueError("init_noise_m must be >= 0")
        if not (0.0 <= self.gripper_deadband < 1.0):
            raise ValueError(f"gripper_deadband must be in [0, 1), got {self.gripper_deadband}")
        if not (1 <= self.control_steps <= 10_000 and 0.0 < self.episode_s <= 600.0):
            raise ValueError(f"control_steps must be in [1, 10000] and episode_s in (0, 600], got "
                             f"{self.control_steps}, {self.episode_s}")
        if not (1e-5 <= self.physics.dt_s <= 0.1 and 1 <= self.physics.solver_iterations <= 10_000
                and abs(self.physics.gravity_m_s2) <= 100.0):
            raise ValueError(f"physics out of range: {self.physics}")
        self.cost.validate()
        self.mass.validate()

    @property
    def substeps(self) -> int:
        return max(1, round(self.episode_s / self.control_steps / self.physics.dt_s))


@dataclass(frozen=True)
class AdaptedObjectFile:
    """An adapted object URDF written elsewhere (an export folder): loaded as it is, collision
    pieces, mass and inertia included. `adaptation_mesh_m` (attachment frame, metres) gives the
    surface points of the reward's distance term."""

    urdf_path: Path
    adaptation_mesh_m: trimesh.Trimesh


@dataclass(frozen=True)
class Camera:
    """A view for `AdaptationEnv.render`: the point looked at (world frame, m), its distance (m), and the
    direction looked from as PyBullet's yaw and pitch (degrees) with the vertical field of view (degrees)."""

    target_m: tuple[float, float, float]
    distance_m: float
    yaw_deg: float = -150.0
    pitch_deg: float = -25.0
    fov_deg: float = 50.0


def link_surface_points(spec: ObjectSpec, link_name: str, n: int, seed: int = 0) -> np.ndarray:
    """(n, 3) points on the collision surface of a URDF link (boxes, cylinders, spheres, meshes), in
    the link frame (metres)."""
    merged = link_collision_mesh(spec.urdf_path, link_name)
    points, _ = trimesh.sample.sample_surface(merged, n, seed=seed)
    return np.asarray(points)


class AdaptationEnv(gym.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 8}

    def __init__(self, config: EnvConfig = EnvConfig(), render_mode: str | None = None,
                 fixed_adaptation: Adaptation | AdaptedObjectFile | None = None):
        """`fixed_adaptation`, when given, is attached at every design step instead of the part the
        design action describes: an `Adaptation` (attachment frame, metres) gets a URDF written
        here; an `AdaptedObjectFile` (the sim-print parity check's exported object) is loaded as
        it is. The design action is still decoded and observed."""
        config.validate()
        self.fixed_adaptation = fixed_adaptation
        self.config = config
        self.render_mode = render_mode
        self.spec_obj = load_object(config.task)
        self.layout = self.spec_obj.layout
        self.space = get_design_space(config.design_space)
        self.sim = Sim(config.physics)
        self.hand = make_hand(config.hand, self.sim)
        self._cache_dir = Path(tempfile.mkdtemp(prefix="adaptation-urdf-"))
        self._object_cache: dict[str, tuple[Path, np.ndarray]] = {}
        self._link_points = link_surface_points(self.spec_obj, self.spec_obj.attach_link, LINK_POINTS)
        self.object_body: int | None = None
        self.n_object_joints = len(self.spec_obj.moving_joints)
        design_dim = self.space.dim
        self.obs_layout = ObservationLayout(self.hand.n_fingers, self.n_object_joints, design_dim)
        self.obs_dim = self.obs_layout.dim
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (self.obs_dim,), dtype=np.float32)
        self.action_space = gym.spaces.Dict({
            "design": gym.spaces.Box(-1.0, 1.0, (max(design_dim, 1),), dtype=np.float32),
            "control": gym.spaces.Box(-1.0, 1.0, (7,), dtype=np.float32),
        })
        self._phase_design = True
        self._budget_min = self.config.cost.max_print_min
        self._design_action = np.zeros(design_dim)
        self.params: Params | None = None

    # ------------------------------------------------------------------ episode
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        noise = self.config.init_noise_m
        self._ee_start = (np.asarray(self.layout.ee_start_m) + self.np_random.uniform(-noise, noise, 3))
        self._object_xyz = np.asarray(self.layout.object_xyz_m, dtype=float).copy()
        self._object_xyz[:2] += self.np_random.uniform(-noise / 2, noise / 2, 2)
        self._phase_design = True
        self._design_action = np.zeros(self.space.dim)
        self._t = 0
        self._budget_min = self._episode_budget(options)
        return self._design_phase_obs(), {"phase": "design"}

    def _episode_budget(self, options: dict | None) -> float:
        """This episode's print-time budget: the config's, or `options["max_print_min"]` (training
        with an annealed budget sets it per episode; 0 means none)."""
        budget = (options or {}).get("max_print_min", self.config.cost.max_print_min)
        if isinstance(budget, bool) or not isinstance(budget, (int, float)) or not np.isfinite(budget) or budget < 0:
            raise ValueError(f"options['max_print_min'] must be a number of minutes >= 0, got {budget!r}")
        return float(budget)

    def step(self, action):
        if self._phase_design:
            return self._design_step(action)
        return self._control_step(action)

    def _design_step(self, action):
        raw = _entry(action, "design")
        # "none" has no design vector: its one-element placeholder is ignored.
        decoded = self.space.decode(raw if self.space.dim else np.zeros(0))
        if self.config.refuse_unmountable and self.fixed_adaptation is None:
            check_mountable(decoded.params, self.spec_obj.site)
        reward, cost = self._price(decoded.params)
        self.params = decoded.params
        self._design_action = decoded.action
        self._load_object(decoded.params)
        self._place_robot()
        self._phase_design = False
        self._manipulating = False
        self._distance = self._task_distance()
        info = {"phase": "control", "design": params_to_json(decoded.params),
                "clipped": list(decoded.clipped_indices), "task_state": self.task_state()}
        if cost is not None:
            info["print_cost"] = {"grams": cost.grams, "minutes": cost.minutes}
        return self._obs(), reward, False, False, info

    def _price(self, params: Params):
        """The design step's reward (minus the material weight times the estimated grams) and the
        estimate; a design that misses a budget or the strength floor is refused (a DesignRefusal)."""
        cost_config = self.config.cost
        if not (cost_config.active or self._budget_min > 0.0):
            return 0.0, None
        cost = check_design(params, self.spec_obj.site, self.config.hand, cost_config, self._budget_min,
                            self.config.mass)
        return -cost_config.material_weight_per_g * cost.grams, cost

    def _gripper_closes(self, action: float, closed: bool) -> bool:
        """The gripper command for a gripper action in [-1, 1] (`EnvConfig.gripper_deadband`)."""
        band = self.config.gripper_deadband
        if band == 0.0:
            return action > 0.0
        return True if action > band else False if action < -band else closed

    def replay_step(self, command: HandCommand):
        """A control step that re-sends a recorded low-level hand command instead of a policy action
        (the open-loop protocol); returns what `step` returns."""
        if self._phase_design:
            raise ValueError("replay_step comes after the design step")
        self.hand.apply(command)
        self.sim.step(self.config.substeps)
        self._t += 1
        return self._evaluate()

    def _control_step(self, action):
        a = np.asarray(_entry(action, "control"), dtype=float).reshape(-1)
        if a.shape != (7,):
            raise ValueError(f"control action must have 7 values, got {a.size}")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"control action contains NaN or infinite values: {a.tolist()}")
        a = np.clip(a, -1.0, 1.0)
        state = self.hand.state()
        target_pos = np.clip(state.position_m + a[:3] * MAX_DP_M, WORKSPACE_M[0], WORKSPACE_M[1])
        self.hand.command(target_pos, self._turned(state.orientation_xyzw, a[3:6] * MAX_DROT_RAD),
                          self._gripper_closes(float(a[6]), state.gripper_closed))
        self.sim.step(self.config.substeps)
        self._t += 1
        return self._evaluate()

    def _turned(self, orientation_xyzw, rotvec_rad) -> tuple[float, ...]:
        """The orientation turned by a world-frame rotation vector (PyBullet's quaternion maths is
        an order of magnitude cheaper per call than scipy's Rotation here)."""
        angle = float(np.linalg.norm(rotvec_rad))
        if angle < 1e-9:
            return tuple(orientation_xyzw)
        p = self.sim.p
        turn = p.getQuaternionFromAxisAngle((rotvec_rad / angle).tolist(), angle)
        return p.multiplyTransforms((0, 0, 0), turn, (0, 0, 0), orientation_xyzw)[1]

    def _evaluate(self):
        contacts = self.finger_contacts()
        hand = self.hand.state()  # read once: reward and observation see the same state
        holding = bool(contacts.all())
        r_obj = -self.distance_to_link(hand.position_m)
        r_holding = 0.0
        if holding and not self._manipulating:
            r_holding = HOLDING_REWARD
            self._manipulating = True
        distance = self._task_distance()
        r_target = PROGRESS_WEIGHT * (self._distance - distance) if self._manipulating else 0.0
        self._distance = distance
        success = self.is_success(distance)
        r_success = SUCCESS_REWARD if success else 0.0
        reward = r_obj + r_holding + r_target + r_success
        truncated = (not success) and self._t >= self.config.control_steps
        info = {
            "r_obj": r_obj, "r_holding": r_holding, "r_target": r_target, "r_success": r_success,
            "holding": holding, "manipulating": self._manipulating, "success": bool(success),
            "task_state": self.task_state(), "distance": distance, "command": self.hand.last_command,
        }
        return self._obs(contacts, hand), float(reward), bool(success), bool(truncated), info

    # ------------------------------------------------------------------ object and robot
    def _prepared_object(self, params: Params) -> tuple[Path, np.ndarray]:
        """The adapted URDF for a design and the adaptation's surface points (link frame), cached."""
        if self.fixed_adaptation is not None:
            key = "fixed"
        else:
            key = hashlib.sha1(json.dumps(params_to_json(params), sort_keys=True).encode()).hexdigest()[:16]
        if key not in self._object_cache:
            adaptation = self.fixed_adaptation
            if isinstance(adaptation, AdaptedObjectFile):
                path, mesh = Path(adaptation.urdf_path), adaptation.adaptation_mesh_m
            else:
                if adaptation is None:
                    site = self.spec_obj.site.kind
                    mesh = build_mesh(params, site)
                    adaptation = None if mesh is None else Adaptation(
                        mesh, tuple(collision_parts(params, site)), self.config.mass.solid_fraction(mesh))
                path = write_adapted_urdf(self.spec_obj, adaptation, self._cache_dir / f"object_{key}.urdf")
                mesh = None if adaptation is None else adaptation.visual
            points = np.zeros((0, 3))
            if mesh is not None:
                pts, _ = trimesh.sample.sample_surface(mesh, ADAPTATION_POINTS, seed=0)
                points = trimesh.transform_points(pts, self.spec_obj.attach_transform())
            if len(self._object_cache) > 256:  # a design policy samples a new design every episode
                self._object_cache.clear()
            self._object_cache[key] = (path, points)
        return self._object_cache[key]

    def load_urdf(self, urdf_path: Path) -> None:
        """Put the object described by `urdf_path` (with or without adaptation) into the scene."""
        p = self.sim.p
        if self.object_body is not None:
            p.removeBody(self.object_body)
        flags = p.URDF_USE_INERTIA_FROM_FILE
        if self.spec_obj.self_collision:
            flags |= p.URDF_USE_SELF_COLLISION | p.URDF_USE_SELF_COLLISION_INCLUDE_PARENT
        self.object_body = p.loadURDF(str(urdf_path), self._object_xyz.tolist(), list(self.layout.object_xyzw),
                                      useFixedBase=self.spec_obj.fixed_base, flags=flags)
        self._links = bullet.link_names(p, self.object_body)
        self._joints = bullet.joint_names(p, self.object_body)
        self.attach_index = self._links[self.spec_obj.attach_link]
        self.adaptation_index = self._links.get(ADAPTATION_LINK)
        self._target_links = {self.attach_index} | ({self.adaptation_index} if self.adaptation_index else set())
        self._moving_joints = [j for j in range(p.getNumJoints(self.object_body))
                               if bullet.joint_info(p, self.object_body, j).type != p.JOINT_FIXED]
        if self.adaptation_index is not None:
            p.changeDynamics(self.object_body, self.adaptation_index, lateralFriction=self.config.friction)
            if self.spec_obj.self_collision:  # the adaptation is rigidly part of its parent link
                p.setCollisionFilterPair(self.object_body, self.object_body, self.attach_index,
                                         self.adaptation_index, 0)
        for j in self._moving_joints:  # joints are passive: no default velocity motor holding them
            p.setJointMotorControl2(self.object_body, j, p.VELOCITY_CONTROL, force=0.0)
        self._place_object_joints()

    def _load_object(self, params: Params) -> None:
        urdf_path, adaptation_points = self._prepared_object(params)
        self.load_urdf(urdf_path)
        self._all_points = np.vstack([self._link_points, adaptation_points])

    def _place_object_joints(self) -> None:
        p = self.sim.p
        for j in self._moving_joints:
            p.resetJointState(self.object_body, j, 0.0, 0.0)
        rest = self.spec_obj.rest_joint
        if rest:
            self._settle_on_rest(self._joints[rest["name"]], rest["from_rad"], rest["to_rad"])

    def _settle_on_rest(self, joint: int, from_rad: float, to_rad: float) -> None:
        """Start the joint at the first angle from `from_rad` toward `to_rad` with no self-penetration."""
        p = self.sim.p
        moving = {joint} | ({self.adaptation_index} if self.adaptation_index is not None else set())
        # getClosestPoints runs its own narrow phase on the current poses: no collision pass needed.
        for angle in np.linspace(from_rad, to_rad, 200):
            p.resetJointState(self.object_body, joint, float(angle), 0.0)
            worst = min((c.distance for m in moving
                         for c in bullet.closest_points(p, self.object_body, self.object_body, 0.0, -1, m)),
                        default=1.0)
            if worst > -1e-4:
                return
        raise DesignError("no collision-free start angle for the object's joint with this design")

    def _place_robot(self) -> None:
        """Put the hand at its start pose; back it off along its approach axis if it would touch."""
        p = self.sim.p
        orn = np.asarray(self.layout.ee_start_xyzw)
        approach = Rotation.from_quat(orn).as_matrix()[:, 2]
        start = self._ee_start - approach * START_BACKOFF_M[self.config.hand]
        for _ in range(20):
            self.hand.reset(start, orn)
            p.performCollisionDetection()
            if not p.getContactPoints(self.hand.body, self.object_body):
                return
            start = start - approach * START_RETREAT_STEP_M
        raise DesignError("the robot cannot start clear of this adaptation")

    # ------------------------------------------------------------------ measurements
    def finger_contacts(self) -> np.ndarray:
        return self.hand.finger_contacts(self.object_body, self._target_links)

    def link_pose(self, link: int) -> tuple[np.ndarray, np.ndarray]:
        """World pose (position, 3 x 3 rotation) of a link's URDF frame."""
        state = bullet.link_state(self.sim.p, self.object_body, link)
        rotation = np.asarray(self.sim.p.getMatrixFromQuaternion(state.frame_orientation)).reshape(3, 3)
        return np.asarray(state.frame_position), rotation

    def joint_angle(self, joint_name: str) -> float:
        """An object joint's position (rad or m) by its URDF name."""
        return bullet.joint_position(self.sim.p, self.object_body, self._joints[joint_name])

    def joint_pivot_axis(self, joint_name: str) -> tuple[np.ndarray, np.ndarray]:
        """World position and unit axis of an object joint (a URDF joint's frame is its child link's)."""
        joint = self._joints[joint_name]
        pivot, child_rot = self.link_pose(joint)
        return pivot, child_rot @ np.asarray(bullet.joint_info(self.sim.p, self.object_body, joint).axis)

    def joint_is_prismatic(self, joint_name: str) -> bool:
        """Does the object joint slide (else it turns)?"""
        info = bullet.joint_info(self.sim.p, self.object_body, self._joints[joint_name])
        return info.type == self.sim.p.JOINT_PRISMATIC

    @property
    def first_moving_joint(self) -> str:
        """The name of the object's first non-fixed joint (the one the task moves)."""
        return bullet.joint_info(self.sim.p, self.object_body, self._moving_joints[0]).name.decode()

    def site_pose(self) -> np.ndarray:
        """4 x 4 world pose of the attachment frame."""
        pos, rot = self.link_pose(self.attach_index)
        link = np.eye(4)
        link[:3, :3], link[:3, 3] = rot, pos
        return link @ self.spec_obj.attach_transform()

    def distance_to_link(self, position_m: np.ndarray | None = None) -> float:
        """Distance (m) from `position_m` (default: the end effector) to the nearest sampled point of
        the link and its adaptation."""
        if position_m is None:
            position_m = self.hand.state().position_m
        pos, rot = self.link_pose(self.attach_index)
        # One point into the link frame instead of every sample point into the world (same distances).
        offsets = self._all_points - rot.T @ (np.asarray(position_m) - pos)
        return float(np.sqrt(np.min(np.einsum("ij,ij->i", offsets, offsets))))

    def task_state(self) -> float:
        state = self.spec_obj.state
        if state.kind == "joint":
            return self.joint_angle(state.joint)
        pos, rot = self.link_pose(self._links[state.link])
        return float((rot @ np.asarray(state.point_m) + pos)[2])

    def is_success(self, distance: float | None = None) -> bool:
        """Is the task state within tolerance of its target (and the bail upright, for the bucket)?"""
        distance = self._task_distance() if distance is None else distance
        return distance <= self.spec_obj.state.tolerance and self._is_upright()

    def _is_upright(self) -> bool:
        state = self.spec_obj.state
        if state.upright_joint is None:
            return True
        return abs(self.joint_angle(state.upright_joint)) <= state.upright_tolerance_rad

    def _task_distance(self) -> float:
        # The state grows toward its target; overshooting counts as reaching it.
        return max(self.spec_obj.state.target - self.task_state(), 0.0)

    # ------------------------------------------------------------------ observations
    def _obs(self, contacts: np.ndarray | None = None, hand: HandState | None = None) -> np.ndarray:
        p = self.sim.p
        if hand is None:
            hand = self.hand.state()
        if contacts is None:
            contacts = self.finger_contacts()
        base_pos, base_orn = p.getBasePositionAndOrientation(self.object_body)
        joints = bullet.joint_states(p, self.object_body, self._moving_joints)
        return self.obs_layout.pack(
            phase=0.0, time=self._t / self.config.control_steps, ee_position_m=hand.position_m,
            ee_orientation_xyzw=hand.orientation_xyzw, gripper_closed=float(hand.gripper_closed),
            finger_contacts=contacts.astype(float), object_position_m=base_pos, object_orientation_xyzw=base_orn,
            joint_positions=[j.position for j in joints], joint_velocities=[j.velocity for j in joints],
            design=self._design_action)

    def _design_phase_obs(self) -> np.ndarray:
        """What the design step sees: the start poses, nothing measured yet."""
        return self.obs_layout.pack(phase=1.0, ee_position_m=self._ee_start,
                                    ee_orientation_xyzw=self.layout.ee_start_xyzw,
                                    object_position_m=self._object_xyz, object_orientation_xyzw=self.layout.object_xyzw)

    # ------------------------------------------------------------------ rendering
    def render(self, width: int = 480, height: int = 360, camera: Camera | None = None) -> np.ndarray:
        """(height, width, 3) uint8 RGB of the scene, seen by `camera` (default: looking at the object
        from 1 m, `Camera`). Before an episode's design step that is the scene as it stands (the robot,
        and the last episode's object if there was one): Gymnasium's checker and video recorders render
        right after `reset`, and want a frame, not None."""
        p = self.sim.p
        if camera is None:
            object_xyz = getattr(self, "_object_xyz", np.asarray(self.layout.object_xyz_m, dtype=float))  # before reset
            camera = Camera(tuple((object_xyz + np.array([-0.1, 0.0, 0.2])).tolist()), 1.0)
        view = p.computeViewMatrixFromYawPitchRoll(list(camera.target_m), camera.distance_m, camera.yaw_deg,
                                                   camera.pitch_deg, 0.0, 2)
        proj = p.computeProjectionMatrixFOV(camera.fov_deg, width / height, 0.05, 5.0)
        _, _, rgba, _, _ = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER)
        return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]

    def close(self):
        if getattr(self, "sim", None) is not None:
            self.sim.close()
            self.sim = None
        shutil.rmtree(getattr(self, "_cache_dir", ""), ignore_errors=True)


def _entry(action, key: str):
    if isinstance(action, dict):
        if key not in action:
            raise ValueError(f"this step expects an action with a {key!r} entry")
        return action[key]
    raise ValueError(f"actions are dicts with 'design' and 'control' entries, got {type(action).__name__}")
