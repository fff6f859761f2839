"""Pictures a user looks at before printing: the pieces as they lie on the bed, the parity chart and
the rollout GIF. Headless (matplotlib's Agg backend, PyBullet's TinyRenderer frames); every file is
written atomically.
"""

from __future__ import annotations

import io
import tempfile
from pathlib import Path

import numpy as np
import trimesh

from learn.common.atomic_files import write_bytes_atomic
from learn.sim.simulator import Sim

LIGHT_DIR = np.array([0.4, -0.5, 0.77])
PLA_RGB = np.array([0.95, 0.75, 0.1])


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


VIEWS = (  # (label, yaw_deg, pitch_deg) of PyBullet's yaw-pitch camera about the piece
    ("on the bed", 35.0, -35.0),
    ("from above", 0.0, -89.9),
    ("bed face, from below", 0.0, 89.9),
)
VIEW_PX = 360


def render_pieces(pieces: list[tuple[str, trimesh.Trimesh]], path: Path, title: str = "") -> Path:
    """`part.png`: each printed piece (mm, print orientation, bed at z = 0) at an angle, from above
    and from below (the bed face: glue area, rod channel and pin holes of a split sleeve). Rendered
    with PyBullet's TinyRenderer (a z-buffer, so holes and overhangs read correctly)."""
    plt = _pyplot()
    fig, axes = plt.subplots(len(pieces), len(VIEWS), figsize=(3.3 * len(VIEWS), 3.5 * len(pieces)), squeeze=False)
    with tempfile.TemporaryDirectory(prefix="part-render-") as scratch:
        sim = Sim()
        try:
            for row, (name, mesh) in enumerate(pieces):
                images = _render_views(sim, mesh, Path(scratch) / f"{row}.obj")
                size = " x ".join(f"{v:.1f}" for v in mesh.extents)
                for col, ((label, _, _), image) in enumerate(zip(VIEWS, images, strict=True)):
                    axes[row][col].imshow(image)
                    axes[row][col].set_axis_off()
                    axes[row][col].set_title(f"{name} ({size} mm)\n{label}" if col == 0 else label, fontsize=9)
        finally:
            sim.close()
    if title:
        fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    return _save(fig, path)


def _render_views(sim: Sim, mesh_mm: trimesh.Trimesh, obj_path: Path) -> list[np.ndarray]:
    p = sim.p
    p.resetSimulation()
    obj_path.write_text(trimesh.exchange.obj.export_obj(mesh_mm, include_normals=True, include_texture=False))
    shape = p.createVisualShape(p.GEOM_MESH, fileName=str(obj_path), meshScale=[1e-3] * 3, rgbaColor=[*PLA_RGB, 1])
    p.createMultiBody(baseMass=0, baseVisualShapeIndex=shape)
    bed = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.2, 0.2, 0.0005], rgbaColor=[0.25, 0.25, 0.28, 1])
    lo, hi = mesh_mm.bounds * 1e-3
    target = (0.5 * (lo + hi)).tolist()
    distance = 1.9 * float(np.max(hi - lo)) + 0.02
    projection = p.computeProjectionMatrixFOV(40.0, 1.0, 0.005, 5.0)
    images = []
    for label, yaw, pitch in VIEWS:
        bed_body = None
        if label == "on the bed":  # the bed only in the angled view: it would hide the bed face
            bed_body = p.createMultiBody(baseMass=0, baseVisualShapeIndex=bed,
                                         basePosition=[target[0], target[1], -5e-4])
        view = p.computeViewMatrixFromYawPitchRoll(target, distance, yaw, pitch, 0.0, 2)
        _, _, rgba, _, _ = p.getCameraImage(VIEW_PX, VIEW_PX, view, projection, renderer=p.ER_TINY_RENDERER,
                                            lightDirection=LIGHT_DIR.tolist(), shadow=0)
        images.append(np.asarray(rgba, dtype=np.uint8).reshape(VIEW_PX, VIEW_PX, 4)[:, :, :3])
        if bed_body is not None:
            p.removeBody(bed_body)
    return images


def parity_chart(rows: list[dict], path: Path, title: str) -> Path:
    """`parity.png`: success rate per condition, closed loop and open loop, the ideal as a line."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(max(7.0, 0.45 * len(rows) + 2.0), 4.2))
    names = [r["name"] for r in rows]
    colours = ["tab:blue" if r["loop"] == "closed" else "tab:orange" for r in rows]
    colours = ["tab:green" if r["name"] == "ideal" else c for r, c in zip(rows, colours, strict=True)]
    ax.bar(range(len(rows)), [r["success_rate"] for r in rows], color=colours)
    ideal = next((r["success_rate"] for r in rows if r["name"] == "ideal"), None)
    if ideal is not None:
        ax.axhline(ideal, color="tab:green", lw=1, ls="--", label="ideal")
    ax.set_xticks(range(len(rows)), names, rotation=60, ha="right", fontsize=7)
    ax.set_ylim(0.0, 1.05)
    ax.set_ylabel("success rate")
    ax.set_title(title, fontsize=10)
    ax.bar([0], [0], color="tab:blue", label="closed loop (policy)")
    ax.bar([0], [0], color="tab:orange", label="open loop (replayed joints)")
    ax.legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    return _save(fig, path)


def write_gif(frames: list[np.ndarray], path: Path, fps: float) -> Path:
    import imageio.v3 as iio

    buffer = io.BytesIO()
    iio.imwrite(buffer, np.asarray(frames, dtype=np.uint8), extension=".gif", duration=1000.0 / fps, loop=0)
    return write_bytes_atomic(path, buffer.getvalue())


def _save(fig, path: Path) -> Path:
    plt = _pyplot()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=100)
    plt.close(fig)
    return write_bytes_atomic(path, buffer.getvalue())
