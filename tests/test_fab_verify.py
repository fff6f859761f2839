"""`fab verify`: parity reads the exported files, every error condition changes the simulation, the
trajectory keeps every limit, and bad input gets a clear error with nothing written.

The trained run is `tests/data/runs/drawer_primitive` (the main job's 40k-step drawer knob: config,
design and final policy only), so these tests need no training.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from fab import trajectory
from fab.bodies import HandleMM, MeshMM, PrimitiveMM
from fab.cad import offset_body
from fab.export import export_run
from fab.handoff import resolve_run, verify_export
from fab.verify import (
    Condition,
    VerifyError,
    VerifyOptions,
    error_conditions,
    exported_adaptation,
    load_run,
    make_env,
    read_report,
)
from learn.sim import bullet_records as bullet

REPO = Path(__file__).resolve().parent.parent
RUN = REPO / "tests" / "data" / "runs" / "drawer_primitive"
# The fixture's 40k-step policy: its timed trajectories replay open loop in 15 of 20 verification seeds
# (0.75 of closed loop; 2 of its first 3), under the default 0.8 (test_the_verdict_fails_an_open_loop_
# replay_below_its_fraction); the other tests judge them against 0.5.
QUICK = VerifyOptions(episodes=3, workers=2, trajectory_fraction=0.5)


def fab(*args, cwd):
    return subprocess.run([sys.executable, "-m", "fab.cli", *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, timeout=900)


@pytest.fixture(scope="module")
def run_copy(tmp_path_factory) -> Path:
    run = tmp_path_factory.mktemp("runs") / "drawer_primitive"
    shutil.copytree(RUN, run)
    return run


@pytest.fixture(scope="module")
def export(run_copy, tmp_path_factory) -> Path:
    """The drawer knob exported without verification (the tests verify it themselves)."""
    return export_run(run_copy, tmp_path_factory.mktemp("printouts")).out_dir


@pytest.fixture(scope="module")
def verified(export, run_copy, tmp_path_factory):
    folder = tmp_path_factory.mktemp("verified") / "drawer_primitive"
    shutil.copytree(export, folder)
    return verify_export(folder, run_copy, QUICK)


def _copy(folder: Path, tmp_path: Path) -> Path:
    target = tmp_path / folder.name
    shutil.copytree(folder, target)
    return target


def test_verify_writes_parity_trajectory_and_pictures(verified):
    report = json.loads((verified.folder / "report.json").read_text())
    parity = report["parity"]
    assert parity["ideal_success"] > 0 and parity["verdict"] == "pass" and parity["ratio"] >= 0.9
    names = {(c["name"], c["loop"]) for c in parity["conditions"]}
    expected = {"exported", "body -0.2 mm", "body +0.2 mm", "friction x0.7", "friction x1.3", "mount x -2 mm",
                "mount x +2 mm", "mount y -2 mm", "mount y +2 mm", "mount turn -3 deg", "mount turn +3 deg"}
    assert names == {("ideal", "closed")} | {(n, loop) for n in expected for loop in ("closed", "open")}
    assert all(len(c["successes"]) == QUICK.episodes for c in parity["conditions"])
    assert len(set(parity["seeds"])) == QUICK.episodes
    for name in ("parity.png", "rollout.gif", "trajectory_panda.csv", "trajectory_panda.json",
                 "trajectory_panda_ros2.yaml", "run_on_franka.py"):
        assert (verified.folder / name).stat().st_size > 1000, name
    section = report["trajectory"]
    assert section["passed"] and section["open_loop_replay_success"]
    assert section["open_loop"]["verdict"] == "pass" and report["verdict"]["result"] == "pass"
    assert section["open_loop"]["success"] == pytest.approx(2 / 3)  # seeds 2 and 3 of 3 (see QUICK)
    assert {c["name"] for c in section["checks"]} >= {f"joint{j}_{k}" for j in range(1, 8)
                                                      for k in ("position", "velocity", "acceleration", "jerk")}


def test_trajectory_file_stays_within_every_limit(verified):
    data = np.loadtxt(verified.folder / "trajectory_panda.csv", delimiter=",", skiprows=1)
    meta = json.loads((verified.folder / "trajectory_panda.json").read_text())
    dt = 1.0 / meta["rate_hz"]
    t, q = data[:, 0], data[:, 1:8]
    assert np.allclose(np.diff(t)[:-1], dt, atol=1e-6)
    limits = meta["limits"]
    assert np.all(q >= np.asarray(limits["q_min_rad"]) - 1e-9) and np.all(q <= np.asarray(limits["q_max_rad"]) + 1e-9)
    # Finite differences of the file itself (the CSV rounds to 1e-6 rad, so allow for that noise).
    qd = np.diff(q[:-1], axis=0) / dt
    assert np.all(np.abs(qd).max(axis=0) <= np.asarray(limits["velocity_rad_s"]) + 0.01)
    qdd = np.diff(qd, axis=0) / dt
    assert np.all(np.abs(qdd).max(axis=0) <= np.asarray(limits["acceleration_rad_s2"]) + 5.0)


def test_the_ros2_file_replayed_open_loop_succeeds_as_the_csv_does(verified, run_copy):
    """Both files, read back as a user gets them, followed open loop in simulation on the exported part
    from the seed they were made for (the CSV at its 1 kHz samples, the YAML as its controller
    interpolates it, with the gripper commands of trajectory_panda.json)."""
    from fab import ros2_trajectory as ros2
    from fab.robot_trajectory import replay_in_sim

    folder = verified.folder
    report = json.loads((folder / "report.json").read_text())
    meta = json.loads((folder / "trajectory_panda.json").read_text())
    run = load_run(run_copy, report)
    data = np.loadtxt(folder / "trajectory_panda.csv", delimiter=",", skiprows=1)
    csv_plan = trajectory.JointTrajectory(data[:, 0], data[:, 1:8], data[:, 1:8] * 0, data[:, 1:8] * 0,
                                          data[1:, 1:8] * 0, data[:, 8], data[:, 9] > 0.5, 1.0, np.ones(1))
    message = ros2.read_message(folder / "trajectory_panda_ros2.yaml")
    checks = ros2.check_message(message, trajectory.JointLimits())
    assert all(c.passed for c in checks if c.severity == "error")
    yaml_plan = ros2.as_joint_trajectory(message, meta["gripper_events"])
    assert np.array_equal(yaml_plan.gripper_closed, np.interp(yaml_plan.t_s, csv_plan.t_s, data[:, 9]) > 0.5)
    seed = meta["source"]["seed"]
    csv_success, pose = replay_in_sim(folder, run, seed, csv_plan)
    yaml_success, _ = replay_in_sim(folder, run, seed, yaml_plan)
    assert csv_success and yaml_success
    assert pose[:3, 3] == pytest.approx(report["robot"]["object_pose_in_robot_base"]["xyz_m"], abs=1e-6)


def test_report_says_where_the_robot_stands_and_starts(verified):
    report = json.loads((verified.folder / "report.json").read_text())
    robot = report["robot"]
    placed = np.asarray(robot["object_pose_in_robot_base"]["xyz_m"])
    nominal = np.asarray(robot["layout"]["object_xyz_m"])
    noise = robot["layout"]["placement_noise_xy_m"]
    assert np.all(np.abs(placed[:2] - nominal[:2]) <= noise + 1e-9) and placed[2] == pytest.approx(nominal[2])
    assert robot["robot_base_in_object_frame"]["xyz_m"] == pytest.approx(list(-placed), abs=1e-6)  # unrotated
    first = np.loadtxt(verified.folder / "trajectory_panda.csv", delimiter=",", skiprows=1, max_rows=1)
    assert robot["start_joints_rad"] == pytest.approx(list(first[1:8]), abs=1e-6)
    versions = robot["versions"]
    assert all(versions[name] for name in ("pybullet", "numpy", "torch", "robot-adaptations"))


def test_the_verdict_fails_an_open_loop_replay_below_its_fraction(verified, run_copy, tmp_path):
    """At the default fraction the fixture's trajectories (2 of 3 replayed) fail: exit 1, one line that
    says why; the files stay, with the verdict, as for a parity failure."""
    folder = _copy(verified.folder, tmp_path)
    done = fab("verify", folder, "--run", run_copy, "--episodes", 3, cwd=tmp_path)
    assert done.returncode == 1, done.stdout + done.stderr
    said = [line for line in done.stderr.splitlines() if line.strip() and not line.startswith("verify:")]
    assert len(said) == 1 and "Traceback" not in done.stderr, said  # one line beside the progress bar
    assert "open-loop replay fails" in done.stderr and "0.67 < 0.8 x closed-loop success 1.00" in done.stderr
    report = json.loads((folder / "report.json").read_text())
    assert report["parity"]["verdict"] == "pass" and report["verdict"]["result"] == "fail"
    assert report["trajectory"]["open_loop"]["verdict"] == "fail"


def test_open_loop_verdict_compares_with_the_closed_loop_success():
    from types import SimpleNamespace

    from fab.robot_trajectory import SeedReplay, open_loop_verdict

    def replays(n_success, n):
        return [SeedReplay(i, None, (), i < n_success, None, 10) for i in range(n)]

    parity = SimpleNamespace(exported=1.0, seeds=tuple(range(20)))
    assert open_loop_verdict("panda", parity, replays(16, 20), 0.8).passed  # 0.8 >= 0.8 x 1.0
    failed = open_loop_verdict("panda", parity, replays(15, 20), 0.8)
    assert failed.passed is False and "0.75 < 0.8 x closed-loop success 1.00" in failed.reason
    half = SimpleNamespace(exported=0.5, seeds=tuple(range(20)))
    assert open_loop_verdict("panda", half, replays(8, 10), 0.8).passed  # 0.4 >= 0.8 x 0.5
    barrett = open_loop_verdict("barrett", parity, [], 0.8)
    assert barrett.passed is None and "Barrett" in barrett.reason and barrett.to_json()["verdict"] == "not applicable"
    assert open_loop_verdict("panda", SimpleNamespace(exported=0.0, seeds=(1,)), [], 0.8).passed is None


def test_a_too_fast_trajectory_is_slowed_until_it_fits():
    waypoints = np.zeros((6, 7))
    waypoints[:, 1] = np.linspace(0.0, 1.5, 6)  # 0.3 rad per 0.125 s step: 2.4 rad/s, over 2.175
    plan, checks = trajectory.plan(waypoints, np.full(6, 0.08), np.zeros(5, bool), 0.125)
    # Ruckig stretches each segment it cannot fit in 0.125 s; the plan is slower than the rollout.
    assert plan.duration_s > 5 * 0.125 * 1.5 and all(c.passed for c in checks if c.severity == "error")
    assert np.abs(plan.qd_rad_s).max(axis=0)[1] <= trajectory.FRANKA_VELOCITY_RAD_S[1] + 1e-6
    too_fast = trajectory.JointTrajectory(plan.t_s, plan.q_rad, plan.qd_rad_s * 10, plan.qdd_rad_s2,
                                          plan.jerk_rad_s3, plan.gripper_width_m, plan.gripper_closed, 1.0,
                                          plan.segment_s)
    failed = [c.name for c in trajectory.check_limits(too_fast, trajectory.JointLimits()) if not c.passed]
    assert "joint2_velocity" in failed


def test_tampered_export_drops_success_and_fails(verified, run_copy, tmp_path):
    """Verification loads the exported URDF: a knob glued 25 cm to the side, off the drawer front,
    is not where the policy reaches (a 5 cm move still leaves this 5 cm wide knob in its grasp). An
    edited URDF is refused by its hash; one whose hash is recorded too is simulated as it is."""
    folder = _copy(verified.folder, tmp_path)
    urdf = folder / "sim" / "object_adapted.urdf"
    tree = ET.parse(urdf)
    joint = next(j for j in tree.getroot().iter("joint") if j.get("name") == "adaptation_mount")
    origin = joint.find("origin")
    xyz = np.asarray(origin.get("xyz").split(), float) + np.array([0.0, 0.25, 0.0])
    origin.set("xyz", " ".join(map(str, xyz)))
    tree.write(urdf)
    done = fab("verify", folder, "--run", run_copy, "--episodes", 3, cwd=tmp_path)
    assert done.returncode == 1 and "changed after export" in done.stderr  # its sha256 gives it away
    report = json.loads((folder / "report.json").read_text())  # as if the export had written this URDF:
    report["files_sha256"]["sim/object_adapted.urdf"] = hashlib.sha256(urdf.read_bytes()).hexdigest()
    (folder / "report.json").write_text(json.dumps(report))
    done = fab("verify", folder, "--run", run_copy, "--episodes", 3, cwd=tmp_path)
    assert done.returncode == 1, done.stdout + done.stderr
    assert "parity fails" in done.stderr and "exported" in done.stderr
    report = json.loads((folder / "report.json").read_text())
    assert report["parity"]["verdict"] == "fail"
    assert report["parity"]["exported_success"] < report["parity"]["ideal_success"]


def test_error_conditions_change_the_simulation(export, run_copy, tmp_path):
    report = read_report(export)
    run = load_run(run_copy, report)
    exported = exported_adaptation(export)
    conditions = {c.name: c for c in error_conditions(report, run, exported, tmp_path, VerifyOptions())}
    nominal = _adaptation_state(run, Condition("exported", "closed", exported))
    # Friction: read back from PyBullet.
    assert _adaptation_state(run, conditions["friction x0.7"])["friction"] == pytest.approx(0.7 * nominal["friction"])
    # Body offset: the printed cuboid's collision box is 0.4 mm wider (0.2 mm a side) and 0.2 mm longer.
    grown, shrunk = (_adaptation_state(run, conditions[f"body {s}0.2 mm"])["extent"] for s in "+-")
    assert np.allclose(np.sort(grown - shrunk)[-2:], 0.0008, atol=2e-5)
    # Mount shift: the part's frame moves 2 mm in the face plane.
    shift = _adaptation_state(run, conditions["mount x +2 mm"])["position"] - nominal["position"]
    assert np.linalg.norm(shift) == pytest.approx(0.002, abs=2e-4)
    turned = _adaptation_state(run, conditions["mount turn +3 deg"])["orientation"]
    angle = 2 * np.degrees(np.arccos(min(1.0, abs(float(np.dot(turned, nominal["orientation"]))))))
    assert angle == pytest.approx(3.0, abs=0.2)


def _adaptation_state(run, condition) -> dict:
    env = make_env(run.config.env, condition)
    try:
        env.reset(seed=0)
        env.step({"design": run.design_action})
        p, body, link = env.sim.p, env.object_body, env.adaptation_index
        state = bullet.link_state(p, body, link)
        lo, hi = p.getAABB(body, link)
        return {"friction": bullet.dynamics_info(p, body, link).lateral_friction,
                "position": np.asarray(state.frame_position), "orientation": np.asarray(state.frame_orientation),
                "extent": np.sort(np.asarray(hi) - np.asarray(lo))}
    finally:
        env.close()


@pytest.mark.parametrize("body, offset, expected", [
    (PrimitiveMM("cuboid", 20.0, 50.0), 0.2, PrimitiveMM("cuboid", 20.4, 50.2)),
    (HandleMM(60.0, 8.0), -0.2, HandleMM(60.0, 7.8)),
])
def test_offset_body_moves_every_free_surface(body, offset, expected):
    got = offset_body(body, "face", offset)
    assert got == pytest.approx(expected) if not isinstance(got, PrimitiveMM) else (
        got.shape == expected.shape and got.width_mm == pytest.approx(expected.width_mm)
        and got.length_mm == pytest.approx(expected.length_mm))


def test_offset_mesh_hull_grows_by_the_offset():
    cube = np.array([[x, y, z] for x in (0, 10) for y in (-5, 5) for z in (0, 10)], float)
    grown = offset_body(MeshMM(cube), "face", 0.2)
    assert np.allclose(np.ptp(grown.points_mm, axis=0), [10.4, 10.4, 10.4]) and grown.points_mm[:, 2].min() == 0


def test_bad_inputs_get_a_clear_error_and_write_nothing(export, run_copy, tmp_path):
    folder = _copy(export, tmp_path)
    before = sorted(p.relative_to(folder) for p in folder.rglob("*"))
    report_text = (folder / "report.json").read_text()

    no_report = tmp_path / "no_report"
    no_report.mkdir()
    done = fab("verify", no_report, "--run", run_copy, cwd=tmp_path)
    assert done.returncode == 1 and "report.json" in done.stderr and "Traceback" not in done.stderr

    other = tmp_path / "runs" / "box_handle"
    shutil.copytree(run_copy, other)
    config = json.loads((other / "config.json").read_text())
    config["env"]["task"] = "box"
    (other / "config.json").write_text(json.dumps(config))
    done = fab("verify", folder, "--run", other, cwd=tmp_path)
    assert done.returncode == 1 and "box" in done.stderr and "Traceback" not in done.stderr

    no_policy = tmp_path / "runs" / "no_policy"
    shutil.copytree(run_copy, no_policy)
    (no_policy / "policy.pt").unlink()
    done = fab("verify", folder, "--run", no_policy, cwd=tmp_path)
    assert done.returncode == 1 and "policy" in done.stderr and "Traceback" not in done.stderr

    urdf = folder / "sim" / "object_adapted.urdf"
    original = urdf.read_text()
    urdf.write_text(original.replace("<robot", "<robot><broken", 1))
    done = fab("verify", folder, "--run", run_copy, cwd=tmp_path)
    assert done.returncode == 1 and "changed after export" in done.stderr and "Traceback" not in done.stderr

    assert sorted(p.relative_to(folder) for p in folder.rglob("*")) == before
    assert (folder / "report.json").read_text() == report_text


def test_export_verifies_by_default_and_refuses_a_run_without_policy(run_copy, tmp_path):
    done = fab("export", "--run", run_copy, "--out", tmp_path / "printouts", "--episodes", 2,
               "--trajectory-fraction", QUICK.trajectory_fraction, cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "parity ratio" in done.stdout and "trajectory:" in done.stdout
    report = json.loads((tmp_path / "printouts" / "drawer_primitive" / "report.json").read_text())
    assert report["parity"]["verdict"] == "pass" and report["trajectory"]["passed"]
    assert all(report["files_sha256"].get(n) for n in ("parity.png", "rollout.gif", "trajectory_panda.csv"))

    bare = tmp_path / "runs" / "design_only"
    bare.mkdir(parents=True)
    shutil.copy(run_copy / "design.json", bare / "design.json")
    done = fab("export", "--run", bare, "--out", tmp_path / "other", cwd=tmp_path)
    assert done.returncode == 1 and "config.json" in done.stderr and "nothing was written" in done.stderr
    assert not (tmp_path / "other" / "design_only").exists()
    assert not [p for p in (tmp_path / "other").iterdir()] if (tmp_path / "other").exists() else True


def test_an_export_and_its_run_moved_together_still_find_each_other(run_copy, tmp_path):
    """report.json records the run relative to the export folder: a copied project (a clone) verifies
    without --run, and no path of the machine that exported it is in the report."""
    project = tmp_path / "project"
    shutil.copytree(run_copy, project / "runs" / "knob")
    folder = export_run(project / "runs" / "knob", project / "printouts").out_dir
    report = json.loads((folder / "report.json").read_text())
    assert report["run_dir"] == "../../runs/knob" and str(tmp_path) not in json.dumps(report)
    moved = tmp_path / "elsewhere"
    project.rename(moved)
    assert resolve_run(report, None, moved / "printouts" / "knob") == moved / "printouts" / "knob" / "../../runs/knob"
    shutil.rmtree(moved / "runs")
    with pytest.raises(VerifyError, match=r"\(\.\./\.\./runs/knob\) is not here: pass --run RUN"):
        resolve_run(report, None, moved / "printouts" / "knob")


def test_verify_options_are_checked():
    with pytest.raises(VerifyError):
        VerifyOptions(episodes=0).validate()


def test_untrained_barrett_run_has_undefined_parity(tmp_path):
    """A policy that never solves its own ideal design: parity is undefined, said clearly, exit 1;
    the Barrett hand's palm commands replay open loop, and it gets no joint trajectory."""
    from _ppo_support import tiny_config

    from learn.training.ppo import train

    run = tmp_path / "runs" / "drawer_barrett"
    train(tiny_config(task="drawer", hand="barrett", design="primitive"), run, processes=False)
    done = fab("export", "--run", run, "--out", tmp_path / "printouts", "--episodes", 2, cwd=tmp_path)
    assert done.returncode == 1 and "parity is undefined" in done.stderr, done.stdout + done.stderr
    report = json.loads((tmp_path / "printouts" / "drawer_barrett" / "report.json").read_text())
    assert report["parity"]["verdict"] == "undefined" and report["parity"]["ratio"] is None
    assert {c["loop"] for c in report["parity"]["conditions"]} == {"closed", "open"}
    assert report["trajectory"]["file"] is None and "Barrett" in report["trajectory"]["reason"]
    assert report["verdict"]["open_loop"] == "not applicable" and "Barrett" in report["verdict"]["reason"]
    assert not (tmp_path / "printouts" / "drawer_barrett" / "trajectory_panda_ros2.yaml").exists()


