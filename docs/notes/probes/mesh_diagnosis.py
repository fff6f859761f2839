"""Why a learned design does or does not work: its design over training and where episodes fail.

    python docs/notes/probes/mesh_diagnosis.py RUN [RUN ...] [--out DIR] [--episodes 20]

For each run folder (any design space; old folders too, read-only):
- `<out>/<run>_design.png`: training success and holding rate, the design Gaussian's mean std, the
  body's narrower x/y extent, the normalised design vector over training as a heat map (one row per
  entry) and how far each entry's mean moved net against the path it wandered;
- `<out>/<run>_hulls.png`: the body at the design's start and as learned, drawn in the attachment
  frame (mm) beside the Panda's 80 mm opening;
- a table of the deterministic policy's episodes (seeds from the evaluation stream, as `learn eval`),
  each sorted into the first stage it fails at:
  "no touch" (the fingers never all touch the link or part), "pressed" (the holding detector fired,
  but the gripper never closed on the part with the part between the fingers: fingertips pushed onto
  the lid or part), "grasped, not moved" (a grasp, task state never past 10 % of its target),
  "moved, lost" (the task state went past 10 %, the episode still failed), "success".
The table is also written to `<out>/<run>_episodes.json`.
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

import numpy as np
import torch

from learn.common.seeds import STREAM_EVAL, derive_seed
from learn.design.design_file import load_design
from learn.design.geometry import build_mesh
from learn.design.spaces import get_design_space
from learn.objects.catalogue import load_object
from learn.runs import folder as runs
from learn.runs.metrics import read_metrics
from learn.sim.envs import AdaptationEnv
from learn.training.agent import Agent

STAGES = ("no touch", "pressed", "grasped, not moved", "moved, lost", "success")
GRASP_MIN_WIDTH_M = 0.005  # a closed gripper whose fingers stay this far apart holds something between them
PANDA_OPENING_M = 0.08


def classify_episode(env: AdaptationEnv, agent: Agent, design_action: np.ndarray, seed: int) -> dict:
    """Run one deterministic episode and name the first stage it fails at (see the module docstring)."""
    obs, _ = env.reset(seed=seed)
    obs, *_ = env.step({"design": design_action})
    target = env.spec_obj.state.target
    start_state = env.task_state()
    held = grasped = False
    best = 0.0
    info = {"success": False}
    for _ in range(env.config.control_steps):
        action, _, _ = agent.control.act(obs, None, True)
        obs, _, terminated, truncated, info = env.step({"control": action})
        held |= bool(info["holding"])
        if env.adaptation_index is not None and env.hand.closed:
            on_part = env.hand.finger_contacts(env.object_body, {env.adaptation_index}).all()
            grasped |= bool(on_part and env.hand.finger_width_m() > GRASP_MIN_WIDTH_M)
        best = max(best, (info["task_state"] - start_state) / (target - start_state))
        if terminated or truncated:
            break
    if info["success"]:
        stage = "success"
    elif best > 0.1:
        stage = "moved, lost"
    elif grasped:
        stage = "grasped, not moved"
    elif held:
        stage = "pressed"
    else:
        stage = "no touch"
    return {"seed": seed, "stage": stage, "best_progress": round(float(best), 3)}


def diagnose_episodes(run_dir: Path, episodes: int) -> list[dict]:
    cfg = runs.load_config(run_dir)
    env = AdaptationEnv(cfg.env)
    try:
        agent = Agent(cfg, env.obs_dim)
        runs.load_policy(run_dir, agent)
        action = np.asarray(load_design(run_dir).action, dtype=float)
        return [classify_episode(env, agent, action if action.size else np.zeros(1),
                                 derive_seed(cfg.seed, STREAM_EVAL, i)) for i in range(episodes)]
    finally:
        env.close()


def body_width_m(space_name: str, action: np.ndarray, site_kind: str) -> float:
    """The narrower of the body's x and y extents (attachment frame), metres: across the fingers on the box lid."""
    mesh = build_mesh(get_design_space(space_name).decode(action).params, site_kind)
    return float(min(mesh.extents[:2])) if mesh is not None else 0.0


