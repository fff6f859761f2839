"""Print orientation: which way down a piece goes on the bed, and placing it there.

Frames: the input mesh is in any frame (mm); the print frame has +z up from the bed (z = 0) and the
piece centred on x = y = 0. A direction `d` "goes down" when the rotation maps d to -z.
Candidate directions are the normals of the largest flat regions plus the six axis directions; each
is scored by the area that needs support (faces steeper than `max_overhang_deg` from vertical, not on
the bed) and the bed contact area. A piece whose mount names its bed face (a flange, a split face)
goes down on it: that is the face designed to sit on the bed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

AXES = np.array([[0, 0, -1], [0, 0, 1], [1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]], dtype=float)
N_FACE_NORMAL_CANDIDATES = 12
BED_TOL_MM = 0.02
BED_NORMAL_COS = 0.999


@dataclass(frozen=True)
class Orientation:
    down: tuple[float, float, float]  # the input-frame direction that points at the bed
    transform: np.ndarray  # (4, 4) input frame -> print frame, mm
    overhang_area_mm2: float
    bed_contact_area_mm2: float
    reason: str
    candidates_scored: int

    def to_json(self) -> dict:
        return {
            "down_in_part_frame": [round(v, 6) for v in self.down],
            "transform_part_to_print_mm": np.round(self.transform, 9).tolist(),
            "overhang_area_mm2": self.overhang_area_mm2,
            "bed_contact_area_mm2": self.bed_contact_area_mm2,
            "reason": self.reason,
            "candidates_scored": self.candidates_scored,
        }


def candidate_directions(mesh: trimesh.Trimesh) -> np.ndarray:
    """(k, 3) unit directions: the six axes and the normals of the largest coplanar face groups."""
    normals = np.round(np.asarray(mesh.face_normals), 3)
    groups, inverse = np.unique(normals, axis=0, return_inverse=True)
    area = np.bincount(inverse.reshape(-1), weights=mesh.area_faces, minlength=len(groups))
    top = groups[np.argsort(area)[::-1][:N_FACE_NORMAL_CANDIDATES]]
    dirs = np.vstack([AXES, top])
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    _, keep = np.unique(np.round(dirs, 3), axis=0, return_index=True)
    return dirs[np.sort(keep)]


def bed_faces(mesh: trimesh.Trimesh, down: np.ndarray) -> np.ndarray:
    """Mask of faces lying on the bed when `down` points at it."""
    depth = mesh.vertices @ down  # larger is lower
    lowest = depth.max()
    on_plane = np.all(depth[mesh.faces] >= lowest - BED_TOL_MM, axis=1)
    return on_plane & (mesh.face_normals @ down > BED_NORMAL_COS)


def overhang_faces(mesh: trimesh.Trimesh, down: np.ndarray, max_overhang_deg: float) -> np.ndarray:
    """Mask of faces that face downward more steeply than `max_overhang_deg` from vertical."""
    up_component = -(mesh.face_normals @ down)
    return (up_component < -np.sin(np.radians(max_overhang_deg))) & ~bed_faces(mesh, down)


def score(mesh: trimesh.Trimesh, down: np.ndarray, max_overhang_deg: float) -> tuple[float, float]:
    """(overhang area, bed contact area) in mm^2 for one direction."""
    areas = mesh.area_faces
    return (
        float(areas[overhang_faces(mesh, down, max_overhang_deg)].sum()),
        float(areas[bed_faces(mesh, down)].sum()),
    )


def placement_transform(mesh: trimesh.Trimesh, down: np.ndarray) -> np.ndarray:
    """Rotation taking `down` to -z, then a shift putting the piece on z = 0, centred on x = y = 0."""
    transform = trimesh.geometry.align_vectors(np.asarray(down, float), [0.0, 0.0, -1.0])
    rotated = trimesh.transform_points(mesh.vertices, transform)
    lo, hi = rotated.min(axis=0), rotated.max(axis=0)
    transform[:3, 3] += [-0.5 * (lo[0] + hi[0]), -0.5 * (lo[1] + hi[1]), -lo[2]]
    return transform


def choose_orientation(mesh: trimesh.Trimesh, max_overhang_deg: float = 45.0, bed_normal=None) -> Orientation:
    """The orientation with the least support area (ties: the most bed contact), or the mount's."""
    dirs = candidate_directions(mesh)
    scores = [score(mesh, d, max_overhang_deg) for d in dirs]
    if bed_normal is not None:
        down = np.asarray(bed_normal, float) / np.linalg.norm(bed_normal)
        overhang, bed = score(mesh, down, max_overhang_deg)
        reason = "the mount's bed face down"
    else:
        # Support costs material and surface finish; bed contact holds the piece down. Weigh 10:1.
        best = int(np.argmin([o - 0.1 * b for o, b in scores]))
        down, (overhang, bed) = dirs[best], scores[best]
        reason = "least support area"
    return Orientation(
        down=tuple(float(v) for v in down),
        transform=placement_transform(mesh, down),
        overhang_area_mm2=overhang,
        bed_contact_area_mm2=bed,
        reason=reason,
        candidates_scored=len(dirs),
    )


def apply_orientation(mesh: trimesh.Trimesh, orientation: Orientation) -> trimesh.Trimesh:
    """A copy of `mesh` in the print frame (faces unchanged, so the checked mesh is the written one)."""
    vertices = trimesh.transform_points(mesh.vertices, orientation.transform)
    return trimesh.Trimesh(vertices=vertices, faces=mesh.faces.copy(), process=False)
