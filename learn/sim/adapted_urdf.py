"""The object's URDF with an adaptation link on a fixed joint (yourdfpy), as in the paper.

One writer for both sides: the environments call it for every new design, the fabrication stage
for the exported part. Collision geometry is the adaptation's convex parts (exact boxes and
cylinders, OBJ hulls otherwise); the visual is a mesh file. The object's own mesh files (its links'
visuals and collisions) are copied next to the adaptation's, so the written folder holds every file its
URDF names. Mesh paths are written relative to the URDF so a folder can be moved. Lengths in metres.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh
import yourdfpy

from learn.common.atomic_files import write_bytes_atomic, write_text_atomic
from learn.design.geometry import ConvexPart
from learn.objects.catalogue import ObjectSpec, pose_matrix
from learn.objects.urdf_geometry import mesh_file, parsed_robot

ADAPTATION_LINK = "adaptation"
ADAPTATION_JOINT = "adaptation_mount"
PLA_DENSITY_KG_M3 = 1240.0
ADAPTATION_RGBA = (0.95, 0.75, 0.1, 1.0)


@dataclass(frozen=True)
class PrintedMass:
    """How much of a printed part's volume is plastic: a solid shell of `shell_mm` (the perimeters)
    around a sparse infill. Simulation and export use the same model, so the part the robot learns
    with weighs what the printed one will (a solid body would be about twice as heavy). Defaults: the
    project's Ender-3 profile, 2 perimeters of a 0.4 mm nozzle, 40 % infill."""

    shell_mm: float = 0.8
    infill_fraction: float = 0.4

    def validate(self) -> None:
        if not (0.0 < self.infill_fraction <= 1.0):
            raise ValueError(f"infill_fraction must be in (0, 1], got {self.infill_fraction}")
        if not (0.0 <= self.shell_mm <= 10.0):
            raise ValueError(f"shell_mm must be in [0, 10], got {self.shell_mm}")

    def solid_fraction(self, mesh_m: trimesh.Trimesh) -> float:
        volume = max(float(mesh_m.volume), 1e-12)
        shell = min(volume, float(mesh_m.area) * self.shell_mm / 1000.0)
        return float((shell + self.infill_fraction * (volume - shell)) / volume)


SOLID = PrintedMass(shell_mm=0.0, infill_fraction=1.0)  # what run folders written before PrintedMass simulated


@dataclass(frozen=True)
class Adaptation:
    """What the URDF needs of an adaptation: its visual mesh, its convex parts and its mass properties."""

    visual: trimesh.Trimesh  # attachment frame, metres
    parts: tuple[ConvexPart, ...]
    solid_fraction: float  # of the volume, PrintedMass.solid_fraction of the print

    def mass_kg(self) -> float:
        return max(float(self.visual.volume), 1e-9) * PLA_DENSITY_KG_M3 * self.solid_fraction

    def inertia(self) -> tuple[np.ndarray, np.ndarray]:
        """Centre of mass (3,) and inertia tensor (3, 3) about it, the plastic spread evenly."""
        mesh = self.visual.copy()
        mesh.density = PLA_DENSITY_KG_M3 * self.solid_fraction
        return np.asarray(mesh.center_mass), np.asarray(mesh.moment_inertia)


def _write_mesh(mesh: trimesh.Trimesh, folder: Path, stem: str) -> Path:
    """Write an OBJ named by its content hash (PyBullet caches meshes by file name)."""
    data = obj_text(mesh)
    digest = hashlib.sha1(data.encode()).hexdigest()[:16]
    path = folder / f"{stem}_{digest}.obj"
    if not path.exists():
        write_text_atomic(path, data)
    return path


def obj_text(mesh: trimesh.Trimesh) -> str:
    """The OBJ text trimesh's exporter writes (vertices and faces only), about three times faster:
    environments write one per design, and a handle's body has a few thousand faces."""
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64) + 1
    return ("# https://github.com/mikedh/trimesh\n" + ("v %.8f %.8f %.8f\n" * len(vertices)) % tuple(vertices.ravel())
            + ("f %d %d %d\n" * len(faces)) % tuple(faces.ravel()) + "\n")


