"""Sim-print parity: re-simulate what was exported, under print and mounting error, open and closed loop.

`verify_export(folder, run_dir)` loads the export folder's own `sim/object_adapted.urdf` (its exact
collision pieces, mass and inertia) into the task's environment and runs the run's trained policy,
deterministically, on the same evaluation seeds (disjoint from training's) for every condition:

- ideal: the learned adaptation as training saw it (the reference);
- exported: the part as exported;
- errors: the body offset by -+`offset_mm` (re-built in the CAD stage, re-exported into a scratch
  folder), the adaptation-finger friction scaled, the mount shifted by -+`shift_mm` along each axis
  of the face (along the rod for the bail) and turned by -+`turn_deg` about the face normal (about
  the rod), as a part glued on by hand;
- open loop (the paper's real-robot protocol): per seed, the low-level commands of the ideal
  rollout (the Panda's joint targets, the Barrett palm's pose) replayed without feedback on the
  exported part, nominal and under each error.

Parity ratio = success(exported) / success(ideal); robust success = the minimum over the closed-loop
error conditions. Episodes of one condition run in one fresh environment in a worker process, so the
results do not depend on the number of workers. Units: metres in simulation, mm in option names.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
import trimesh

from learn.common.folder_files import check_urdf_meshes, path_inside
from learn.common.json_files import read_json
from learn.common.seeds import STREAM_VERIFY, derive_seed
from learn.common.worker_processes import interruptible, worker_context
from learn.design.design_file import Design, DesignFileError, load_design
from learn.design.params import DesignError
from learn.objects.catalogue import pose_matrix
from learn.runs import folder as runs
from learn.sim import bullet_records as bullet
from learn.sim.adapted_urdf import write_moved_adaptation
from learn.sim.envs import AdaptationEnv, AdaptedObjectFile, EnvConfig
from learn.sim.hands import HandCommand
from learn.training.agent import ControlPolicy, NetSpec

from .cad import build_part
from .errors import CadError
from .export import SIM_MESH_FILE, URDF_FILE, export_report_path, read_stl, write_simulation
from .options import FabOptions, get_printer
from .units import m_to_mm, site_to_mm
from .verdicts import VerifyError, VerifyOptions

PARITY_PICTURE_FILE = "parity.png"



@dataclass(frozen=True)
class Condition:
    name: str
    loop: str  # "closed": the policy acts; "open": the ideal rollout's commands are replayed
    adaptation: AdaptedObjectFile | None  # None: the learned design as training built it
    friction_scale: float = 1.0


@dataclass(frozen=True)
class EpisodeOutcome:
    success: bool
    episode_return: float
    steps: int
    commands: tuple[HandCommand, ...]  # low-level commands sent, one per control step
    joints_rad: np.ndarray | None  # (steps + 1, 7) measured Panda arm angles, else None
    widths_m: np.ndarray | None  # (steps + 1,) measured Panda finger opening
    error: str | None = None
    loads: tuple = ()  # per control step: (step, net finger force on the part (3, N), its point (3, mm),
    #                   largest single contact (N)), attachment frame; steps without contact left out


@dataclass(frozen=True)
class ConditionJob:
    """Everything a worker needs for one condition's episodes (picklable)."""

    condition: Condition
    env_config: EnvConfig
    net_spec: NetSpec
    weights: dict
    design_action: np.ndarray
    seeds: tuple[int, ...]
    replay: tuple[tuple[HandCommand, ...], ...] | None = None  # per seed, for open loop


@dataclass(frozen=True)
class ConditionResult:
    condition: Condition
    outcomes: tuple[EpisodeOutcome, ...]

    @property
    def success_rate(self) -> float:
        return float(np.mean([o.success for o in self.outcomes]))

    @property
    def mean_return(self) -> float:
        return float(np.mean([o.episode_return for o in self.outcomes]))

    def to_json(self) -> dict:
        return {"name": self.condition.name, "loop": self.condition.loop,
                "success_rate": round(self.success_rate, 4), "mean_return": round(self.mean_return, 3),
                "successes": [bool(o.success) for o in self.outcomes]}


