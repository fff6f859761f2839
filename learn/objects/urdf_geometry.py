"""The geometry an object's URDF gives its links: the parsed URDF, its mesh files, and a link's
collision geometry as one trimesh.

The URDF is parsed with yourdfpy's null filename handler, so mesh names stay exactly as the file
gives them: paths relative to the URDF's folder (the default handler makes them absolute, which breaks
a folder written in a temporary place and then renamed). An object folder may come from someone else
(`learn.common.folder_files`): a mesh name must lead to a file inside the URDF's folder. Geometry kinds:
box, cylinder, sphere and mesh (OBJ, STL, ... as trimesh reads them, with the URDF's `scale`).
Lengths in metres; a link's geometry is expressed in its URDF link frame.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from pathlib import Path

import numpy as np
import trimesh
import yourdfpy

from learn.common.folder_files import path_inside
from learn.objects.catalogue import ObjectError

CYLINDER_SECTIONS = 16  # the object's cylinders as the reward's surface points always sampled them
SPHERE_SUBDIVISIONS = 2  # 162 vertices, within 1.2 % of the radius


def parsed_robot(urdf_path: Path) -> yourdfpy.Robot:
    """The URDF's robot, mesh names verbatim, parsed once per file version (environments write an
    adapted URDF for every design). Shared between callers: copy what you change."""
    urdf_path = Path(urdf_path)
    return _parse(str(urdf_path), urdf_path.stat().st_mtime_ns)


@functools.lru_cache(maxsize=8)
def _parse(urdf_path: str, mtime_ns: int) -> yourdfpy.Robot:
    return yourdfpy.URDF.load(urdf_path, build_scene_graph=False, load_meshes=False,
                              filename_handler=yourdfpy.filename_handler_null).robot


def mesh_file(urdf_path: Path, filename: str) -> Path:
    """The file a mesh name of `urdf_path` means: inside the URDF's folder, and present.

    ObjectError (one line naming the URDF and the mesh) for a URL, an absolute name, a name that
    leads out of the folder or a missing file."""
    urdf_path = Path(urdf_path)
    if "://" in filename:
        raise ObjectError(f"{urdf_path}: mesh {filename!r} is a URL; name meshes by paths relative to the URDF")
    path = path_inside(urdf_path.parent, filename, ObjectError, "mesh")
    if not path.is_file():
        raise ObjectError(f"{urdf_path}: mesh file {filename!r} is missing (looked for {path})")
    return path


def geometry_mesh(geometry: yourdfpy.Geometry, urdf_path: Path,
                  mesh_path: Callable[[str], Path] | None = None) -> trimesh.Trimesh:
    """A URDF geometry as a triangle mesh in its own frame (the element's origin not applied).

    `mesh_path` gives the file a mesh name means: by default `mesh_file` (inside the URDF's folder);
    `learn object init` reads a user's URDF before its folder exists and resolves the names itself."""
    if geometry.box is not None:
        return trimesh.creation.box(extents=geometry.box.size)
    if geometry.cylinder is not None:
        return trimesh.creation.cylinder(radius=geometry.cylinder.radius, height=geometry.cylinder.length,
                                         sections=CYLINDER_SECTIONS)
    if geometry.sphere is not None:
        return trimesh.creation.icosphere(subdivisions=SPHERE_SUBDIVISIONS, radius=geometry.sphere.radius)
    if geometry.mesh is not None:
        path = (mesh_path or functools.partial(mesh_file, urdf_path))(geometry.mesh.filename)
        try:
            mesh = trimesh.load(str(path), force="mesh")
        except Exception as exc:  # trimesh raises many types for unreadable files
            raise ObjectError(f"{urdf_path}: mesh file {geometry.mesh.filename!r} cannot be read: {exc}") from None
        if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
            raise ObjectError(f"{urdf_path}: mesh file {geometry.mesh.filename!r} holds no triangles")
        if geometry.mesh.scale is not None:
            scale = np.broadcast_to(np.asarray(geometry.mesh.scale, dtype=float), (3,))
            mesh.apply_transform(np.diag([*scale, 1.0]))
        return mesh
    raise ObjectError(f"{urdf_path}: a geometry with no box, cylinder, sphere or mesh")


def collision_pieces(link: yourdfpy.Link, urdf_path: Path,
                     mesh_path: Callable[[str], Path] | None = None) -> list[trimesh.Trimesh]:
    """A link's collision elements as meshes in the link frame (metres), one per element."""
    pieces = []
    for collision in link.collisions:
        mesh = geometry_mesh(collision.geometry, urdf_path, mesh_path)
        mesh.apply_transform(collision.origin if collision.origin is not None else np.eye(4))
        pieces.append(mesh)
    return pieces


def link_collision_mesh(urdf_path: Path, link_name: str) -> trimesh.Trimesh:
    """The union (concatenation) of a link's collision geometry, in the link frame (metres)."""
    robot = parsed_robot(urdf_path)
    links = {link.name: link for link in robot.links}
    if link_name not in links:
        raise ObjectError(f"{urdf_path} has no link {link_name!r}")
    pieces = collision_pieces(links[link_name], urdf_path)
    if not pieces:
        raise ObjectError(f"{urdf_path}: link {link_name!r} has no collision geometry")
    return trimesh.util.concatenate(pieces)
