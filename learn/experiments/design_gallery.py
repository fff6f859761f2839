"""Figure 5: `fig5_designs_<space>.png`, the learned designs of "ours" in one design space, rendered.

One panel per environment (rows: the hands that have a run in the space; columns: the tasks), each the
best seed of its cell by evaluation success (the lowest seed on a tie), with that success and the
seeds it was chosen from in its title. A design whose policy fails its evaluation (success below
`FAILED_BELOW`) is marked as failed: a picture of a design is no evidence that it works.

The scene is the environment right after the design step (friction 1 runs of the paper's setting),
rendered with PyBullet's TinyRenderer at `GALLERY_PX` per panel: one small frame per panel, so a
report stays cheap. The camera looks at the point between the adaptation's attachment site and the
hand's start pose, from far enough to hold both (`gallery_camera`).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from learn.common.figure_files import pyplot, save_figure
from learn.experiments.claims import NOMINAL_FRICTION
from learn.methods.registry import METHODS
from learn.objects.catalogue import TASKS
from learn.runs.records import RunRecord
from learn.sim.hands import HANDS

GALLERY_SPACES = ("primitive", "handle", "mesh", "mesh_axes", "chain")
GALLERY_PX = (480, 360)
FAILED_BELOW = 0.5  # evaluation success under which a design is marked as failed
SITE_WEIGHT = 0.6  # the camera's target leans to the site: the adaptation is the subject
FRAME_MARGIN = 1.3  # camera distance per metre between site and hand
MIN_DISTANCE_M = 0.45
FAILED_COLOUR = "tab:red"


def best_runs(curves: list[RunRecord], space: str) -> dict[tuple[str, str], tuple[RunRecord, int]]:
    """(hand, task) -> (the best seed's run of a method that learns the design ("ours") in `space` at
    friction 1 by evaluation success, the number of seeds it was chosen from)."""
    cells: dict[tuple[str, str], list[RunRecord]] = {}
    for c in curves:
        if (c.cell.design == space and METHODS[c.cell.method].learns_design
                and c.cell.friction == NOMINAL_FRICTION):
            cells.setdefault((c.cell.hand, c.cell.task), []).append(c)
    return {key: (min(runs, key=lambda r: (-r.eval_success, r.cell.seed)), len(runs)) for key, runs in cells.items()}


def gallery_camera(site_m: np.ndarray, hand_m: np.ndarray):
    """A camera holding both the adaptation's site and the hand (`learn.sim.envs.Camera`); positions (3,) m."""
    from learn.sim.envs import Camera

    target = SITE_WEIGHT * np.asarray(site_m, float) + (1.0 - SITE_WEIGHT) * np.asarray(hand_m, float)
    separation_m = float(np.linalg.norm(np.asarray(site_m, float) - np.asarray(hand_m, float)))
    return Camera(tuple(target.tolist()), MIN_DISTANCE_M + FRAME_MARGIN * separation_m)


def render_design(run: RunRecord) -> np.ndarray:
    """(h, w, 3) uint8: the run's learned design on its object, with the hand at its start pose."""
    from learn.design.print_cost import PAPER
    from learn.sim.envs import AdaptationEnv, EnvConfig

    cell = run.cell
    action = json.loads((run.run_dir / "design.json").read_text())["action"]
    # The paper's free design step, as these runs trained: the default budget would refuse their designs.
    env = AdaptationEnv(EnvConfig(task=cell.task, hand=cell.hand, design_space=cell.design, init_noise_m=0.0,
                                  cost=PAPER))
    try:
        env.reset(seed=0)
        env.step({"design": np.asarray(action, float) if action else np.zeros(1)})
        camera = gallery_camera(env.site_pose()[:3, 3], env.hand.state().position_m)
        return env.render(width=GALLERY_PX[0], height=GALLERY_PX[1], camera=camera)
    finally:
        env.close()


def _panel_title(run: RunRecord, n_seeds: int) -> tuple[str, str]:
    """The panel's title and its colour: failed designs in red."""
    c = run.cell
    chosen = f"seed {c.seed}, best of {n_seeds}" if n_seeds > 1 else f"seed {c.seed}, the only one"
    if run.eval_success < FAILED_BELOW:
        return f"{c.hand} / {c.task}: FAILED, eval {run.eval_success:.2f}\n({chosen})", FAILED_COLOUR
    return f"{c.hand} / {c.task}: eval {run.eval_success:.2f}\n({chosen})", "black"


def _mark_failed(ax) -> None:
    for spine in ax.spines.values():
        spine.set(visible=True, color=FAILED_COLOUR, linewidth=3)


def plot_gallery(curves: list[RunRecord], space: str, path: Path) -> Path | None:
    """The gallery of `space` (see the module docstring); None when "ours" has no run in it."""
    chosen = best_runs(curves, space)
    if not chosen:
        return None
    hands = [h for h in HANDS if any(hand == h for hand, _ in chosen)]  # no row of empty panels
    plt = pyplot()
    fig, axes = plt.subplots(len(hands), len(TASKS), figsize=(12, 3.4 * len(hands) + 0.6), squeeze=False)
    for i, hand in enumerate(hands):
        for j, task in enumerate(TASKS):
            ax = axes[i][j]
            ax.set_xticks([])
            ax.set_yticks([])
            if (hand, task) not in chosen:
                ax.set_axis_off()
                ax.set_title(f"{hand} / {task}: no run", fontsize=9)
                continue
            run, n_seeds = chosen[(hand, task)]
            ax.imshow(render_design(run))
            title, colour = _panel_title(run, n_seeds)
            ax.set_title(title, fontsize=9, color=colour)
            if colour == FAILED_COLOUR:
                _mark_failed(ax)
    fig.suptitle(f"Figure 5: learned {space} designs of ours, the best seed per environment by evaluation "
                 f"success (failed: below {FAILED_BELOW:g})")
    fig.tight_layout()
    return save_figure(fig, path)