@dataclass(frozen=True)
class VerifiedRun:
    """The run behind an export: its config, policy weights and learned design action."""

    run_dir: Path
    config: object  # learn.runs.config.TrainConfig
    net_spec: NetSpec
    weights: dict
    design_action: np.ndarray
    design: Design  # its validated design.json: the parameters the error conditions rebuild


# ---------------------------------------------------------------------------------------- episodes
def make_env(config: EnvConfig, condition: Condition) -> AdaptationEnv:
    config = dataclasses.replace(config, friction=config.friction * condition.friction_scale)
    return AdaptationEnv(config, fixed_adaptation=condition.adaptation)


def run_closed_loop(env: AdaptationEnv, policy: ControlPolicy, design_action, seed: int,
                    frames: list | None = None) -> EpisodeOutcome:
    """One deterministic policy episode; records the hand's commands (and Panda joint angles)."""
    env.reset(seed=seed)
    try:
        obs, _, _, _, _ = env.step({"design": np.asarray(design_action, dtype=float)})
    except DesignError as exc:
        return EpisodeOutcome(False, 0.0, 0, (), None, None, str(exc))
    joints, widths = _arm_sample(env, [], [])
    commands, total, success, loads = [], 0.0, False, []
    if frames is not None:
        frames.append(env.render(width=320, height=240))
    for _ in range(env.config.control_steps):
        action, _, _ = policy.act(obs, None, True)
        obs, reward, terminated, truncated, info = env.step({"control": action})
        commands.append(info["command"])
        total += reward
        success = success or bool(info["success"])
        _arm_sample(env, joints, widths)
        load = finger_load(env)
        if load is not None:
            loads.append((len(commands), *load))
        if frames is not None:
            frames.append(env.render(width=320, height=240))
        if terminated or truncated:
            break
    return dataclasses.replace(_outcome(success, total, commands, joints, widths), loads=tuple(loads))


def finger_load(env: AdaptationEnv) -> tuple[np.ndarray, np.ndarray, float] | None:
    """Net force of the hand on the adaptation (N), its force-weighted point (mm) and the largest
    single contact force (N), in the attachment frame; None without contact.

    PyBullet's contact normal on B points toward A (the hand) and its forces act on A, so the
    force on the part is their negative."""
    if env.adaptation_index is None:
        return None
    p = env.sim.p
    contacts = bullet.contact_points(p, bodyA=env.hand.body, bodyB=env.object_body, linkIndexB=env.adaptation_index)
    if not contacts:
        return None
    forces, points = [], []
    for c in contacts:
        on_hand = (c.normal_force * np.asarray(c.normal_on_b)
                   + c.lateral_friction_1 * np.asarray(c.lateral_friction_dir_1)
                   + c.lateral_friction_2 * np.asarray(c.lateral_friction_dir_2))
        forces.append(-on_hand)
        points.append(c.position_on_b)
    forces, points = np.asarray(forces), np.asarray(points)
    weights = np.linalg.norm(forces, axis=1)
    if weights.sum() <= 0.0:
        return None
    world_to_site = np.linalg.inv(env.site_pose())
    point = trimesh.transform_points([weights @ points / weights.sum()], world_to_site)[0]
    force = world_to_site[:3, :3] @ forces.sum(axis=0)
    return force, m_to_mm(point), float(weights.max())


def run_open_loop(env: AdaptationEnv, design_action, seed: int, commands: tuple[HandCommand, ...]) -> EpisodeOutcome:
    """Replay recorded commands without feedback; after the last one the hand holds it (as a robot
    at the end of its trajectory does) until the episode's time is up."""
    env.reset(seed=seed)
    try:
        env.step({"design": np.asarray(design_action, dtype=float)})
    except DesignError as exc:
        return EpisodeOutcome(False, 0.0, 0, (), None, None, str(exc))
    if not commands:
        return EpisodeOutcome(False, 0.0, 0, (), None, None, "the ideal rollout sent no command")
    total, success, sent = 0.0, False, []
    for step in range(env.config.control_steps):
        command = commands[min(step, len(commands) - 1)]
        _, reward, terminated, truncated, info = env.replay_step(command)
        sent.append(command)
        total += reward
        success = success or bool(info["success"])
        if terminated or truncated:
            break
    return _outcome(success, total, sent, [], [])


