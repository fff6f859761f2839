"""Evaluation success along training: every checkpoint's deterministic policy with its design mean.

Training success (`metrics.csv`) samples designs and actions, so it can stay far below what the
deterministic policy does (a box chain ended at 0.06 training success and 0.86 in evaluation); the
steps a run needs to *solve* the task are read off this curve instead. `evaluate_checkpoints(run_dir)`
evaluates each `ckpt_*.pt` of a PPO run on the evaluation seeds of `learn.training.evaluate` (the same
episodes for every checkpoint) and writes `eval_curve.json` and `eval_curve.png` into the run folder.
"""

from __future__ import annotations

import contextlib
import time
from pathlib import Path

import numpy as np

from learn.common.atomic_files import write_json_atomic
from learn.common.progress import episode_bar
from learn.methods.registry import METHODS
from learn.runs import folder as runs
from learn.runs.metrics import read_metrics
from learn.training.agent import Agent
from learn.training.evaluate import evaluation_jobs
from learn.training.rollouts import ConfigEnvFactory, EpisodePool

CURVE_FORMAT = "robot-adaptations/eval-curve@1"
CURVE_FILE = "eval_curve.json"
CURVE_PNG = "eval_curve.png"


def evaluate_checkpoints(run_dir: Path, episodes: int = 20, num_envs: int | None = None, processes: bool = True,
                         report=None, progress: bool = False) -> dict:
    """Success rate and mean return of each checkpoint (deterministic design mean and control);
    `report(point)` is called after each. Raises runs.RunError for a run without checkpoints or a
    CMA-ES run (its checkpoints hold a search state, not a policy). `progress`: a bar of finished
    episodes over all checkpoints on stderr."""
    if episodes < 1:
        raise ValueError("episodes must be positive")
    run_dir = Path(run_dir)
    cfg = runs.load_config(run_dir)
    if METHODS[cfg.method].searches:
        raise runs.RunError(f"{run_dir}: a CMA-ES run; its checkpoints hold a search state, not a policy")
    found = runs.list_checkpoints(run_dir)
    if not found:
        raise runs.RunError(f"{run_dir} has no checkpoints (ckpt_*.pt); results/ keeps runs without them")
    factory = ConfigEnvFactory(cfg.env)
    probe = factory.make()
    agent = Agent(cfg, probe.obs_dim)
    probe.close()
    points, t0 = [], time.time()
    bar = episode_bar(episodes * len(found), progress, desc=f"eval {len(found)} checkpoints")
    with EpisodePool(factory, agent.spec, num_envs or cfg.num_envs, processes) as pool, contextlib.closing(bar):
        for steps, path in found:
            runs.load_weights(path, agent)
            records = pool.run(agent.control, evaluation_jobs(cfg, agent.design_mean(), episodes),
                               on_episode=bar.tick)
            point = {"env_steps": steps, "success_rate": float(np.mean([r.success for r in records])),
                     "mean_return": float(np.mean([r.rewards.sum() for r in records])),
                     "refused": int(sum(r.design_error is not None for r in records))}
            points.append(point)
            if report is not None:
                with bar.paused():
                    report(point)
    result = {"format": CURVE_FORMAT, "run": run_dir.name, "episodes": episodes, "deterministic": True,
              "points": points, "wall_s": round(time.time() - t0, 2)}
    write_json_atomic(run_dir / CURVE_FILE, result)
    plot_eval_curve(run_dir, result)
    return result


def steps_to(points: list[dict], success: float) -> int | None:
    """The first checkpoint's step count whose evaluation success is at least `success` (None: never)."""
    return next((p["env_steps"] for p in points if p["success_rate"] >= success), None)


def plot_eval_curve(run_dir: Path, result: dict) -> Path:
    """eval_curve.png: evaluation success per checkpoint over the run's training success."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt

    rows = read_metrics(run_dir)
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot([float(r["env_steps"]) for r in rows], [float(r["charts/success_rate"]) for r in rows],
            color="0.7", lw=1, label="training (sampled designs and actions)")
    points = result["points"]
    ax.plot([p["env_steps"] for p in points], [p["success_rate"] for p in points], "o-", color="C0",
            label=f"evaluation ({result['episodes']} deterministic episodes)")
    ax.set(xlabel="environment steps", ylabel="success rate", ylim=(-0.03, 1.03), title=result["run"])
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    out = Path(run_dir) / CURVE_PNG
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
