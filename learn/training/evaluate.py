"""Deterministic evaluation of a trained run: the design mean and the control mean, no noise.

`evaluate(run_dir, episodes)` uses the run's learned design (from `design.json`) and final policy
and writes `eval.json`. With `mesh=` the adaptation is instead a given mesh file (metres, expressed
in `frame`, a pose relative to the attach link; the object's own attachment frame by default), as
the sim-print parity check needs: the policy still sees the learned design vector, the physics
uses the given shape. Evaluation episodes use seeds disjoint from training's.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from learn.common.atomic_files import write_json_atomic
from learn.common.progress import episode_bar
from learn.common.seeds import STREAM_EVAL, derive_seed
from learn.design.design_file import load_design
from learn.design.geometry import decompose_convex
from learn.design.mesh_file import Frame, load_adaptation_mesh
from learn.methods.registry import METHODS
from learn.objects.catalogue import load_object
from learn.runs import folder as runs
from learn.runs.config import TrainConfig
from learn.sim.adapted_urdf import Adaptation
from learn.sim.envs import AdaptationEnv, EnvConfig
from learn.training.agent import Agent
from learn.training.rollouts import ConfigEnvFactory, EpisodeJob, EpisodePool

EVAL_FORMAT = "robot-adaptations/eval@1"


def load_external_adaptation(config: EnvConfig, mesh_path: Path, frame: Frame | None) -> Adaptation:
    """The mesh file as an adaptation in the object's attachment frame, with its convex parts."""
    mesh = load_adaptation_mesh(mesh_path)
    if frame is not None:  # re-express the mesh in the object's attachment frame
        attach = load_object(config.task).attach_transform()
        mesh.apply_transform(np.linalg.inv(attach) @ frame.transform())
    return Adaptation(mesh, decompose_convex(mesh), config.mass.solid_fraction(mesh))


@dataclass(frozen=True)
class MeshEnvFactory:
    """Builds environments carrying a given adaptation in the workers (decomposed once, here)."""

    config: EnvConfig
    adaptation: Adaptation

    def make(self) -> AdaptationEnv:
        return AdaptationEnv(self.config, fixed_adaptation=self.adaptation)


def learned_design_action(run_dir: Path, cfg: TrainConfig) -> np.ndarray:
    """The normalised design vector of the run's validated `design.json` (`learn.design.design_file`)."""
    design = load_design(run_dir)
    if (design.task, design.hand, design.design_space) != (cfg.env.task, cfg.env.hand, cfg.env.design_space):
        raise runs.RunError(f"{run_dir}: design.json is of a {design.task}/{design.hand}/{design.design_space} "
                            f"run, config.json of a {cfg.env.task}/{cfg.env.hand}/{cfg.env.design_space} run")
    return np.asarray(design.action, dtype=float)


def evaluation_designs(cfg: TrainConfig, action: np.ndarray, episodes: int) -> np.ndarray:
    """(episodes, max(d, 1)) design actions: the learned one for every episode, or for a universal
    (control-up) policy a uniform design per episode from the evaluation stream, as it was trained."""
    if METHODS[cfg.method].universal and action.size:
        rng = np.random.default_rng(derive_seed(cfg.seed, STREAM_EVAL, episodes, action.size))
        return rng.uniform(-1.0, 1.0, (episodes, action.size))
    return np.repeat((np.zeros(1) if action.size == 0 else action)[None], episodes, axis=0)


def evaluation_jobs(cfg: TrainConfig, action: np.ndarray, episodes: int) -> list[EpisodeJob]:
    """The evaluation episodes of a run with design `action` (deterministic, no action noise): episode i
    starts from seed derive_seed(run seed, STREAM_EVAL, i), disjoint from training's; the same episodes
    for the final policy (`evaluate`) and for every checkpoint (`learn.training.eval_curve`)."""
    designs = evaluation_designs(cfg, action, episodes)
    return [EpisodeJob(designs[i], derive_seed(cfg.seed, STREAM_EVAL, i), 0, True) for i in range(episodes)]


def evaluate(run_dir: Path, episodes: int = 50, mesh: Path | None = None, frame: Frame | None = None,
             num_envs: int | None = None, processes: bool = True, progress: bool = False) -> dict:
    """Success rate and mean return of the deterministic policy, and each episode's success and return
    (episode i starts from seed derive_seed(run seed, STREAM_EVAL, i)).

    Writes eval.json, or eval_mesh_<stem>.json for an external mesh. `progress`: a bar of finished
    episodes on stderr.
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
    action = learned_design_action(run_dir, cfg)
    t0 = time.time()
    with EpisodePool(factory, agent.spec, num_envs or cfg.num_envs, processes) as pool:
        bar = episode_bar(episodes, progress, desc="eval")
        try:
            records = pool.run(agent.control, evaluation_jobs(cfg, action, episodes), on_episode=bar.tick)
        finally:
            bar.close()
    returns = np.array([r.rewards.sum() for r in records], dtype=float)
    successes = [bool(r.success) for r in records]
    result = {
        "format": EVAL_FORMAT, "run": run_dir.name, "episodes": episodes,
        "success_rate": float(np.mean(successes)),
        "mean_return": float(returns.mean()), "std_return": float(returns.std()),
        "episode_successes": successes, "episode_returns": returns.tolist(),
        "mean_length": float(np.mean([len(r.rewards) for r in records])),
        "design_action": action.tolist(), "design": records[0].design,
        "designs": f"uniform per episode ({cfg.method})" if METHODS[cfg.method].universal else "learned",
        "adaptation": "learned" if mesh is None else {
            "mesh": str(mesh), "frame": None if frame is None else {"xyz_m": list(frame.xyz_m),
                                                                   "rpy_rad": list(frame.rpy_rad)}},
        "deterministic": True, "wall_s": round(time.time() - t0, 2),
    }
    name = "eval.json" if mesh is None else f"eval_mesh_{Path(mesh).stem}.json"
    write_json_atomic(run_dir / name, result)
    return result
