"""The adapted URDF of an exported part: thin glue over `learn.adapted_urdf` (the one URDF writer).

Collision geometry is the part's exact convex pieces from the CAD stage (boxes, cylinders, hulls of
the half-torus segments, the mesh hull, the flange) converted to metres; CoACD decomposes the exported
mesh instead when asked (or for a mesh the builders did not describe). Fastener holes and the rod
channel are left out of the collision pieces: they are smaller than a finger and the channel is
filled by the rod, the parent link. Mass and inertia come from the exported mesh at PLA density.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh

from learn.adapted_urdf import Adaptation, write_adapted_urdf
from learn.geometry import ConvexPart
from learn.objects import ObjectSpec

from .cad import ConvexPieceMM
from .units import mm_to_m


@dataclass(frozen=True)
class CoacdOptions:
    """CoACD settings tuned for small printed parts: a coarse concavity threshold, few hulls, and no
    remeshing preprocess (the input is already manifold, and remeshing blurs the detail)."""

    threshold: float = 0.08
    max_convex_hull: int = 12
    preprocess_mode: str = "off"
    resolution: int = 2000
    mcts_iterations: int = 60
    mcts_max_depth: int = 2
    seed: int = 0


def exact_parts(pieces: tuple[ConvexPieceMM, ...]) -> tuple[ConvexPart, ...]:
    """The CAD stage's convex pieces in metres, as the URDF writer takes them."""
    parts = []
    for piece in pieces:
        if piece.kind == "mesh":
            parts.append(ConvexPart(kind="mesh", vertices_m=mm_to_m(np.asarray(piece.vertices_mm))))
        else:
            parts.append(
                ConvexPart(
                    kind=piece.kind,
                    size_m=tuple(float(mm_to_m(v)) for v in piece.size_mm),
                    xyz_m=tuple(float(mm_to_m(v)) for v in piece.xyz_mm),
                    rpy_rad=piece.rpy_rad,
                )
            )
    return tuple(parts)


def coacd_parts(mesh_m: trimesh.Trimesh, options: CoacdOptions = CoacdOptions()) -> tuple[ConvexPart, ...]:
    """Approximate convex decomposition of a closed mesh (metres) with CoACD."""
    import coacd  # imported here: it prints a banner and is only needed on this path

    coacd.set_log_level("error")
    result = coacd.run_coacd(
        coacd.Mesh(np.asarray(mesh_m.vertices, float), np.asarray(mesh_m.faces, np.int64)),
        threshold=options.threshold,
        max_convex_hull=options.max_convex_hull,
        preprocess_mode=options.preprocess_mode,
        resolution=options.resolution,
        mcts_iterations=options.mcts_iterations,
        mcts_max_depth=options.mcts_max_depth,
        seed=options.seed,
    )
    return tuple(ConvexPart(kind="mesh", vertices_m=np.asarray(vertices, float)) for vertices, _ in result)


def write_part_urdf(
    spec: ObjectSpec,
    mesh_m: trimesh.Trimesh,
    parts: tuple[ConvexPart, ...],
    out_path: Path,
    mesh_dir: Path,
    infill_fraction: float,
) -> Path:
    """`object_adapted.urdf`: the object plus the exported part on a fixed joint, mesh paths relative."""
    adaptation = Adaptation(visual=mesh_m, parts=parts, infill_fraction=infill_fraction)
    return write_adapted_urdf(spec, adaptation, Path(out_path), Path(mesh_dir))


def effective_solid_fraction(mesh_mm: trimesh.Trimesh, shell_mm: float, infill_fraction: float) -> float:
    """Fraction of the volume that is plastic: a solid shell `shell_mm` thick around a sparse infill."""
    volume = float(mesh_mm.volume)
    shell = min(volume, float(mesh_mm.area) * shell_mm)
    return float((shell + infill_fraction * (volume - shell)) / volume)