def _collision(part: ConvexPart, index: int, mesh_dir: Path, urdf_dir: Path) -> yourdfpy.Collision:
    if part.kind == "box":
        geometry = yourdfpy.Geometry(box=yourdfpy.Box(size=np.asarray(part.size_m)))
        origin = pose_matrix(part.xyz_m, part.rpy_rad)
    elif part.kind == "cylinder":
        geometry = yourdfpy.Geometry(cylinder=yourdfpy.Cylinder(radius=part.size_m[0], length=part.size_m[1]))
        origin = pose_matrix(part.xyz_m, part.rpy_rad)
    else:
        hull = trimesh.Trimesh(vertices=part.vertices_m).convex_hull
        path = _write_mesh(hull, mesh_dir, f"hull{index}")
        geometry = yourdfpy.Geometry(mesh=yourdfpy.Mesh(filename=os.path.relpath(path, urdf_dir)))
        origin = np.eye(4)
    return yourdfpy.Collision(name=f"adaptation_part{index}", origin=origin, geometry=geometry)


def write_adapted_urdf(spec: ObjectSpec, adaptation: Adaptation | None, out_path: Path,
                       mesh_dir: Path | None = None) -> Path:
    """Write `spec`'s URDF plus the adaptation link to `out_path` (atomically) and return the path.

    With `adaptation=None` the object's own URDF is copied. Meshes (the adaptation's and the object's
    own, copied from its folder) go to `mesh_dir` (default: the URDF's folder); a mesh file the
    object's URDF names but that is missing is an ObjectError.
    """
    out_path = Path(out_path)
    urdf_dir = out_path.parent
    mesh_dir = Path(mesh_dir) if mesh_dir is not None else urdf_dir
    mesh_dir.mkdir(parents=True, exist_ok=True)
    base = parsed_robot(spec.urdf_path)
    names = _copied_object_meshes(base, spec.urdf_path, mesh_dir, urdf_dir)
    robot = dataclasses.replace(base, links=[_renamed_meshes(link, names) for link in base.links],
                                joints=list(base.joints))
    if adaptation is not None:
        com, inertia = adaptation.inertia()
        visual_path = _write_mesh(adaptation.visual, mesh_dir, "adaptation")
        link = yourdfpy.Link(
            name=ADAPTATION_LINK,
            inertial=yourdfpy.Inertial(origin=pose_matrix(com, (0, 0, 0)), mass=adaptation.mass_kg(), inertia=inertia),
            visuals=[yourdfpy.Visual(
                name="adaptation_visual",
                geometry=yourdfpy.Geometry(mesh=yourdfpy.Mesh(filename=os.path.relpath(visual_path, urdf_dir))),
                material=yourdfpy.Material(name="adaptation_pla", color=yourdfpy.Color(rgba=np.array(ADAPTATION_RGBA))),
            )],
            collisions=[_collision(p, i, mesh_dir, urdf_dir) for i, p in enumerate(adaptation.parts)],
        )
        robot.links.append(link)
        robot.joints.append(yourdfpy.Joint(
            name=ADAPTATION_JOINT, type="fixed", parent=spec.attach_link, child=ADAPTATION_LINK,
            origin=spec.attach_transform(),
        ))
    return write_robot_urdf(robot, out_path)


def write_moved_adaptation(urdf_path: Path, out_path: Path, delta: np.ndarray) -> Path:
    """Copy an adapted URDF with the adaptation's mount moved by `delta` (4 x 4, in the attachment
    frame): a part glued on slightly off its place. Mesh paths are re-expressed relative to
    `out_path`, so the copy may live in another folder than the meshes it uses."""
    urdf_path, out_path = Path(urdf_path), Path(out_path)
    robot = yourdfpy.URDF.load(str(urdf_path), build_scene_graph=False, load_meshes=False,
                               filename_handler=yourdfpy.filename_handler_null).robot
    mounts = [j for j in robot.joints if j.name == ADAPTATION_JOINT]
    if not mounts:
        raise ValueError(f"{urdf_path} has no {ADAPTATION_JOINT!r} joint: it carries no adaptation")
    mounts[0].origin = mounts[0].origin @ np.asarray(delta, dtype=float)
    for link in robot.links:
        for element in (*link.visuals, *link.collisions):
            mesh = element.geometry.mesh if element.geometry is not None else None
            if mesh is not None:
                absolute = (urdf_path.parent / mesh.filename).resolve()
                mesh.filename = os.path.relpath(absolute, out_path.parent.resolve())
    return write_robot_urdf(robot, out_path)


