"""Where a sweep's runs execute: `local` (this machine's processes, `jobs` at a time) or `ray` (a Ray
task per run, on a local Ray or a cluster). Each backend yields the finished cells' rows as they end."""

from __future__ import annotations

import os
import threading
import time

from learn.experiments.sweep_cells import cell_config, run_cell
from learn.runs.names import SweepError

BACKENDS = ("local", "ray")


def _run_cell_args(args) -> dict:
    return run_cell(*args)


def _exit_with_parent(parent_pid: int) -> None:
    """Pool worker initializer: stop when the sweep that started this worker is gone (killed even
    with SIGKILL), instead of training on unseen as an orphan. The run resumes from its last
    checkpoint next time; its environment workers stop when their pipes close."""

    def watch():
        while os.getppid() == parent_pid:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch, daemon=True, name="exit-with-sweep").start()


def run_local(jobs_in: list, jobs: int):
    if jobs == 1:
        for args in jobs_in:
            yield run_cell(*args)
        return
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from multiprocessing import active_children, get_context

    pool = ProcessPoolExecutor(max_workers=jobs, mp_context=get_context("spawn"),
                               initializer=_exit_with_parent, initargs=(os.getpid(),))
    try:
        futures = [pool.submit(_run_cell_args, args) for args in jobs_in]
        for future in as_completed(futures):
            yield future.result()
    except BaseException:
        # Stopped (Ctrl-C, SIGTERM, a failed run): do not wait for the other runs to finish.
        pool.shutdown(wait=False, cancel_futures=True)
        for process in active_children():
            process.terminate()
        raise
    pool.shutdown(wait=True)


def run_ray(jobs_in: list, address: str | None):
    try:
        import ray
    except ImportError:
        raise SweepError("the ray backend needs Ray: pip install 'ray>=2.9'") from None
    ray.init(address=address, include_dashboard=False, log_to_driver=False, ignore_reinit_error=True,
             configure_logging=False)
    try:
        task = ray.remote(run_cell)
        cpus = int(ray.cluster_resources().get("CPU", 1))
        # A run's processes are its environment workers (`num_envs`, as on the local backend; its own
        # process waits on them); one asking for more CPUs than the cluster has would never start.
        pending = [task.options(num_cpus=min(cell_config(*args).num_envs, cpus)).remote(*args) for args in jobs_in]
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            yield ray.get(done[0])
    finally:
        ray.shutdown()
