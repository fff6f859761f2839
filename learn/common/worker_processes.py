"""Worker processes forked from one server that imported the heavy libraries once.

A spawned worker is a fresh interpreter that imports torch, pybullet and trimesh again: about 2.5 s of
CPU each on a 2-core machine, two workers per pool, one pool per training run and per evaluation, so a
short run or a few-episode evaluation spends most of its time starting workers. `worker_context`
gives multiprocessing's "forkserver" context instead: the first call in a process starts its server,
which imports `preload` once, and every later worker is a fork of that server (milliseconds). They
are forks of a single-threaded server, not of the caller, so no lock another thread of the caller
holds is copied into a worker. Results do not depend on the start method: a worker builds its
environment and policy from what it is sent.

The server starts with SIGINT ignored, and its forks keep that: a terminal's Ctrl-C reaches every
process of the group, the parent decides what it means (`learn.common.interrupt`), and a worker that
died of it would take the iteration the parent wants to finish and checkpoint. A worker still ends
when the parent closes its pool or is gone (EOF on its pipe). Workers that should stop on Ctrl-C
restore Python's handler first (`interruptible`, as a pool's initializer).
"""

from __future__ import annotations

import multiprocessing
import signal
import threading
from multiprocessing import forkserver


def worker_context(preload: list[str]):
    """The forkserver context, its server running; `preload`: the modules the server imports, so
    that a worker's target is ready when it is forked (only the call that starts the server sets it)."""
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(list(preload))
    if threading.current_thread() is threading.main_thread():
        # An ignored signal stays ignored across exec, and Python then installs no KeyboardInterrupt
        # handler: the server, and every fork of it, ignores SIGINT for good.
        previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
        try:
            forkserver.ensure_running()
        finally:
            signal.signal(signal.SIGINT, previous)
    # Outside the main thread no handler can be set: a server started there takes Ctrl-C as usual.
    return context


def interruptible() -> None:
    """A worker's initializer that makes Ctrl-C stop it (KeyboardInterrupt), as in a spawned worker."""
    signal.signal(signal.SIGINT, signal.default_int_handler)