def _arm_sample(env: AdaptationEnv, joints: list, widths: list) -> tuple[list, list]:
    if hasattr(env.hand, "joint_positions"):
        joints.append(env.hand.joint_positions())
        widths.append(env.hand.finger_width_m())
    return joints, widths


def _outcome(success, total, commands, joints, widths) -> EpisodeOutcome:
    return EpisodeOutcome(bool(success), float(total), len(commands), tuple(commands),
                          np.asarray(joints) if joints else None, np.asarray(widths) if widths else None)


def run_condition(job: ConditionJob) -> ConditionResult:
    """A condition's episodes in one fresh environment (what a worker process runs)."""
    torch.set_num_threads(1)
    policy = job.net_spec.build()
    policy.load_state_dict({k: torch.from_numpy(v) for k, v in job.weights.items()})
    env = make_env(job.env_config, job.condition)
    try:
        outcomes = []
        for i, seed in enumerate(job.seeds):
            if job.condition.loop == "open":
                outcomes.append(run_open_loop(env, job.design_action, seed, job.replay[i]))
            else:
                outcomes.append(run_closed_loop(env, policy, job.design_action, seed))
    finally:
        env.close()
    return ConditionResult(job.condition, tuple(outcomes))


def run_jobs(jobs: list[ConditionJob], workers: int, on_done=None) -> list[ConditionResult]:
    """The jobs' results in job order; `on_done(result)` is called as each condition finishes (in
    whatever order the workers finish them)."""
    if workers == 0:
        results = []
        for job in jobs:
            results.append(run_condition(job))
            if on_done is not None:
                on_done(results[-1])
        return results
    # Forks of a server that imported this module once; Ctrl-C stops them, as it stops the command.
    context = worker_context(["fab.verify"])
    with ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=interruptible) as pool:
        futures = [pool.submit(run_condition, job) for job in jobs]
        for future in as_completed(futures):
            if on_done is not None:
                on_done(future.result())
        return [future.result() for future in futures]


def _condition_bar(total_episodes: int, enabled: bool):
    """A tqdm bar on stderr of finished episodes, moved a whole condition at a time (a condition's
    episodes run inside one worker process) and labelled with the condition just finished; stdout
    and report.json are untouched."""
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total_episodes, desc="verify", unit="episode", dynamic_ncols=True, file=sys.stderr)


# ---------------------------------------------------------------------------------------- inputs
def read_report(folder: Path) -> dict:
    path = export_report_path(folder, VerifyError)
    report = read_json(path, VerifyError, "a readable report")
    needed = {"task", "hand", "design_space", "action", "options", "simulation", "run"}
    if not isinstance(report, dict) or not needed <= set(report):
        raise VerifyError(f"{path} lacks {sorted(needed - set(report or {}))}: re-export the run")
    return report


def load_run(run_dir: Path, report: dict) -> VerifiedRun:
    """The trained run, checked to be the one the export came from."""
    from learn.training.agent import Agent

    run_dir = Path(run_dir)
    try:
        cfg = runs.load_config(run_dir)
        design = load_design(run_dir)
    except (runs.RunError, DesignFileError) as exc:
        raise VerifyError(str(exc)) from None
    mine = (cfg.env.task, cfg.env.hand, cfg.env.design_space)
    theirs = (report["task"], report["hand"], report["design_space"])
    if mine != theirs:
        raise VerifyError(f"{run_dir} is a {'/'.join(mine)} run; the export is of a {'/'.join(theirs)} run")
    if not np.allclose(design.action, report["action"], atol=1e-9):
        raise VerifyError(f"{run_dir} learned another design than the export holds: re-export it")
    probe = AdaptationEnv(cfg.env)
    obs_dim = probe.obs_dim
    probe.close()
    agent = Agent(cfg, obs_dim)
    try:
        runs.load_policy(run_dir, agent)
    except runs.RunError as exc:
        raise VerifyError(str(exc)) from None
    except Exception as exc:  # torch raises assorted errors on a corrupt or foreign file
        raise VerifyError(f"{run_dir / runs.POLICY_FILE} cannot be loaded: {exc}") from None
    weights = {k: v.detach().cpu().numpy().copy() for k, v in agent.control.state_dict().items()}
    action = np.asarray(design.action, dtype=float)
    return VerifiedRun(run_dir, cfg, agent.spec, weights, action if action.size else np.zeros(1), design)


