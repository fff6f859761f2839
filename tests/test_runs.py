"""Run folders (config, design.json, checkpoints), evaluation, and the train/eval command lines."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from _ppo_support import tiny_config, tiny_run  # noqa: F401 (fixture)

from learn.common.seeds import STREAM_EVAL, derive_seed
from learn.design.design_file import design_from_json, design_to_json, load_design
from learn.design.geometry import build_mesh
from learn.design.mesh_file import MeshFileError
from learn.design.spaces import get_design_space, params_from_json
from learn.objects.catalogue import load_object
from learn.runs import folder as runs
from learn.runs.metrics import compare_metrics, read_metrics
from learn.sim.adapted_urdf import SOLID, PrintedMass
from learn.sim.envs import AdaptationEnv
from learn.training.agent import Agent
from learn.training.evaluate import evaluate
from learn.training.rollouts import EpisodeJob, run_episode

REPO = Path(__file__).resolve().parent.parent
OLD_FORMAT = "robot-adaptations/run@1"  # written across the settings that the migrations fill in


def cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "learn.cli.train", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=300)


def test_run_folder_holds_every_artefact(tiny_run):  # noqa: F811
    run_dir, cfg = tiny_run
    assert runs.load_config(run_dir) == cfg
    rows = read_metrics(run_dir)
    saved = runs.list_checkpoints(run_dir)
    assert saved[-1][0] == int(rows[-1]["env_steps"])
    assert saved[-1][1].name == f"ckpt_{saved[-1][0]:09d}.pt"
    wanted = {"env_steps", "charts/episode_return", "charts/success_rate", "design/action", "design/r_major_m",
              "design/r_minor_m"}
    assert wanted <= set(rows[0]) and not [k for k in rows[0] if k.startswith("design/params")]
    assert all(float(r["design/r_minor_m"]) > 0 for r in rows)  # numbers, not JSON
    assert not [p for p in run_dir.iterdir() if ".tmp" in p.name]


def test_design_json_validates_and_round_trips(tiny_run):  # noqa: F811
    run_dir, cfg = tiny_run
    design = load_design(run_dir)
    data = json.loads((run_dir / "design.json").read_text())
    spec = load_object("box")
    assert data["attach_link"] == spec.attach_link
    assert data["attach_frame"]["xyz_m"] == list(spec.attach_xyz_m)
    last = read_metrics(run_dir)[-1]
    assert {k: float(last[f"design/{k}"]) for k in ("r_major_m", "r_minor_m")} == {
        k: v for k, v in data["params"].items() if k != "space"}
    assert get_design_space("handle").decode(data["action"]).params == params_from_json(data["params"])
    again = design_to_json(design.task, design.hand, design.params, design.action)
    assert again == data and design_from_json(again) == design


def test_config_loading_rejects_unknown_keys(tiny_run, tmp_path):  # noqa: F811
    run_dir, _ = tiny_run
    data = json.loads((run_dir / "config.json").read_text())
    data["ppo"]["learning_rate"] = 1.0
    (tmp_path / "config.json").write_text(json.dumps(data))
    with pytest.raises(runs.RunError, match="learning_rate"):
        runs.load_config(tmp_path)


def test_runs_written_before_printed_mass_keep_their_solid_part(tiny_run, tmp_path):  # noqa: F811
    run_dir, cfg = tiny_run
    assert cfg.env.mass == PrintedMass() and runs.load_config(run_dir) == cfg
    data = {**json.loads((run_dir / "config.json").read_text()), "format": OLD_FORMAT}
    del data["env"]["mass"]
    (tmp_path / "config.json").write_text(json.dumps(data))
    assert runs.load_config(tmp_path).env.mass == SOLID


def test_runs_written_before_the_demonstration_settings_load_with_their_defaults(tiny_run, tmp_path):  # noqa: F811
    run_dir, cfg = tiny_run
    data = {**json.loads((run_dir / "config.json").read_text()), "format": OLD_FORMAT}
    del data["demo"]  # before demonstration starts: none
    (tmp_path / "config.json").write_text(json.dumps(data))
    assert runs.load_config(tmp_path) == cfg
    data["demo"] = {"episodes": 48, "noise": 0.6, "epochs": 400}  # before control_std: the preset's std
    (tmp_path / "config.json").write_text(json.dumps(data))
    assert runs.load_config(tmp_path).demo.control_std == 0.0


def test_mesh_runs_written_before_the_mount_check_train_without_it(tiny_run, tmp_path):  # noqa: F811
    run_dir, cfg = tiny_run
    assert cfg.env.refuse_unmountable and runs.load_config(run_dir) == cfg
    data = {**json.loads((run_dir / "config.json").read_text()), "format": OLD_FORMAT}
    del data["env"]["refuse_unmountable"]
    (tmp_path / "config.json").write_text(json.dumps(data))
    assert runs.load_config(tmp_path) == cfg  # a handle run: the check never refuses one, same config
    data["env"]["design_space"] = "mesh"
    (tmp_path / "config.json").write_text(json.dumps(data))
    assert not runs.load_config(tmp_path).env.refuse_unmountable
    assert runs.load_config(Path(__file__).parent / "data" / "runs" / "drawer_primitive").env.refuse_unmountable


def test_runs_from_before_the_mesh_start_keep_their_old_start(tiny_run, tmp_path):  # noqa: F811
    run_dir, cfg = tiny_run
    assert not cfg.ppo.design_init_centre and runs.load_config(run_dir) == cfg
    data = {**json.loads((run_dir / "config.json").read_text()), "format": OLD_FORMAT}
    del data["ppo"]["design_init_centre"]
    (tmp_path / "config.json").write_text(json.dumps(data))
    assert runs.load_config(tmp_path) == cfg  # a simple space starts where it always did
    data["env"]["design_space"] = "mesh"
    (tmp_path / "config.json").write_text(json.dumps(data))
    assert runs.load_config(tmp_path).ppo.design_init_centre


def _tiny_run_of(tmp_path, design_space: str):
    """A tiny in-process run of `design_space`: its design.json and its last metrics row."""
    from learn.training.ppo import train

    train(tiny_config(design=design_space, steps=80), tmp_path / "run", processes=False)
    return load_design(tmp_path / "run"), read_metrics(tmp_path / "run")[-1]


def test_a_mesh_axes_run_writes_its_design_and_a_column_per_scale(tmp_path):
    design, row = _tiny_run_of(tmp_path, "mesh_axes")
    assert design.design_space == "mesh_axes" and len(design.action) == 39
    assert [float(row[f"design/scale_xyz_m_{axis}"]) for axis in "xyz"] == pytest.approx(design.params.scale_xyz_m)
    assert float(row["design/deltas_11_z"]) == pytest.approx(design.params.deltas[11][2])


def test_a_chain_run_writes_its_design_and_a_column_per_sphere_and_axis(tmp_path):
    design, row = _tiny_run_of(tmp_path, "chain")
    assert design.design_space == "chain" and len(design.action) == 14
    columns = [[float(row[f"design/spheres_xzr_m_{i:02d}_{axis}"]) for axis in "xzr"] for i in range(5)]
    assert columns == pytest.approx(np.asarray(design.params.spheres_xzr_m))


def test_eval_writes_the_deterministic_result(tiny_run):  # noqa: F811
    run_dir, cfg = tiny_run
    a = evaluate(run_dir, episodes=2, processes=False)
    b = json.loads((run_dir / "eval.json").read_text())
    assert a == b and a["adaptation"] == "learned" and a["episodes"] == 2
    assert len(a["episode_successes"]) == len(a["episode_returns"]) == 2
    assert a["success_rate"] == np.mean(a["episode_successes"])
    assert a["mean_return"] == pytest.approx(np.mean(a["episode_returns"]), rel=1e-12)
    again = evaluate(run_dir, episodes=2, processes=False)
    assert {k: v for k, v in again.items() if k != "wall_s"} == {k: v for k, v in a.items() if k != "wall_s"}
    # Episode 0 by hand: the final policy, deterministic, on the learned design, from the evaluation seed.
    env = AdaptationEnv(cfg.env)
    agent = Agent(cfg, env.obs_dim)
    runs.load_policy(run_dir, agent)
    job = EpisodeJob(np.asarray(load_design(run_dir).action), derive_seed(cfg.seed, STREAM_EVAL, 0), 0, True)
    record = run_episode(env, agent.control, job)
    env.close()
    assert float(record.rewards.sum()) == a["episode_returns"][0]
    assert record.success == a["episode_successes"][0]


def test_eval_accepts_an_external_adaptation_mesh(tiny_run, tmp_path):  # noqa: F811
    run_dir, _ = tiny_run
    params = params_from_json(json.loads((run_dir / "design.json").read_text())["params"])
    mesh = build_mesh(params, "face")
    mesh.export(tmp_path / "part_m.stl")
    result = evaluate(run_dir, episodes=2, mesh=tmp_path / "part_m.stl", processes=False)
    assert result["adaptation"]["mesh"].endswith("part_m.stl")
    assert (run_dir / "eval_mesh_part_m.json").is_file()
    mm = mesh.copy()
    mm.apply_scale(1000.0)
    mm.export(tmp_path / "part_mm.stl")
    with pytest.raises(MeshFileError, match="millimetres"):
        evaluate(run_dir, episodes=1, mesh=tmp_path / "part_mm.stl", processes=False)


def test_cli_refuses_bad_input_and_overwrites_nothing(tiny_run, tmp_path):  # noqa: F811
    run_dir, _ = tiny_run
    bad = (("--method", "evolution"), ("--task", "door"), ("--hand", "shadow"), ("--design", "knob"))
    for option, value in bad:
        result = cli("train", option, value, "--out", str(tmp_path / "x"), cwd=tmp_path)
        assert result.returncode == 2 and "Invalid value" in result.stderr, result.stderr
        assert not (tmp_path / "x").exists()
    empty = tmp_path / "empty"
    empty.mkdir()
    result = cli("train", "--resume", str(empty), cwd=tmp_path)
    assert result.returncode == 1 and "config.json is missing" in result.stderr
    slippery = tmp_path / "slippery"
    slippery.mkdir()
    data = json.loads((run_dir / "config.json").read_text())
    data["env"]["friction"] = 9.0  # outside EnvConfig's range: a typed ConfigError, not a traceback
    (slippery / "config.json").write_text(json.dumps(data))
    result = cli("train", "--resume", str(slippery), cwd=tmp_path)
    assert result.returncode == 1 and "friction must be in [0, 5]" in result.stderr, result.stderr
    assert "Traceback" not in result.stderr
    before = {p.name: p.read_bytes() for p in run_dir.iterdir() if p.is_file()}
    result = cli("train", "--task", "drawer", "--design", "primitive", "--out", str(run_dir), cwd=tmp_path)
    assert result.returncode == 1 and "different run" in result.stderr and "Traceback" not in result.stderr
    assert {p.name: p.read_bytes() for p in run_dir.iterdir() if p.is_file()} == before
    result = cli("train", "--design", "none", "--demo-episodes", "4", "--out", str(tmp_path / "x"), cwd=tmp_path)
    assert result.returncode == 1 and "demonstration-seeded start needs an adaptation" in result.stderr
    assert "Traceback" not in result.stderr and not (tmp_path / "x").exists()


def test_resume_needs_a_checkpoint(tmp_path):
    cfg = tiny_config()
    runs.prepare_run_dir(tmp_path / "fresh", cfg, resume=False)
    with pytest.raises(runs.RunError, match="no checkpoint"):
        runs.prepare_run_dir(tmp_path / "fresh", cfg, resume=True)
    runs.prepare_run_dir(tmp_path / "fresh", cfg, resume=False)  # killed before a checkpoint: restart
    with pytest.raises(runs.RunError, match="different run"):
        runs.prepare_run_dir(tmp_path / "fresh", tiny_config(seed=3), resume=False)


def test_cli_trains_resumes_and_evaluates(tmp_path):
    out = tmp_path / "runs" / "drawer"
    result = cli("train", "--task", "drawer", "--design", "primitive", "--steps", "40", "--num-envs", "1",
                 "--out", str(out), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert (out / "policy.pt").is_file() and (out / "design.json").is_file()
    result = cli("train", "--resume", str(out), cwd=tmp_path)  # finished: nothing more to do
    assert result.returncode == 0, result.stderr
    result = cli("eval", "--run", str(out), "--episodes", "2", "--num-envs", "1", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    printed = json.loads(result.stdout.strip().splitlines()[-1])
    assert set(printed) == {"run", "episodes", "success_rate", "mean_return"}
    assert np.isfinite(json.loads((out / "eval.json").read_text())["mean_return"])


def test_like_trains_a_run_again_from_its_config_and_says_it_is_the_same(tmp_path):
    """results/ keeps no policies: `--like` brings a committed run's policy back, and checks the curve."""
    first = tmp_path / "first"
    result = cli("train", "--task", "drawer", "--design", "primitive", "--steps", "40", "--num-envs", "1",
                 "--out", str(first), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    again = tmp_path / "again"
    result = cli("train", "--like", str(first), "--out", str(again), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert runs.load_config(again) == runs.load_config(first) and (again / "policy.pt").is_file()
    assert "the same training curve as" in result.stdout and "bit for bit" in result.stdout
    rows = (first / "metrics.csv").read_text().splitlines()
    header = rows[0].split(",")
    cells = rows[1].split(",")
    cells[header.index("charts/episode_return")] += "1"  # one value off in the first iteration
    (first / "metrics.csv").write_text("\n".join([rows[0], ",".join(cells), *rows[2:]]) + "\n")
    match = compare_metrics(again, first)
    assert not match.identical and (match.first_difference, match.column) == (0, "charts/episode_return")
    result = cli("train", "--like", str(first), "--out", str(again), "--seed", "1", cwd=tmp_path)
    assert result.returncode == 2 and "no other options" in result.stderr


def test_a_finished_run_kept_without_checkpoints_is_not_trained_over(tmp_path):
    """results/ keeps a run's config, metrics and evaluation but not its checkpoints: training into that
    folder again must not overwrite it; a run killed before its first checkpoint may start again."""
    cfg = tiny_config(task="box", design="handle", steps=200)
    runs.prepare_run_dir(tmp_path, cfg, resume=False)
    (tmp_path / "metrics.csv").write_text("iteration,env_steps\n1,120\n")
    runs.prepare_run_dir(tmp_path, cfg, resume=False)  # killed early: starting again loses nothing
    (tmp_path / "metrics.csv").write_text("iteration,env_steps\n1,120\n2,240\n")
    with pytest.raises(runs.RunError, match="finished"):
        runs.prepare_run_dir(tmp_path, cfg, resume=False)


def test_an_up_cmaes_run_killed_before_its_first_checkpoint_is_not_taken_as_finished(tmp_path):
    """Up-cmaes counts its steps on from its Control UP run's, so its first rows already pass its own
    budget: the run has finished only at the UP run's steps plus that budget."""
    from learn.runs.config import CmaesConfig

    up = tmp_path / "up"
    up.mkdir()
    (up / "metrics.csv").write_text("iteration,env_steps\n1,1000\n")
    cfg = tiny_config(task="box", design="handle", steps=200, method="up-cmaes",
                      cmaes=CmaesConfig(up_run=str(up)))
    run = tmp_path / "run"
    runs.prepare_run_dir(run, cfg, resume=False)
    (run / "metrics.csv").write_text("iteration,env_steps\n1,1060\n2,1120\n")
    runs.prepare_run_dir(run, cfg, resume=False)  # killed early: starting again loses nothing
    assert runs.start_steps(cfg) == 1000 and runs.end_steps(cfg) == 1200
    assert runs.start_steps(tiny_config(task="box", design="handle", steps=200)) == 0
    (run / "metrics.csv").write_text("iteration,env_steps\n1,1060\n2,1120\n3,1210\n")
    with pytest.raises(runs.RunError, match="finished"):
        runs.prepare_run_dir(run, cfg, resume=False)