def write_robot_urdf(robot: yourdfpy.Robot, out_path: Path) -> Path:
    """Write `robot` as a URDF file PyBullet reads as meant (atomically); the project's one URDF writer,
    for the objects and hand (`objects/`) as for every adapted object."""
    text = yourdfpy.URDF(robot=robot, build_scene_graph=False, load_meshes=False,
                        filename_handler=yourdfpy.filename_handler_null).write_xml_string()
    return write_bytes_atomic(Path(out_path), _origins_first(text))


def _copied_object_meshes(robot: yourdfpy.Robot, urdf_path: Path, mesh_dir: Path, urdf_dir: Path) -> dict[str, str]:
    """Each mesh file the object's URDF names (once, however many elements name it) copied into
    `mesh_dir`: {the name in the object's URDF: the copy's name relative to `urdf_dir`}."""
    names = {e.geometry.mesh.filename for link in robot.links for e in (*link.visuals, *link.collisions)
             if e.geometry is not None and e.geometry.mesh is not None}
    return {name: os.path.relpath(_copy_mesh_file(mesh_file(urdf_path, name), mesh_dir), urdf_dir)
            for name in sorted(names)}


def _renamed_meshes(link: yourdfpy.Link, names: dict[str, str]) -> yourdfpy.Link:
    """`link` (of the object's parsed URDF, shared: not changed) naming its meshes' copies, their scale
    kept. A link without meshes (every built-in object's) is returned as it is, so their URDFs are the
    bytes they always were."""
    def renamed(element):
        mesh = element.geometry.mesh if element.geometry is not None else None
        if mesh is None:
            return element
        geometry = dataclasses.replace(element.geometry, mesh=dataclasses.replace(mesh, filename=names[mesh.filename]))
        return dataclasses.replace(element, geometry=geometry)

    if not any(e.geometry is not None and e.geometry.mesh is not None for e in (*link.visuals, *link.collisions)):
        return link
    return dataclasses.replace(link, visuals=[renamed(v) for v in link.visuals],
                               collisions=[renamed(c) for c in link.collisions])


def _copy_mesh_file(source: Path, mesh_dir: Path) -> Path:
    """`source` copied into `mesh_dir` as `object_<content hash><suffix>` (PyBullet caches meshes by
    file name); a copy already there is kept, so each file is copied once per folder."""
    stat = source.stat()
    path = mesh_dir / f"object_{_file_digest(str(source.resolve()), stat.st_mtime_ns, stat.st_size)}{source.suffix}"
    if not path.exists():
        write_bytes_atomic(path, source.read_bytes())
    return path


@functools.lru_cache(maxsize=1024)
def _file_digest(path: str, mtime_ns: int, size: int) -> str:
    """The content hash of a file, read once per file version (an object has a few dozen meshes)."""
    return hashlib.sha1(Path(path).read_bytes()).hexdigest()[:16]


def _origins_first(xml_text: str | bytes) -> bytes:
    """Move each <origin> to the front of its element.

    yourdfpy writes <origin> after <geometry>; PyBullet's URDF parser then places some collision
    shapes wrongly (a bucket loaded this way was thrown off the floor), so keep the usual order.
    """
    root = ET.fromstring(xml_text)
    for tag in ("visual", "collision", "inertial"):
        for element in root.iter(tag):
            origin = element.find("origin")
            if origin is not None:
                element.remove(origin)
                element.insert(0, origin)
    ET.indent(root)  # PyBullet's XML parser failed on a 16 kB single-line file
    return ET.tostring(root, encoding="utf-8", xml_declaration=True)