def exported_adaptation(folder: Path) -> AdaptedObjectFile:
    """The export's simulation files, each inside the folder, its URDF naming meshes inside it only."""
    mesh_path, urdf_path = (path_inside(folder, name, VerifyError, "file") for name in (SIM_MESH_FILE, URDF_FILE))
    for path in (mesh_path, urdf_path):
        if not path.is_file():
            raise VerifyError(f"{path} is missing: the export folder is incomplete, re-export the run")
    check_urdf_meshes(urdf_path, VerifyError)
    return AdaptedObjectFile(urdf_path, read_stl(mesh_path, VerifyError))


def check_loads(config: EnvConfig, adaptation: AdaptedObjectFile, design_action) -> None:
    """Load the exported object once here, so a broken URDF is reported before any worker starts."""
    env = AdaptationEnv(config, fixed_adaptation=adaptation)
    try:
        env.reset(seed=0)
        env.step({"design": np.asarray(design_action, dtype=float)})
    except DesignError:
        pass  # a refused start is a failed episode, measured as such
    except Exception as exc:  # pybullet.error for an unloadable URDF, ValueError for a broken link tree
        raise VerifyError(f"{adaptation.urdf_path} does not load in the simulator: {exc}") from None
    finally:
        env.close()


# ---------------------------------------------------------------------------------------- conditions
def error_conditions(report: dict, run: VerifiedRun, exported: AdaptedObjectFile,
                     scratch: Path, options: VerifyOptions) -> list[Condition]:
    """The print and mounting errors, each as the adapted object it leads to (closed loop)."""
    conditions = []
    design = run.design
    fab = FabOptions(printer=get_printer(report["options"]["printer"]),
                     clearance_mm=float(report["options"]["clearance_mm"]),
                     nozzle_mm=float(report["options"]["nozzle_mm"]))
    use_coacd = report["simulation"]["collision"] == "coacd"
    for sign in (-1.0, 1.0):
        offset = sign * options.offset_mm
        try:
            part = build_part(design.params, site_to_mm(design.spec.site), fab.clearance_mm, fab.min_wall_mm,
                              fab.mount, body_offset_mm=offset)
        except CadError as exc:
            raise VerifyError(f"the body offset by {offset:+g} mm cannot be built: {exc}") from None
        sim = write_simulation(scratch / f"offset_{offset:+g}", design.spec, part, fab, use_coacd)
        conditions.append(Condition(f"body {offset:+g} mm", "closed", AdaptedObjectFile(sim.urdf_path, sim.mesh_m)))
    for factor in options.friction_factors:
        conditions.append(Condition(f"friction x{factor:g}", "closed", exported, friction_scale=factor))
    axes = ("x", "y") if report["mount"]["kind"] == "flange" else ("x",)
    turn_axis = (0.0, 0.0, 1.0) if report["mount"]["kind"] == "flange" else (1.0, 0.0, 0.0)
    moves = [(f"mount {axis} {sign * options.shift_mm:+g} mm", _shift(axis, sign * options.shift_mm))
             for axis in axes for sign in (-1.0, 1.0)]
    moves += [(f"mount turn {sign * options.turn_deg:+g} deg", _turn(turn_axis, sign * options.turn_deg))
              for sign in (-1.0, 1.0)]
    for k, (name, delta) in enumerate(moves):
        urdf_path = write_moved_adaptation(exported.urdf_path, scratch / f"mount_{k}.urdf", delta)
        mesh = exported.adaptation_mesh_m.copy()
        mesh.apply_transform(delta)
        conditions.append(Condition(name, "closed", AdaptedObjectFile(urdf_path, mesh)))
    return conditions


def _shift(axis: str, mm: float) -> np.ndarray:
    xyz = np.zeros(3)
    xyz["xyz".index(axis)] = mm / 1000.0
    return pose_matrix(xyz, (0.0, 0.0, 0.0))


def _turn(axis, deg: float) -> np.ndarray:
    return pose_matrix((0.0, 0.0, 0.0), tuple(math.radians(deg) * np.asarray(axis)))