def test_strength_fails_a_thin_neck_under_a_large_force_and_passes_the_default_part(tmp_path):
    """The check on the CAD stage's own parts, under loads given here (not from a rollout)."""
    from fab import strength
    from fab.export import build_and_check
    from fab.options import FabOptions
    from learn.design.design_file import load_design, write_design
    from learn.design.params import PrimitiveParams

    def checks(params, force_n):
        run = tmp_path / f"r{len(list(tmp_path.iterdir()))}"
        write_design(run, "drawer", "panda", params)
        checked, _ = build_and_check(load_design(run), FabOptions())
        piece = checked.pieces[0]
        tip = (0.0, 0.0, params.length_m * 1000.0 - 2.0)  # near the knob's end, attachment frame mm
        load = strength.LoadCase(force_n, tip, float(np.linalg.norm(force_n)), float(np.linalg.norm(force_n)), 0, 0)
        return strength.check_piece_strength("part", piece.mesh_mm, piece.orientation.transform, load, 0.2, 0.5)

    sideways_pull = (20.0, 0.0, 20.0)  # a 28 N pull at the tip, half of it sideways
    default = checks(PrimitiveParams("cylinder", 0.03, 0.07), sideways_pull)
    assert all(c.passed and c.value is not None for c in default), [c.to_json() for c in default]
    thin = checks(PrimitiveParams("cylinder", 0.016, 0.12), (150.0, 0.0, 150.0))
    assert not next(c for c in thin if c.name == "strength_layers_part").passed


