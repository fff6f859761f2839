"""The adapted URDF of an exported part: thin glue over `learn.sim.adapted_urdf` (the one URDF writer).

Collision geometry is the part's exact convex pieces from the CAD stage (boxes, cylinders, hulls of
the half-torus segments, the mesh hull, the flange: `Part.collision_parts_m`, already in metres);
CoACD decomposes the exported mesh instead when asked (or for a mesh the builders did not describe).
Fastener holes and the rod channel are left out of the collision pieces: they are smaller than a
finger and the channel is filled by the rod, the parent link. Mass and inertia come from the
exported mesh at PLA density and the print's solid fraction (`learn.sim.adapted_urdf.PrintedMass`,
the model training simulates).
"""

from __future__ import annotations

from pathlib import Path

import trimesh

from learn.design.geometry import ConvexPart, decompose_convex
from learn.objects.catalogue import ObjectSpec
from learn.sim.adapted_urdf import Adaptation, write_adapted_urdf


def coacd_parts(mesh_m: trimesh.Trimesh) -> tuple[ConvexPart, ...]:
    """The project's one convex decomposition (`learn.design.geometry.decompose_convex`) of the part."""
    return decompose_convex(mesh_m)


def write_part_urdf(
    spec: ObjectSpec,
    mesh_m: trimesh.Trimesh,
    parts: tuple[ConvexPart, ...],
    out_path: Path,
    mesh_dir: Path,
    solid_fraction: float,
) -> Path:
    """`object_adapted.urdf`: the object plus the exported part on a fixed joint, mesh paths relative."""
    adaptation = Adaptation(visual=mesh_m, parts=parts, solid_fraction=solid_fraction)
    return write_adapted_urdf(spec, adaptation, Path(out_path), Path(mesh_dir))
