"""Side views of chain designs: the start, the space's centre, random samples, learned ones.

    python docs/notes/probes/chain_gallery.py [--runs RUN ...] [--random 8] [--seed 0]
                                       [--out docs/notes/figures/chain-designs.png]

A chain lies in its attachment frame's plane y = 0, so its cut by that plane shows the whole shape:
each panel fills the section of the simulated body (`learn.design.geometry.build_mesh`, the printed body
too), marks the sphere centres, and draws the site: the face (z = 0) or the rod's section (a disc at
the origin) with the base plane the chain stands on above it. A run folder's panel shows the
design it learned (design.json) on its task's site.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from learn.design.design_file import load_design
from learn.design.geometry import build_mesh, chain_base_m
from learn.design.params import ChainParams
from learn.design.spaces import get_design_space

TO_XZ = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
"""Turns the plane y = 0 into the xy plane of a 2D drawing: (x, y, z) -> (x, z, -y)."""
ROD_RADIUS_MM = 2.0  # the bucket's wire


def draw_chain(ax, params: ChainParams, site_kind: str, title: str) -> None:
    from matplotlib.patches import Circle, PathPatch
    from matplotlib.path import Path as MplPath

    mesh = build_mesh(params, site_kind)
    section, _ = mesh.section(plane_origin=[0.0, 0.0, 0.0], plane_normal=[0.0, 1.0, 0.0]).to_2D(to_2D=TO_XZ)
    for polygon in section.polygons_full:
        rings = [np.asarray(polygon.exterior.coords)] + [np.asarray(r.coords) for r in polygon.interiors]
        vertices = np.vstack(rings) * 1000.0
        codes = np.concatenate([[MplPath.MOVETO] + [MplPath.LINETO] * (len(r) - 2) + [MplPath.CLOSEPOLY]
                                for r in rings])
        ax.add_patch(PathPatch(MplPath(vertices, codes), facecolor=(0.95, 0.75, 0.1), edgecolor="k", lw=0.8))
    spheres = np.asarray(params.spheres_xzr_m) * 1000.0
    base_mm = chain_base_m(site_kind) * 1000.0
    heights = np.concatenate([[0.0], spheres[1:, 1] + base_mm])
    ax.plot(spheres[:, 0], heights, "o-", color="tab:red", ms=3, lw=0.8)
    if site_kind == "face":
        ax.axhspan(-8.0, 0.0, color="0.6")
    else:
        ax.add_patch(Circle((spheres[0, 0], 0.0), ROD_RADIUS_MM, color="0.3"))
        ax.axhline(0.0, color="0.3", lw=0.6)
        ax.axhline(base_mm, color="0.5", lw=0.6, ls="--")
    ax.set_xlim(-95, 95)
    ax.set_ylim(-20, 110)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=8)
    ax.tick_params(labelsize=6)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", nargs="*", type=Path, default=[])
    parser.add_argument("--random", type=int, default=8)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=Path("docs/notes/figures/chain-designs.png"))
    args = parser.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt

    space = get_design_space("chain")
    panels = [(space.decode(space.initial_action()).params, "face", "start (initial_action), on a face"),
              (space.decode(space.initial_action()).params, "rod", "start, on the bucket's bail"),
              (space.default(), "face", "centre of [-1, 1]^14: a knob")]
    for run in args.runs:
        design = load_design(run)
        panels.append((design.params, design.spec.site.kind, f"learned: {run.name}"))
    rng = np.random.default_rng(args.seed)
    for i, a in enumerate(rng.uniform(-1.0, 1.0, (args.random, space.dim))):
        panels.append((space.decode(a).params, "face", f"uniform sample {i} (seed {args.seed}), on a face"))
    cols = 4
    rows = -(-len(panels) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.5 * rows), squeeze=False)
    for ax, (params, site_kind, title) in zip(axes.flat, panels, strict=False):
        draw_chain(ax, params, site_kind, title)
    for ax in list(axes.flat)[len(panels):]:
        ax.set_axis_off()
    fig.suptitle("chain designs: section y = 0 of the body (mm), sphere centres in red", fontsize=10)
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
