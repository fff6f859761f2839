"""The one way this project writes a file: to a temporary sibling, then `os.replace` onto the name.

A reader (or a killed process) therefore sees either the old file or the new one, never half of
one. JSON is written strictly (no NaN), with numpy scalars and arrays converted.
"""

from __future__ import annotations

import contextlib
import json
import os
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path

import numpy as np


def temporary_sibling(path: Path, suffix: str = "") -> Path:
    """The hidden, per-process name `path` is written under before it is moved onto `path`.

    `suffix` is for tools that choose their output format by the file's extension.
    """
    path = Path(path)
    return path.with_name(f".{path.name}.tmp{os.getpid()}{suffix}")


def replace_into(path: Path, write: Callable[[Path], object]) -> Path:
    """Call `write(tmp)` for a temporary sibling of `path`, then move it onto `path`."""
    with replacing_all([path]) as (tmp,):
        write(tmp)
    return Path(path)


@contextlib.contextmanager
def replacing_all(paths: Iterable[Path], suffix: str = "") -> Iterator[list[Path]]:
    """Temporary siblings of `paths` to write in the block; all are moved onto their names when the
    block ends without an error, and all are removed otherwise (all or nothing)."""
    paths = [Path(p) for p in paths]
    for path in paths:
        path.parent.mkdir(parents=True, exist_ok=True)
    tmps = [temporary_sibling(p, suffix) for p in paths]
    try:
        yield tmps
        for tmp, path in zip(tmps, paths, strict=True):
            os.replace(tmp, path)
    finally:
        for tmp in tmps:
            tmp.unlink(missing_ok=True)


def write_bytes_atomic(path: Path, data: bytes) -> Path:
    return replace_into(path, lambda tmp: tmp.write_bytes(data))


def write_text_atomic(path: Path, text: str) -> Path:
    return replace_into(path, lambda tmp: tmp.write_text(text))


def write_json_atomic(path: Path, data) -> Path:
    return write_text_atomic(path, json.dumps(data, indent=2, default=_json_default, allow_nan=False) + "\n")


def _json_default(value):
    if isinstance(value, (np.floating, np.integer, np.bool_)):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")
