"""`learn sweep`: a small grid completes, a second invocation skips finished runs, a killed run resumes."""

from __future__ import annotations

import csv
import subprocess
import sys

import pytest
from _ppo_support import TINY, deterministic_metrics

from learn.sweep import SweepError

SPEC = """
name = "tiny"
tasks = ["box"]
designs = ["handle"]
methods = ["ours", "random"]
seeds = [0]
steps = 160
eval_episodes = 2
[ppo]
""" + "\n".join(f"{k} = {v}" for k, v in TINY.items()) + "\n"


def sweep(*args, cwd):
    return subprocess.run([sys.executable, "-m", "learn.cli", "sweep", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=900)


def test_sweep_completes_skips_and_resumes(tmp_path):
    (tmp_path / "tiny.toml").write_text(SPEC)
    done = sweep("tiny.toml", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "[2/2]" in done.stdout
    out = tmp_path / "results" / "tiny"
    rows = list(csv.DictReader((out / "summary.csv").open()))
    assert [r["run"] for r in rows] == ["box-panda-handle-ours-s0-f1", "box-panda-handle-random-s0-f1"]
    assert all(int(r["steps"]) >= 160 and r["eval_success"] != "" for r in rows)

    ours = out / "runs" / rows[0]["run"]
    policy_mtime = (ours / "policy.pt").stat().st_mtime_ns
    metrics_before = deterministic_metrics(ours)
    done = sweep("tiny.toml", cwd=tmp_path)  # everything finished: nothing retrains
    assert done.returncode == 0 and (ours / "policy.pt").stat().st_mtime_ns == policy_mtime
    (out / "summary.csv").unlink()
    done = sweep("tiny.toml", "--summary-only", cwd=tmp_path)  # the summary comes back from the runs
    assert done.returncode == 0 and list(csv.DictReader((out / "summary.csv").open())) == rows

    # A kill after the last checkpoint but before the final policy: the next invocation resumes it.
    (ours / "policy.pt").unlink()
    (ours / "eval.json").unlink()
    done = sweep("tiny.toml", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (ours / "policy.pt").is_file() and deterministic_metrics(ours) == metrics_before


def test_grid_order_per_task_designs_and_waves(tmp_path):
    from learn.sweep import load_spec

    (tmp_path / "grid.toml").write_text(
        'name = "g"\ntasks = ["box", "drawer"]\nmethods = ["ours", "control-up", "up-cmaes"]\nseeds = [0, 1]\n'
        'designs = { box = ["handle", "none"], drawer = ["primitive"] }\n')
    spec = load_spec(tmp_path / "grid.toml")
    names = [c.name.rsplit("-f", 1)[0] for c in spec.cells()]
    seed0 = ["box-panda-handle-ours-s0", "box-panda-none-ours-s0", "drawer-panda-primitive-ours-s0",
             "box-panda-handle-control-up-s0", "drawer-panda-primitive-control-up-s0",
             "box-panda-handle-up-cmaes-s0", "drawer-panda-primitive-up-cmaes-s0"]
    assert names == seed0 + [n.replace("-s0", "-s1") for n in seed0]
    waves = [[c.name.rsplit("-f", 1)[0] for c in w] for w in spec.waves()]
    assert waves[0] == seed0[:5] and waves[1] == seed0[5:] and len(waves) == 4
    (tmp_path / "bad.toml").write_text('name = "g"\ntasks = ["box"]\ndesigns = { drawer = ["primitive"] }\n')
    with pytest.raises(SweepError, match="designs table"):
        load_spec(tmp_path / "bad.toml")


def test_a_priced_spec_names_its_runs_apart_and_passes_the_cost_on(tmp_path):
    from learn.sweep import load_spec

    (tmp_path / "cost.toml").write_text('name = "c"\ntasks = ["box"]\n[cost]\nmax_print_min = 90\n')
    spec = load_spec(tmp_path / "cost.toml")
    assert [c.name for c in spec.cells()] == ["box-panda-primitive-ours-s0-f1-w0-b90"]
    assert spec.cost_config.max_print_min == 90
    (tmp_path / "bad.toml").write_text('name = "c"\ntasks = ["box"]\n[cost]\nmax_print_min = -1\n')
    with pytest.raises(SweepError, match="cost"):
        load_spec(tmp_path / "bad.toml")


def test_bad_spec_is_a_clear_error(tmp_path):
    (tmp_path / "bad.toml").write_text('name = "x"\ntasks = ["boxx"]\n')
    done = sweep("bad.toml", cwd=tmp_path)
    assert done.returncode != 0 and "unknown task" in done.stderr and "Traceback" not in done.stderr
    (tmp_path / "typo.toml").write_text('name = "x"\ntasks = ["box"]\nseed = [0]\n')
    done = sweep("typo.toml", cwd=tmp_path)
    assert done.returncode != 0 and "seed" in done.stderr and "Traceback" not in done.stderr
    assert not (tmp_path / "results").exists()


def test_ray_backend_gives_the_local_results(tmp_path):
    """The same spec on a local Ray gives the same runs as the local backend (wall time aside)."""
    pytest.importorskip("ray")
    spec = SPEC.replace('methods = ["ours", "random"]', 'methods = ["ours"]').replace('"handle"', '"handle", "none"')
    (tmp_path / "tiny.toml").write_text(spec)
    results = {}
    for backend in ("local", "ray"):
        done = sweep("tiny.toml", "--backend", backend, "--out", tmp_path / backend, cwd=tmp_path)
        assert done.returncode == 0, done.stderr[-3000:]
        rows = list(csv.DictReader((tmp_path / backend / "summary.csv").open()))
        results[backend] = [{k: v for k, v in r.items() if k != "wall_s"} for r in rows]
    assert len(results["local"]) == 2 and results["local"] == results["ray"]


def test_specs_sharing_a_results_folder_keep_each_others_rows(tmp_path):
    from learn.sweep import SUMMARY_COLUMNS, _other_specs_rows, write_summary

    rows = [dict.fromkeys(SUMMARY_COLUMNS, "1") | {"run": name} for name in ("a-run", "b-run")]
    write_summary(tmp_path / "summary.csv", rows)
    kept = _other_specs_rows(tmp_path / "summary.csv", {"a-run"})
    assert [r["run"] for r in kept] == ["b-run"]
    assert _other_specs_rows(tmp_path / "missing.csv", {"a-run"}) == []
