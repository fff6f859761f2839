"""One process at a time per run folder of a sweep, so that two sweeps of overlapping specs (the
campaign's do overlap) or the same spec started twice never train one folder together.

The lock is an advisory `flock` on `runs/.locks/<run>.lock`, beside the run folder rather than in
it, so that a folder's contents stay what `learn train` writes. The kernel drops the lock when the
holding process ends, however it ends, so a killed sweep leaves no stale lock; the file itself stays
(deleting it would let a second process lock a fresh file while a third still holds the old one).
Local file systems only: flock over NFS is not to be relied on (a Ray cluster's shared folder).
"""

from __future__ import annotations

import fcntl
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from learn.runs.folder import RunError

LOCKS_DIR = ".locks"


class RunBusyError(RunError):
    """Another process is training this run folder."""


def lock_path(run_dir: Path) -> Path:
    run_dir = Path(run_dir)
    return run_dir.parent / LOCKS_DIR / f"{run_dir.name}.lock"


def is_held(run_dir: Path) -> bool | None:
    """Whether some process holds `run_dir`'s lock now; None where the kernel does not say (no
    /proc/locks). Read from /proc/locks rather than by trying the lock, which for an instant would
    turn away a sweep that wants the folder."""
    path = lock_path(run_dir)
    if not path.is_file():
        return False
    try:
        table = Path("/proc/locks").read_text()
    except OSError:
        return None
    st = path.stat()
    # a line: "1: FLOCK  ADVISORY  WRITE 3127 00:2a:123456 0 EOF" (major:minor:inode in hex, inode decimal)
    device = f"{os.major(st.st_dev):02x}:{os.minor(st.st_dev):02x}:{st.st_ino}"
    return any(f" {device} " in line and "FLOCK" in line for line in table.splitlines())


@contextmanager
def hold_run(run_dir: Path) -> Iterator[None]:
    """Hold `run_dir`'s lock for the block; RunBusyError at once if another process holds it."""
    path = lock_path(run_dir)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.pread(fd, 64, 0).decode(errors="replace").strip() or "a process"
            raise RunBusyError(f"{Path(run_dir).name} is being trained by another process ({holder})") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"pid {os.getpid()}\n".encode(), 0)
        yield
    finally:
        os.close(fd)  # releases the lock
