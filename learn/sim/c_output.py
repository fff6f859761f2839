"""Silencing what C libraries print below Python (pybullet's build banner, its argv on connect).

pybullet writes its "pybullet build time" banner to file descriptor 2 when it is imported, which
every `learn` and `fab` command would show first. Python's `sys.stdout`/`sys.stderr` sit a layer
above the descriptors, and a C library's stdio buffers output on its own (fully, for a pipe) and
writes it when that buffer is flushed, perhaps long after the call. So the C buffers are flushed on
the way in (what was printed before is kept) and on the way out (what was printed inside goes to
/dev/null, not into the output that follows).
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys

_LIBC = ctypes.CDLL(None)  # this process's C library, whose stdio buffers pybullet's printf


def _flush_all() -> None:
    sys.stdout.flush()
    sys.stderr.flush()
    _LIBC.fflush(None)  # fflush(NULL): every C output stream


@contextlib.contextmanager
def silenced(fd: int):
    """Send file descriptor `fd` (1: stdout, 2: stderr) to /dev/null inside the block."""
    _flush_all()
    saved = os.dup(fd)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        yield
    finally:
        _flush_all()
        os.dup2(saved, fd)
        os.close(devnull)
        os.close(saved)


def quiet_stdout():
    """`silenced(1)`: a C library's prints to standard output."""
    return silenced(1)