def plot_design(run_dir: Path, out: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt

    cfg = runs.load_config(run_dir)
    site = load_object(cfg.env.task).site.kind
    rows = read_metrics(run_dir)
    steps = np.array([float(r["env_steps"]) for r in rows])
    actions = np.array([json.loads(r["design/action"]) for r in rows])
    widths = [1000 * body_width_m(cfg.env.design_space, a, site) for a in actions]
    fig, axes = plt.subplots(2, 2, figsize=(11, 6.5))
    ax = axes[0, 0]
    ax.plot(steps, [float(r["charts/success_rate"]) for r in rows], label="success")
    ax.plot(steps, [float(r["charts/holding_rate"]) for r in rows], label="holding detected", alpha=0.7)
    ax.set(xlabel="environment steps", ylabel="rate (training episodes)", ylim=(-0.02, 1.02))
    ax.legend()
    ax = axes[0, 1]
    ax.plot(steps, [float(r["design/std"]) for r in rows], color="tab:purple")
    ax.set(xlabel="environment steps", ylabel="design std (mean over entries)")
    twin = ax.twinx()
    twin.plot(steps, widths, color="tab:green")
    twin.axhline(1000 * PANDA_OPENING_M, color="tab:green", ls=":", lw=1)
    twin.set_ylabel("narrower x/y extent (mm); 80 mm dotted", color="tab:green")
    ax = axes[1, 0]
    image = ax.imshow(actions.T, aspect="auto", cmap="coolwarm", vmin=-1, vmax=1, interpolation="nearest",
                      extent=(steps[0], steps[-1], actions.shape[1] - 0.5, -0.5))
    ax.set(xlabel="environment steps", ylabel="design entry", title="design mean (normalised)")
    fig.colorbar(image, ax=ax)
    ax = axes[1, 1]
    moved = np.abs(np.diff(actions, axis=0))
    path, net = moved.sum(0), np.abs(actions[-1] - actions[0])
    ax.bar(np.arange(actions.shape[1]), net / np.maximum(path, 1e-12))
    ax.set(xlabel="design entry", ylabel="net / path length of the mean", ylim=(0, 1),
           title="1: moved one way; ~0: wandered")
    fig.suptitle(f"{run_dir.name}: {cfg.env.task} / {cfg.env.hand} / {cfg.env.design_space}")
    fig.tight_layout()
    path_png = out / f"{run_dir.name}_design.png"
    fig.savefig(path_png, dpi=90)
    plt.close(fig)
    return path_png


def plot_hulls(run_dir: Path, out: Path) -> Path | None:
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    cfg = runs.load_config(run_dir)
    space = get_design_space(cfg.env.design_space)
    if space.dim == 0:
        return None
    site = load_object(cfg.env.task).site.kind
    rows = read_metrics(run_dir)
    start = np.asarray(json.loads(rows[0]["design/action"]))
    learned = np.asarray(load_design(run_dir).action)
    fig = plt.figure(figsize=(9, 4.5))
    for k, (title, action) in enumerate((("first iteration", start), ("learned", learned))):
        mesh = build_mesh(space.decode(action).params, site)
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        ax.add_collection3d(Poly3DCollection(1000 * mesh.vertices[mesh.faces], facecolor="gold",
                                             edgecolor="k", linewidths=0.3, alpha=0.9))
        half = 1000 * PANDA_OPENING_M / 2
        z_range = (-half / 4, 1.75 * half) if site == "face" else (-half, half)
        ax.set(xlim=(-half, half), ylim=(-half, half), zlim=z_range,
               xlabel="x (mm)", ylabel="y (mm)", zlabel="z (mm)")
        ax.set_title(f"{title}: {np.round(1000 * mesh.extents, 0).astype(int).tolist()} mm")
    fig.suptitle(f"{run_dir.name} (attachment frame; axes span the Panda's 80 mm opening)")
    path_png = out / f"{run_dir.name}_hulls.png"
    fig.savefig(path_png, dpi=90)
    plt.close(fig)
    return path_png


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--out", type=Path, default=Path("runs/diagnosis"))
    parser.add_argument("--episodes", type=int, default=20)
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(1)
    for run_dir in args.runs:
        plot_design(run_dir, args.out)
        plot_hulls(run_dir, args.out)
        table = diagnose_episodes(run_dir, args.episodes)
        (args.out / f"{run_dir.name}_episodes.json").write_text(json.dumps(table, indent=1))
        counts = Counter(row["stage"] for row in table)
        print(f"{run_dir}: " + ", ".join(f"{stage} {counts.get(stage, 0)}" for stage in STAGES), flush=True)


if __name__ == "__main__":
    main()
