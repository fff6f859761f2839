"""Deterministic evaluation of a trained run: the design mean and the control mean, no noise.

`evaluate(run_dir, episodes)` uses the run's learned design (from `design.json`) and final policy
and writes `eval.json`. With `mesh=` the adaptation is instead a given mesh file (metres, expressed
in `frame`, a pose relative to the attach link; the object's own attachment frame by default), as
the sim-print parity check needs: the policy still sees the learned design vector, the physics
uses the given shape. Evaluation episodes use seeds disjoint from training's.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh

from learn import runs
from learn.adapted_urdf import Adaptation
from learn.agent import Agent
from learn.atomic_files import write_json_atomic
from learn.design_spaces import get_design_space
from learn.envs import AdaptationEnv, EnvConfig
from learn.geometry import decompose_convex
from learn.objects import pose_matrix
from learn.rollouts import ConfigEnvFactory, EpisodeJob, EpisodePool
from learn.seeds import STREAM_EVAL, derive_seed

EVAL_FORMAT = "robot-adaptations/eval@1"
MAX_MESH_EXTENT_M = 0.5  # an adaptation larger than this is almost surely a millimetre file


class MeshFileError(ValueError):
    """An adaptation mesh that cannot be used (unreadable, not a volume, wrong unit)."""


@dataclass(frozen=True)
class Frame:
    """A pose relative to the attach link's URDF frame: metres and URDF roll-pitch-yaw radians."""

    xyz_m: tuple[float, float, float]
    rpy_rad: tuple[float, float, float]

    def transform(self) -> np.ndarray:
        return pose_matrix(self.xyz_m, self.rpy_rad)


def load_frame(path: Path) -> Frame:
    """A frame JSON: {"xyz_m": [3], "rpy_rad": [3]}, or any JSON (a design.json) with "attach_frame"."""
    try:
        data = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise MeshFileError(f"cannot read the frame {path}: {exc}") from None
    data = data.get("attach_frame", data) if isinstance(data, dict) else data
    if not isinstance(data, dict) or set(data) != {"xyz_m", "rpy_rad"}:
        raise MeshFileError(f"{path}: a frame is {{'xyz_m': [x, y, z], 'rpy_rad': [r, p, y]}}")
    xyz, rpy = np.asarray(data["xyz_m"], float), np.asarray(data["rpy_rad"], float)
    if xyz.shape != (3,) or rpy.shape != (3,) or not (np.isfinite(xyz).all() and np.isfinite(rpy).all()):
        raise MeshFileError(f"{path}: xyz_m and rpy_rad must be three finite numbers each")
    return Frame(tuple(xyz.tolist()), tuple(rpy.tolist()))


def load_adaptation_mesh(path: Path) -> trimesh.Trimesh:
    """A closed triangle mesh in metres; refuses files that look like millimetres."""
    try:
        mesh = trimesh.load(str(path), force="mesh", process=True)
    except Exception as exc:  # trimesh raises many types for unreadable files
        raise MeshFileError(f"cannot read the mesh {path}: {exc}") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise MeshFileError(f"{path} holds no triangles")
    if float(np.max(mesh.extents)) > MAX_MESH_EXTENT_M:
        raise MeshFileError(f"{path} is {np.max(mesh.extents):.3g} units across: pass the simulation "
                            "mesh in metres, not the printable STL in millimetres")
    if not mesh.is_volume:
        raise MeshFileError(f"{path} is not a closed, consistently wound volume")
    return mesh


def load_external_adaptation(config: EnvConfig, mesh_path: Path, frame: Frame | None) -> Adaptation:
    """The mesh file as an adaptation in the object's attachment frame, with its convex parts."""
    mesh = load_adaptation_mesh(mesh_path)
    if frame is not None:  # re-express the mesh in the object's attachment frame
        from learn.objects import load_object

        attach = load_object(config.task).attach_transform()
        mesh.apply_transform(np.linalg.inv(attach) @ frame.transform())
    return Adaptation(mesh, decompose_convex(mesh))


@dataclass(frozen=True)
class MeshEnvFactory:
    """Builds environments carrying a given adaptation in the workers (decomposed once, here)."""

    config: EnvConfig
    adaptation: Adaptation

    def make(self) -> AdaptationEnv:
        return AdaptationEnv(self.config, fixed_adaptation=self.adaptation)


def learned_design_action(run_dir: Path) -> np.ndarray:
    """The normalised design vector of `design.json`, checked against its design space."""
    path = Path(run_dir) / "design.json"
    if not path.is_file():
        raise runs.RunError(f"{run_dir} has no design.json; finish the run with --resume {run_dir}")
    data = json.loads(path.read_text())
    space = get_design_space(data["design_space"])
    action = np.asarray(data["action"], dtype=float)
    if action.shape != (space.dim,):
        raise runs.RunError(f"{path}: action has {action.size} values, the {space.name} space {space.dim}")
    return action


def evaluate(run_dir: Path, episodes: int = 50, mesh: Path | None = None, frame: Frame | None = None,
             num_envs: int | None = None, processes: bool = True) -> dict:
    """Success rate and mean return of the deterministic policy.

    Writes eval.json, or eval_mesh_<stem>.json for an external mesh.
    """
    if episodes < 1:
        raise ValueError("episodes must be positive")
    run_dir = Path(run_dir)
    cfg = runs.load_config(run_dir)
    if mesh is None:
        factory = ConfigEnvFactory(cfg.env)
    else:
        factory = MeshEnvFactory(cfg.env, load_external_adaptation(cfg.env, Path(mesh), frame))
    probe = factory.make()  # also fails early on a bad mesh, before any worker starts
    obs_dim = probe.obs_dim
    probe.close()
    agent = Agent(cfg, obs_dim)
    runs.load_policy(run_dir, agent)
    action = learned_design_action(run_dir)
    design = np.zeros(1) if action.size == 0 else action
    jobs = [EpisodeJob(design, derive_seed(cfg.seed, STREAM_EVAL, i), 0, True) for i in range(episodes)]
    t0 = time.time()
    with EpisodePool(factory, agent.spec, num_envs or cfg.num_envs, processes) as pool:
        records = pool.run(agent.control, jobs)
    returns = np.array([r.rewards.sum() for r in records], dtype=float)
    result = {
        "format": EVAL_FORMAT, "run": run_dir.name, "episodes": episodes,
        "success_rate": float(np.mean([r.success for r in records])),
        "mean_return": float(returns.mean()), "std_return": float(returns.std()),
        "mean_length": float(np.mean([len(r.rewards) for r in records])),
        "design_action": action.tolist(), "design": records[0].design,
        "adaptation": "learned" if mesh is None else {
            "mesh": str(mesh), "frame": None if frame is None else {"xyz_m": list(frame.xyz_m),
                                                                   "rpy_rad": list(frame.rpy_rad)}},
        "deterministic": True, "wall_s": round(time.time() - t0, 2),
    }
    name = "eval.json" if mesh is None else f"eval_mesh_{Path(mesh).stem}.json"
    write_json_atomic(run_dir / name, result)
    return result
