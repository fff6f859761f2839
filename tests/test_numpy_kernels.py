"""numpy's CPU kernels are capped at AVX2 by importing learn (or fab) first, so that CMA-ES runs are the
same on every x86-64 machine (learn/__init__.py says why). Each case is a fresh interpreter: the cap
only works before numpy is imported."""

from __future__ import annotations

import os
import subprocess
import sys

import learn

REPORT = ("import os, numpy\n"
          "from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__\n"
          "print(repr(os.environ.get('NPY_DISABLE_CPU_FEATURES')))\n"
          "print(' '.join(f for f in __cpu_dispatch__ if __cpu_features__[f]))\n")


def _run(first_import: str, **env_changes) -> tuple[str, set[str]]:
    env = {k: v for k, v in os.environ.items() if k != "NPY_DISABLE_CPU_FEATURES"}
    env.update(env_changes)
    out = subprocess.run([sys.executable, "-c", f"{first_import}\n{REPORT}"], env=env,
                         capture_output=True, text=True, check=True).stdout.splitlines()
    return out[0], set(out[1].split())


def test_importing_learn_first_caps_numpy_at_avx2():
    setting, dispatched = _run("import learn")
    assert setting == repr(learn.NUMPY_CPU_CAP)
    assert not dispatched & set(learn.NUMPY_CPU_CAP.split())  # no AVX-512 kernel, on any machine


def test_fab_caps_numpy_too():
    setting, dispatched = _run("import fab")
    assert setting == repr(learn.NUMPY_CPU_CAP)
    assert not dispatched & set(learn.NUMPY_CPU_CAP.split())


def test_a_users_own_setting_is_kept():
    setting, _ = _run("import learn", NPY_DISABLE_CPU_FEATURES="")
    assert setting == repr("")


def test_numpy_imported_first_is_left_alone():
    # the parent's kernels are fixed already; setting the cap now would give its workers other ones
    setting, _ = _run("import numpy\nimport learn")
    assert setting == repr(None)
