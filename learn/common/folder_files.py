"""Names inside a folder someone else may have made (a run, an export, an object).

Such folders are shared, so the names their files give (a mesh in a URDF, a run in a report) and the
files themselves are untrusted: each must stay inside its folder once symlinks are resolved. An
absolute name, a `../` that climbs out, or a symlink that points elsewhere is refused, so that opening
a shared folder reads and writes nothing outside it.
"""

from __future__ import annotations

from pathlib import Path

PROJECT_DIR = Path(__file__).resolve().parents[2]
"""the checkout (or installed tree) that holds learn/, objects/ and sweeps/"""


def path_inside(folder: Path, name: str | Path, error: type[Exception], what: str = "") -> Path:
    """`folder / name`, or `error` when `name` (or a symlink on its way) leads out of `folder`."""
    folder = Path(folder)
    name_text = str(name)
    label = f"{what} " if what else ""
    if not name_text or Path(name_text).is_absolute() or "\x00" in name_text:
        raise error(f"{folder}: {label}{name_text!r} must be a path inside the folder, not an absolute one")
    path = folder / name_text
    if not is_inside(folder, path):
        raise error(f"{folder}: {label}{name_text!r} leads outside the folder (a '..' or a symlink), "
                    "so it is not read")
    return path


def is_inside(folder: Path, path: Path) -> bool:
    """Does `path`, symlinks resolved, lie in `folder` (symlinks resolved)?"""
    try:
        Path(path).resolve().relative_to(Path(folder).resolve())
    except ValueError:
        return False
    return True


def check_urdf_meshes(urdf_path: Path, error: type[Exception]) -> list[Path]:
    """The mesh files `urdf_path` names, each checked to lie inside the URDF's folder.

    A URL (`package://`, `file://`), an absolute name or one that climbs out is `error`: a shared
    URDF must not make the simulator read files elsewhere on this machine."""
    import xml.etree.ElementTree as ElementTree

    urdf_path = Path(urdf_path)
    try:
        root = ElementTree.fromstring(urdf_path.read_bytes())
    except (OSError, ElementTree.ParseError) as exc:
        raise error(f"{urdf_path} does not load: it is not a readable URDF ({exc})") from None
    meshes = []
    for mesh in root.iter("mesh"):
        name = mesh.get("filename", "")
        if "://" in name:
            raise error(f"{urdf_path}: mesh {name!r} is a URL; a shared URDF names its meshes by paths inside "
                        "its folder")
        meshes.append(path_inside(urdf_path.parent, name, error, "mesh"))
    return meshes
