"""Where objects live and how runs name them: the built-in folders under `objects/`, a user's folder by
its path, and the error either gives.

Apart from `learn.objects.catalogue` (which reads the descriptions and imports scipy for their frames) so that the
command line can offer the built-in names as choices, and name an object in its messages, without
importing scipy: `learn --help` lists them. `learn.objects.catalogue` re-exports every name here.
"""

from __future__ import annotations

from pathlib import Path

from learn.common.folder_files import PROJECT_DIR

OBJECTS_DIR = PROJECT_DIR / "objects"
OBJECT_FILE = "object.json"


class ObjectError(ValueError):
    """An unknown object or a broken object description."""


def object_names() -> tuple[str, ...]:
    """The built-in objects: the folders under `objects/` that hold an object.json."""
    return tuple(sorted(p.parent.name for p in OBJECTS_DIR.glob(f"*/{OBJECT_FILE}")))


def object_folder(task: str) -> Path:
    """The folder of a built-in object's name or of an object folder's path."""
    task = str(task)
    if task in object_names():
        return OBJECTS_DIR / task
    folder = Path(task).expanduser()
    if folder.is_dir() and (folder / OBJECT_FILE).is_file():
        return folder
    if folder.is_dir():
        raise ObjectError(f"{folder} is not an object folder: it has no {OBJECT_FILE} (make one with "
                          "`learn object init`)")
    if "/" in task or folder.exists():
        raise ObjectError(f"no object folder {task}: it does not exist")
    raise ObjectError(f"unknown object/task {task!r}: choose one of {list(object_names())} or give an object "
                      "folder's path")


def task_name(folder: str | Path) -> str:
    """How a run names the object of `folder`: a built-in object's name, else the folder's absolute path
    (so that a run's config finds it from wherever a later command runs)."""
    path = Path(folder).expanduser().resolve()
    if path.parent == OBJECTS_DIR.resolve() and path.name in object_names():
        return path.name
    return str(path)


def is_builtin(task: str) -> bool:
    return str(task) in object_names()