# ---------------------------------------------------------------------------------------- verification
@dataclass(frozen=True)
class Parity:
    results: tuple[ConditionResult, ...]
    seeds: tuple[int, ...]
    options: VerifyOptions
    wall_s: float

    def result(self, name: str, loop: str = "closed") -> ConditionResult:
        return next(r for r in self.results if r.condition.name == name and r.condition.loop == loop)

    @property
    def ideal(self) -> float:
        return self.result("ideal").success_rate

    @property
    def exported(self) -> float:
        return self.result("exported").success_rate

    @property
    def ratio(self) -> float | None:
        return None if self.ideal == 0 else self.exported / self.ideal

    def errors(self, loop: str) -> list[ConditionResult]:
        return [r for r in self.results if r.condition.loop == loop and r.condition.name not in ("ideal", "exported")]

    @property
    def robust_success(self) -> float:
        return min(r.success_rate for r in self.errors("closed"))

    @property
    def fragile(self) -> list[str]:
        """Closed-loop error conditions under `robust_fraction` of the ideal success."""
        return [r.condition.name for r in self.errors("closed")
                if r.success_rate < self.options.robust_fraction * self.ideal]

    @property
    def verdict(self) -> str:
        if self.ratio is None:
            return "undefined"
        return "pass" if self.ratio >= self.options.threshold else "fail"

    def to_json(self) -> dict:
        open_loop = [r for r in self.results if r.condition.loop == "open"]
        return {
            "episodes": self.options.episodes, "seeds": list(self.seeds), "threshold": self.options.threshold,
            "conditions": [r.to_json() for r in self.results],
            "ideal_success": self.ideal, "exported_success": self.exported,
            "ratio": None if self.ratio is None else round(self.ratio, 4),
            "robust_success": self.robust_success,
            "open_loop_success": self.result("exported", "open").success_rate,
            "open_loop_robust_success": min(r.success_rate for r in open_loop),
            "fragile": self.fragile, "robust_fraction": self.options.robust_fraction,
            "verdict": self.verdict, "wall_s": round(self.wall_s, 2),
            "errors": {"body_offset_mm": self.options.offset_mm,
                       "friction_factors": list(self.options.friction_factors),
                       "mount_shift_mm": self.options.shift_mm, "mount_turn_deg": self.options.turn_deg},
            "note": "ideal: the learned design as training built it; exported: sim/object_adapted.urdf; open loop: "
                    "the ideal rollout's joint targets per seed replayed without feedback",
        }


def measure_parity(folder: Path, report: dict, run: VerifiedRun, options: VerifyOptions,
                   progress: bool = False) -> Parity:
    """Every condition's episodes; the files of the export folder are only read. `progress`: a bar of
    finished episodes on stderr."""
    options.validate()
    t0 = time.perf_counter()
    exported = exported_adaptation(folder)
    check_loads(run.config.env, exported, run.design_action)
    seeds = tuple(derive_seed(run.config.seed, STREAM_VERIFY, i) for i in range(options.episodes))

    def job(condition: Condition, replay=None) -> ConditionJob:
        return ConditionJob(condition, run.config.env, run.net_spec, run.weights, run.design_action, seeds, replay)

    with tempfile.TemporaryDirectory(prefix="fab-verify-") as scratch:
        errors = error_conditions(report, run, exported, Path(scratch), options)
        closed = [Condition("ideal", "closed", None), Condition("exported", "closed", exported), *errors]
        open_conditions = [dataclasses.replace(c, loop="open") for c in closed[1:]]
        bar = _condition_bar((len(closed) + len(open_conditions)) * options.episodes, progress)

        def done(result: ConditionResult) -> None:
            bar.set_postfix_str(f"{result.condition.name} ({result.condition.loop} loop) done", refresh=False)
            bar.update(len(result.outcomes))

        try:
            closed_results = run_jobs([job(c) for c in closed], options.workers, done if bar else None)
            replay = tuple(o.commands for o in closed_results[0].outcomes)  # open loop replays the ideal run
            open_results = run_jobs([job(c, replay) for c in open_conditions], options.workers,
                                    done if bar else None)
        finally:
            if bar is not None:
                bar.close()
    return Parity(tuple(closed_results + open_results), seeds, options, time.perf_counter() - t0)
