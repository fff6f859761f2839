"""One process trains a sweep's run folder at a time (learn.runs.lock): two sweeps side by side never
train one cell together, and a killed holder leaves no stale lock."""

from __future__ import annotations

import csv
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from _ppo_support import TINY_SWEEP_SPEC

from learn.experiments.sweep import run_sweep
from learn.experiments.sweep_spec import load_spec
from learn.runs.lock import RunBusyError, hold_run, is_held, lock_path

SPEC = TINY_SWEEP_SPEC


def test_a_held_run_cannot_be_held_again_until_released(tmp_path):
    run_dir = tmp_path / "runs" / "a"
    with hold_run(run_dir):
        with pytest.raises(RunBusyError, match=r"a is being trained by another process \(pid \d+\)"):
            with hold_run(run_dir):
                pass
        with hold_run(tmp_path / "runs" / "b"):  # another run is free
            pass
    with hold_run(run_dir):  # released
        pass
    assert not run_dir.exists()  # the lock lies beside the run folder, not in it


@pytest.mark.skipif(not Path("/proc/locks").is_file(), reason="is_held reads /proc/locks (Linux)")
def test_is_held_says_whether_a_process_holds_the_lock_without_taking_it(tmp_path):
    run_dir = tmp_path / "runs" / "a"
    assert is_held(run_dir) is False  # never locked: no lock file
    with hold_run(run_dir):
        assert is_held(run_dir) is True
        assert is_held(tmp_path / "runs" / "b") is False
        with pytest.raises(RunBusyError):  # asking took nothing: the holder still holds it alone
            with hold_run(run_dir):
                pass
    assert lock_path(run_dir).is_file() and is_held(run_dir) is False  # released, the file stays


def test_a_killed_holder_leaves_the_run_free(tmp_path):
    run_dir = tmp_path / "runs" / "a"
    holder = subprocess.Popen(
        [sys.executable, "-c", "import sys, time\nfrom learn.runs.lock import hold_run\n"
         f"with hold_run({str(run_dir)!r}):\n    print('held', flush=True)\n    time.sleep(600)\n"],
        stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        with pytest.raises(RunBusyError, match=f"pid {holder.pid}"):
            with hold_run(run_dir):
                pass
    finally:
        holder.send_signal(signal.SIGKILL)
        holder.wait(timeout=30)
    deadline = time.monotonic() + 10
    while True:
        try:
            with hold_run(run_dir):
                break
        except RunBusyError:
            assert time.monotonic() < deadline, "the lock outlived its holder"
            time.sleep(0.1)
    assert lock_path(run_dir).is_file()


def test_a_sweep_passes_over_a_cell_another_process_trains_and_a_later_one_completes_it(tmp_path):
    (tmp_path / "tiny.toml").write_text(SPEC)
    spec = load_spec(tmp_path / "tiny.toml")
    out = tmp_path / "results"
    busy, free = [out / "runs" / cell.name for cell in spec.cells()]
    lines = []
    with hold_run(busy):  # as another sweep would, training that cell
        rows = run_sweep(spec, out, report=lines.append)
    assert [r["run"] for r in rows] == [free.name]
    assert any(line.startswith(f"[passed over] {busy.name} is being trained by another process") for line in lines)
    assert not busy.exists()  # not touched
    assert [r["run"] for r in csv.DictReader((out / "summary.csv").open())] == [free.name]

    rows = run_sweep(spec, out, report=lines.append)  # the next invocation trains it, and skips the other
    assert [r["run"] for r in rows] == [busy.name, free.name]
    assert [r["run"] for r in csv.DictReader((out / "summary.csv").open())] == [busy.name, free.name]
