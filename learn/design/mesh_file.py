"""An adaptation given as a mesh file (`learn eval --mesh`) and the frame it is expressed in.

The mesh is in metres; the frame is a pose relative to the attach link's URDF frame (metres and
URDF roll-pitch-yaw radians), the object's own attachment frame unless a frame file says otherwise.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from learn.common.json_files import read_json

if TYPE_CHECKING:
    import trimesh

# trimesh and learn.objects.catalogue (scipy) are imported by the functions that load a mesh or use a frame:
# `fab.errors` subclasses MeshFileError, and every `fab` command imports it, `fab --help` included.

MAX_MESH_EXTENT_M = 0.5  # an adaptation larger than this is almost surely a millimetre file


class MeshFileError(ValueError):
    """An adaptation mesh (or its frame file) that cannot be used: unreadable, not a volume, wrong unit.

    `fab.errors.MeshFileError` (an STL `fab check` cannot read) is a subclass.
    """


@dataclass(frozen=True)
class Frame:
    """A pose relative to the attach link's URDF frame: metres and URDF roll-pitch-yaw radians."""

    xyz_m: tuple[float, float, float]
    rpy_rad: tuple[float, float, float]

    def transform(self) -> np.ndarray:
        from learn.objects.catalogue import pose_matrix

        return pose_matrix(self.xyz_m, self.rpy_rad)


def load_frame(path: Path) -> Frame:
    """A frame JSON: {"xyz_m": [3], "rpy_rad": [3]}, or any JSON (a design.json) with "attach_frame"."""
    data = read_json(path, MeshFileError, "a readable frame")
    data = data.get("attach_frame", data) if isinstance(data, dict) else data
    if not isinstance(data, dict) or set(data) != {"xyz_m", "rpy_rad"}:
        raise MeshFileError(f"{path}: a frame is {{'xyz_m': [x, y, z], 'rpy_rad': [r, p, y]}}")
    try:
        xyz, rpy = np.asarray(data["xyz_m"], float), np.asarray(data["rpy_rad"], float)
    except (TypeError, ValueError):
        raise MeshFileError(f"{path}: xyz_m and rpy_rad must be three finite numbers each") from None
    if xyz.shape != (3,) or rpy.shape != (3,) or not (np.isfinite(xyz).all() and np.isfinite(rpy).all()):
        raise MeshFileError(f"{path}: xyz_m and rpy_rad must be three finite numbers each")
    return Frame(tuple(xyz.tolist()), tuple(rpy.tolist()))


def load_adaptation_mesh(path: Path) -> trimesh.Trimesh:
    """A closed triangle mesh in metres; refuses files that look like millimetres."""
    import trimesh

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
