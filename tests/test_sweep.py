"""`learn sweep`: a small grid completes, a second invocation skips finished runs, a killed run resumes."""

from __future__ import annotations

import csv
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from _ppo_support import TINY_SWEEP_SPEC, deterministic_metrics

from learn.design.print_cost import PRACTICAL
from learn.experiments.sweep_progress import grid_progress
from learn.experiments.sweep_spec import load_spec
from learn.runs import folder as runs
from learn.runs.metrics import read_metrics
from learn.runs.names import SweepError

SPEC = TINY_SWEEP_SPEC
PAPER_SPEC = 'objective = "paper"\n'  # the specs below test the paper's free design step


def sweep(*args, cwd):
    return subprocess.run([sys.executable, "-m", "learn.cli.main", "sweep", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=900)


def test_sweep_completes_skips_and_resumes(tmp_path):
    (tmp_path / "tiny.toml").write_text(SPEC)
    done = sweep("tiny.toml", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "[2/2]" in done.stdout
    out = tmp_path / "results" / "tiny"
    rows = list(csv.DictReader((out / "summary.csv").open()))
    tiny_ppo = "ppo.checkpoint_every=80,episodes_per_iter=4,minibatch_size=64,update_epochs=2"
    assert [r["run"] for r in rows] == [f"box-panda-handle-ours-s0-f1-{tiny_ppo}",
                                        f"box-panda-handle-random-s0-f1-{tiny_ppo}"]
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

    # A finished run kept as results/ keeps it (no policy, no checkpoints): it is done, not retrained.
    for _, checkpoint in runs.list_checkpoints(ours):
        checkpoint.unlink()
    (ours / "policy.pt").unlink()
    metrics_text = (ours / "metrics.csv").read_text()
    done = sweep("tiny.toml", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (ours / "metrics.csv").read_text() == metrics_text and not (ours / "policy.pt").exists()
    assert list(csv.DictReader((out / "summary.csv").open())) == rows
    (out / "summary.csv").unlink()
    done = sweep("tiny.toml", "--summary-only", cwd=tmp_path)  # kept runs are in the summary too
    assert done.returncode == 0 and list(csv.DictReader((out / "summary.csv").open())) == rows
    listed = sweep("tiny.toml", "--list", cwd=tmp_path)
    *cells, last = listed.stdout.splitlines()
    assert listed.returncode == 0 and all(line.endswith("done") for line in cells), listed.stdout
    assert last.startswith("2 runs: 2 done, 0 started, 0 to do; 0.00M environment steps left"), last


def test_grid_order_per_task_designs_and_waves(tmp_path):
    from learn.experiments.sweep_spec import load_spec

    (tmp_path / "grid.toml").write_text(
        PAPER_SPEC + 'name = "g"\ntasks = ["box", "drawer"]\nmethods = ["ours", "control-up", "up-cmaes"]\n'
        'seeds = [0, 1]\n'
        'designs = { box = ["handle", "none"], drawer = ["primitive"] }\n')
    spec = load_spec(tmp_path / "grid.toml")
    names = [c.name.rsplit("-f", 1)[0] for c in spec.cells()]
    seed0 = ["box-panda-handle-ours-s0", "box-panda-none-ours-s0", "drawer-panda-primitive-ours-s0",
             "box-panda-handle-control-up-s0", "drawer-panda-primitive-control-up-s0",
             "box-panda-handle-up-cmaes-s0", "drawer-panda-primitive-up-cmaes-s0"]
    assert names == seed0 + [n.replace("-s0", "-s1") for n in seed0]
    waves = [[c.name.rsplit("-f", 1)[0] for c in w] for w in spec.waves()]
    assert waves[0] == seed0[:5] and waves[1] == seed0[5:] and len(waves) == 4
    (tmp_path / "bad.toml").write_text(PAPER_SPEC + 'name = "g"\ntasks = ["box"]\n'
                                       'designs = { drawer = ["primitive"] }\n')
    with pytest.raises(SweepError, match="designs table"):
        load_spec(tmp_path / "bad.toml")


REPO = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("spec_path", sorted((REPO / "sweeps").rglob("*.toml")), ids=lambda p: p.stem)
def test_each_shipped_spec_loads_and_a_local_subset_trains_its_parents_run_folders(spec_path):
    """A subset spec shares its parent's run folders; a cell it named apart would be trained twice."""
    import re

    from learn.experiments.sweep_spec import load_spec

    spec = load_spec(spec_path)
    assert spec.cells()
    parent = re.search(r"Local subset of (\S+\.toml)", spec_path.read_text())
    if parent:
        parent_spec = load_spec(spec_path.parent / parent[1])
        assert set(spec.cells()) <= set(parent_spec.cells())
        assert spec.eval_episodes == parent_spec.eval_episodes


def test_a_priced_spec_names_its_runs_apart_and_passes_the_cost_on(tmp_path):
    from learn.experiments.sweep_spec import load_spec

    (tmp_path / "cost.toml").write_text(PAPER_SPEC + 'name = "c"\ntasks = ["box"]\n[cost]\nmax_print_min = 90\n')
    spec = load_spec(tmp_path / "cost.toml")
    assert [c.name for c in spec.cells()] == ["box-panda-primitive-ours-s0-f1-w0-b90-e2"]
    assert spec.cost_config.max_print_min == 90
    (tmp_path / "soft.toml").write_text(PAPER_SPEC + 'name = "c"\ntasks = ["box"]\n[cost]\nmax_print_min = 90\n'
                                        'refusal_at_budget = 0\n')
    assert [c.name for c in load_spec(tmp_path / "soft.toml").cells()] == ["box-panda-primitive-ours-s0-f1-w0-b90-r0-e2"]
    (tmp_path / "anneal.toml").write_text(PAPER_SPEC + 'name = "c"\ntasks = ["box"]\n[cost]\nmax_print_min = 90\n'
                                          'refusal_at_budget = 0\nbudget_anneal_steps = 80000\n')
    assert [c.name for c in load_spec(tmp_path / "anneal.toml").cells()] == [
        "box-panda-primitive-ours-s0-f1-w0-b90-r0-a80000-e2"]
    (tmp_path / "first.toml").write_text(PAPER_SPEC + 'name = "c"\ntasks = ["box"]\n[cost]\nmax_print_min = 90\n'
                                         'estimator = 1\n')  # runs the first estimator priced keep their names
    assert [c.name for c in load_spec(tmp_path / "first.toml").cells()] == ["box-panda-primitive-ours-s0-f1-w0-b90"]
    (tmp_path / "bad.toml").write_text(PAPER_SPEC + 'name = "c"\ntasks = ["box"]\n[cost]\nmax_print_min = -1\n')
    (tmp_path / "default.toml").write_text('name = "c"\ntasks = ["box"]\n')  # no objective: practical
    practical = load_spec(tmp_path / "default.toml")
    assert [c.name for c in practical.cells()] == ["box-panda-primitive-ours-s0-f1-w0-b90-r0-m20-sf3-e2"]
    assert practical.cost_config == PRACTICAL
    with pytest.raises(SweepError, match="cost"):
        load_spec(tmp_path / "bad.toml")


def test_a_spec_names_object_folders_beside_tasks(tmp_path):
    import shutil

    shutil.copytree(REPO / "objects" / "box", tmp_path / "objs" / "lidbox")
    meta = (tmp_path / "objs" / "lidbox" / "object.json")
    meta.write_text(meta.read_text().replace('"name": "box"', '"name": "lidbox"'))
    (tmp_path / "o.toml").write_text(
        PAPER_SPEC + f'name = "o"\ntasks = ["drawer"]\nobjects = ["{tmp_path / "objs" / "lidbox"}"]\n'
        'designs = { drawer = ["primitive"], lidbox = ["handle"] }\n[steps_per_env]\n"lidbox-panda" = 999\n')
    cells = load_spec(tmp_path / "o.toml").cells()
    assert [(c.name, c.steps) for c in cells] == [("drawer-panda-primitive-ours-s0-f1", 160000),
                                                  ("lidbox-panda-handle-ours-s0-f1", 999)]
    assert cells[1].task == str((tmp_path / "objs" / "lidbox").resolve())
    (tmp_path / "clash.toml").write_text(PAPER_SPEC + f'name = "c"\ntasks = ["box"]\nobjects = ["{REPO / "objects" / "box"}"]\n')
    with pytest.raises(SweepError, match="two objects are named 'box'"):
        load_spec(tmp_path / "clash.toml")
    (tmp_path / "gone.toml").write_text(PAPER_SPEC + f'name = "g"\nobjects = ["{tmp_path / "nothing"}"]\n')
    with pytest.raises(SweepError, match="objects: no object folder"):
        load_spec(tmp_path / "gone.toml")


def test_bad_spec_is_a_clear_error(tmp_path):
    (tmp_path / "bad.toml").write_text(PAPER_SPEC + 'name = "x"\ntasks = ["boxx"]\n')
    done = sweep("bad.toml", cwd=tmp_path)
    assert done.returncode != 0 and "unknown task" in done.stderr and "Traceback" not in done.stderr
    (tmp_path / "typo.toml").write_text(PAPER_SPEC + 'name = "x"\ntasks = ["box"]\nseed = [0]\n')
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
    from learn.experiments.sweep_summary import SUMMARY_COLUMNS, kept_rows, write_summary

    rows = [dict.fromkeys(SUMMARY_COLUMNS, "1") | {"run": name} for name in ("a-run", "b-run")]
    write_summary(tmp_path / "summary.csv", rows)
    kept = kept_rows(tmp_path, {"a-run"}, rewritten={"a-run"})
    assert [r["run"] for r in kept] == ["b-run"]
    assert kept_rows(tmp_path / "missing", {"a-run"}, rewritten={"a-run"}) == []


def test_a_restarted_sweep_keeps_the_rows_of_the_done_runs_it_has_not_reached(tmp_path):
    """Four campaign sweeps restarted together: each rewrites summary.csv after its first run and must
    not drop the rows of its finished runs further down the grid, nor keep one whose run is gone."""
    from learn.experiments.sweep import run_sweep
    from learn.experiments.sweep_spec import load_spec

    (tmp_path / "tiny.toml").write_text(SPEC)
    assert sweep("tiny.toml", cwd=tmp_path).returncode == 0
    out = tmp_path / "results" / "tiny"
    rows = list(csv.DictReader((out / "summary.csv").open()))

    class Stop(Exception):
        pass

    def stop_after_the_first_run(line):
        raise Stop(line)

    with pytest.raises(Stop):
        run_sweep(load_spec(tmp_path / "tiny.toml"), out, report=stop_after_the_first_run)
    assert list(csv.DictReader((out / "summary.csv").open())) == rows

    (out / "runs" / rows[1]["run"] / "policy.pt").unlink()  # no longer finished: its row goes
    (out / "runs" / rows[1]["run"] / "eval.json").unlink()
    with pytest.raises(Stop):
        run_sweep(load_spec(tmp_path / "tiny.toml"), out, report=stop_after_the_first_run)
    assert list(csv.DictReader((out / "summary.csv").open())) == rows[:1]


def _descendants(pid: int) -> set[int]:
    """Every live process below `pid` (read from /proc: Linux)."""
    parents = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        parents[int(stat.parent.name)] = int(fields[1])
    found, frontier = set(), {pid}
    while frontier:
        frontier = {child for child, parent in parents.items() if parent in frontier} - found
        found |= frontier
    return found


def _alive(pid: int) -> bool:
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads the process tree from /proc")
def test_stopping_a_sweep_stops_its_runs(tmp_path):
    """`kill` on a sweep with --jobs 2 leaves no training process behind (they resume next time)."""
    (tmp_path / "long.toml").write_text(SPEC.replace("steps = 160", "steps = 1000000"))
    sweep_proc = subprocess.Popen([sys.executable, "-m", "learn.cli.main", "sweep", "long.toml", "--jobs", "2"],
                                  cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    runs_dir = tmp_path / "results" / "tiny" / "runs"
    deadline = time.time() + 300
    while len(list(runs_dir.glob("*/metrics.csv"))) < 2 and time.time() < deadline:
        time.sleep(1.0)
    assert len(list(runs_dir.glob("*/metrics.csv"))) == 2, "both runs should be training"
    below = _descendants(sweep_proc.pid)
    assert len(below) >= 2
    os.kill(sweep_proc.pid, signal.SIGTERM)
    _, err = sweep_proc.communicate(timeout=60)
    assert sweep_proc.returncode != 0 and "resumes" in err
    deadline = time.time() + 30
    while any(_alive(pid) for pid in below) and time.time() < deadline:
        time.sleep(0.5)
    assert not [pid for pid in below if _alive(pid)], "training processes outlived the sweep"


def test_a_gripper_deadband_spec_names_its_runs_apart(tmp_path):
    from learn.experiments.sweep_spec import load_spec

    (tmp_path / "g.toml").write_text(PAPER_SPEC + 'name = "g"\ntasks = ["bucket"]\nhands = ["barrett"]\n'
                                     'gripper_deadband = 0.5\n'
                                     '[cost]\nmax_print_min = 90\n')
    (cell,) = load_spec(tmp_path / "g.toml").cells()
    assert cell.name == "bucket-barrett-primitive-ours-s0-f1-g0.5-w0-b90-e2" and cell.variant == "g0.5-w0-b90-e2"
    (tmp_path / "bad.toml").write_text(PAPER_SPEC + 'name = "g"\ntasks = ["bucket"]\ngripper_deadband = 1.5\n')
    with pytest.raises(SweepError, match="gripper_deadband"):
        load_spec(tmp_path / "bad.toml")


def test_a_demonstration_spec_names_its_runs_apart(tmp_path):
    from learn.experiments.sweep_spec import load_spec

    (tmp_path / "d.toml").write_text(PAPER_SPEC + 'name = "d"\ntasks = ["bucket"]\nhands = ["barrett"]\n'
                                     'demo = { episodes = 48, noise = 0.2, hold_design_steps = 40000 }\n'
                                     'gripper_deadband = 0.5\n'
                                     '[cost]\nmax_print_min = 90\n')
    (cell,) = load_spec(tmp_path / "d.toml").cells()
    assert cell.name == "bucket-barrett-primitive-ours-s0-f1-g0.5-d48n0.2h40000-w0-b90-e2"
    assert cell.variant == "g0.5-d48n0.2h40000-w0-b90-e2"
    (tmp_path / "bad.toml").write_text(PAPER_SPEC + 'name = "d"\ntasks = ["bucket"]\ndemo = { episodes = -1 }\n')
    with pytest.raises(SweepError, match="demo table"):
        load_spec(tmp_path / "bad.toml")


def test_a_ppo_spec_names_its_runs_apart(tmp_path):
    """Two specs that differ only in their [ppo] table can share one results folder."""
    from learn.experiments.sweep_spec import load_spec

    base = PAPER_SPEC + 'name = "p"\ntasks = ["bucket"]\nhands = ["barrett"]\n'
    (tmp_path / "lr.toml").write_text(base + "[ppo]\npolicy_lr = 1e-4\n")
    (tmp_path / "same.toml").write_text(base + "[ppo]\npolicy_lr = 3e-4\n")  # the default preset's own rate
    (cell,) = load_spec(tmp_path / "lr.toml").cells()
    assert cell.name == "bucket-barrett-primitive-ours-s0-f1-ppo.policy_lr=0.0001"
    assert cell.variant == "ppo.policy_lr=0.0001"
    (plain,) = load_spec(tmp_path / "same.toml").cells()
    assert plain.name == "bucket-barrett-primitive-ours-s0-f1" and plain.variant == ""
    (tmp_path / "net.toml").write_text(base + "[ppo]\npolicy_hidden = [64, 64]\n")
    (net,) = load_spec(tmp_path / "net.toml").cells()
    assert net.name.endswith("-ppo.policy_hidden=64x64")  # no spaces or brackets in a folder name


@pytest.mark.parametrize("table, message", [("policy_lrr = 1e-4", "unknown PPO setting"),
                                            ('policy_lr = "fast"', "policy_lr"),
                                            ("update_epochs = 2.5", "update_epochs"),
                                            ("norm_adv = 1", "norm_adv")])
def test_a_bad_ppo_table_is_refused_when_the_spec_is_read(tmp_path, table, message):
    from learn.experiments.sweep_spec import load_spec

    (tmp_path / "bad.toml").write_text(PAPER_SPEC + f'name = "p"\ntasks = ["box"]\n[ppo]\n{table}\n')
    with pytest.raises(SweepError, match=message):
        load_spec(tmp_path / "bad.toml")


def test_grid_progress_counts_the_steps_left_and_prices_them_at_the_done_runs_pace():
    from learn.experiments.sweep_progress import CellState, GridProgress
    from learn.runs.names import Cell

    def cell(seed):
        return Cell("box", "panda", "handle", "ours", seed, 1.0, 1000)

    progress = GridProgress((CellState(cell(0), "done", 1000, 20.0), CellState(cell(1), "done", 1000, 40.0),
                             CellState(cell(2), "done", 1000, 30.0), CellState(cell(3), "started", 400, None),
                             CellState(cell(4), "to do", 0, None)))
    assert progress.steps_left == 600 + 1000 and progress.seconds_per_step == 0.03
    assert progress.summary() == ("5 runs: 3 done, 1 started, 1 to do; 0.00M environment steps left; about 0.0 h "
                                  "of training at 30.0 s per 1k steps (the median of its done runs, at the load "
                                  "they ran under)")
    assert "h of training" not in GridProgress((CellState(cell(0), "to do", 0, None),)).summary()


UP_SPEC = SPEC.replace('methods = ["ours", "random"]', 'methods = ["control-up", "up-cmaes"]').replace(
    "steps = 160", "steps = 240")


def test_a_control_up_run_kept_without_its_policy_is_trained_again_for_its_up_cmaes_run(tmp_path):
    """results/ from before Control UP policies were kept (or a machine lost with its ignored files):
    the up-cmaes cell rebuilds the policy, deterministically, and leaves the kept run's files alone."""
    (tmp_path / "up.toml").write_text(UP_SPEC)
    done = sweep("up.toml", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    runs_dir = tmp_path / "results" / "tiny" / "runs"
    up, = runs_dir.glob("*-control-up-*")
    cmaes, = runs_dir.glob("*-up-cmaes-*")
    policy = (up / "policy.pt").read_bytes()
    cmaes_curve = deterministic_metrics(cmaes)
    spec, out = load_spec(tmp_path / "up.toml"), tmp_path / "results" / "tiny"

    def up_cmaes_state():
        return {c.cell.method: c for c in grid_progress(spec, out).cells}["up-cmaes"]

    # An up-cmaes run stopped at a checkpoint 100 steps into its budget has its own steps less those
    # left, not its budget less the checkpoint's step count (which starts at its UP run's steps).
    (cmaes / "policy.pt").rename(tmp_path / "up-cmaes-policy.pt")
    (_, last), = runs.list_checkpoints(cmaes)
    early = runs.checkpoint_path(cmaes, runs.last_logged_steps(up) + 100)
    last.rename(early)  # grid_progress reads a checkpoint's steps from its name
    stopped = up_cmaes_state()
    assert (stopped.state, stopped.resumable_steps, stopped.steps_left) == ("started", 100, 240 - 100)
    early.rename(last)
    (tmp_path / "up-cmaes-policy.pt").rename(cmaes / "policy.pt")
    for _, checkpoint in runs.list_checkpoints(up):
        checkpoint.unlink()
    (up / "policy.pt").unlink()
    kept = {f.name: f.read_bytes() for f in up.iterdir() if f.is_file()}  # tb/: TensorBoard's, not compared
    for f in cmaes.iterdir():
        shutil.rmtree(f) if f.is_dir() else f.unlink()
    assert up_cmaes_state().rebuild_steps == 240 and up_cmaes_state().steps_left == 240 + 240

    done = sweep("up.toml", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "its policy is not kept; training it again" in done.stdout
    assert (up / "policy.pt").read_bytes() == policy
    assert {f.name: f.read_bytes() for f in up.iterdir() if f.is_file() and f.name != "policy.pt"} == kept
    assert deterministic_metrics(cmaes) == cmaes_curve
    assert not (runs_dir / ".rebuilt" / up.name).exists()

    # A kept curve the retraining does not reproduce: the policy is not taken, the sweep says why.
    (up / "policy.pt").unlink()
    for f in cmaes.iterdir():
        shutil.rmtree(f) if f.is_dir() else f.unlink()
    rows = (up / "metrics.csv").read_text().splitlines()
    header, first = rows[0].split(","), rows[1].split(",")
    first[header.index("charts/episode_return")] = "12345.0"
    (up / "metrics.csv").write_text("\n".join([rows[0], ",".join(first), *rows[2:]]) + "\n")
    done = sweep("up.toml", cwd=tmp_path)
    assert done.returncode != 0 and "Traceback" not in done.stderr
    assert "did not reproduce its curve (iteration 1, charts/episode_return)" in done.stderr + done.stdout
    assert not (up / "policy.pt").exists()
    rebuilt = runs_dir / ".rebuilt" / up.name
    assert len(read_metrics(rebuilt)) < len(rows) - 1, "the retraining goes on past the checkpoint where it parted"