def test_a_quick_verify_keeps_a_committed_verification_from_more_episodes(tmp_path):
    """`fab verify printouts/x --episodes 1` shows its table and leaves the committed 20-episode report and
    pictures as they are; --out DIR verifies a copy there instead."""
    folder = tmp_path / "drawer-panda"
    shutil.copytree(REPO / "printouts" / "drawer-panda", folder)
    committed = {name: (folder / name).read_bytes() for name in ("report.json", "parity.png", "rollout.gif",
                                                                  "trajectory_panda.csv")}
    assert json.loads(committed["report.json"])["parity"]["episodes"] > 1

    done = fab("verify", folder, "--episodes", 1, "--workers", 0, cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "1 episodes per condition" in done.stdout and "kept" in done.stdout and "--overwrite" in done.stdout
    assert {name: (folder / name).read_bytes() for name in committed} == committed

    done = fab("verify", folder, "--episodes", 1, "--workers", 0, "--out", tmp_path / "quick", cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    assert json.loads((tmp_path / "quick" / "report.json").read_text())["parity"]["episodes"] == 1
    assert {name: (folder / name).read_bytes() for name in committed} == committed

    done = fab("verify", folder, "--overwrite", "--out", tmp_path / "other", cwd=tmp_path)
    assert done.returncode == 2 and "pick one" in done.stderr and not (tmp_path / "other").exists()


@pytest.mark.parametrize("edit", ["stl", "urdf"])
def test_verify_refuses_an_export_whose_print_stl_or_urdf_was_edited_after_export(tmp_path, edit):
    """Verification re-simulates the files as exported: a print STL scaled after export, or an edited
    URDF, would otherwise pass; their sha256 no longer matches report.json."""
    folder = tmp_path / "drawer-panda"
    shutil.copytree(REPO / "printouts" / "drawer-panda", folder)
    report = json.loads((folder / "report.json").read_text())
    if edit == "stl":
        import trimesh

        stl = folder / report["pieces"][0]["file"]
        mesh = trimesh.load(stl)
        mesh.apply_scale(0.6)
        mesh.export(stl)
    else:
        urdf = folder / "sim" / "object_adapted.urdf"
        urdf.write_text(urdf.read_text().replace("<robot", "<!-- the part moved by hand -->\n<robot", 1))
    before = (folder / "report.json").read_bytes()
    done = fab("verify", folder, "--episodes", 1, cwd=tmp_path)
    assert done.returncode == 1 and "changed after export" in done.stderr and "Traceback" not in done.stderr
    assert (folder / "report.json").read_bytes() == before


def test_the_verify_progress_bar_counts_every_condition_episode_and_changes_no_result(export, run_copy, verified,
                                                                                     tmp_path, capfd):
    # the bar is on stderr only, reaches conditions x episodes, and the measured parity is the same
    capfd.readouterr()
    folder = _copy(export, tmp_path)
    shown = verify_export(folder, run_copy, QUICK, progress=True)
    captured = capfd.readouterr()
    total = len(shown.parity.results) * QUICK.episodes
    assert f"{total}/{total}" in captured.err and "loop) done" in captured.err and captured.out == ""
    assert [r.success_rate for r in shown.parity.results] == [r.success_rate for r in verified.parity.results]
