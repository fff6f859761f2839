"""The real `learn` CLI in a subprocess: render and demo (of a run's design too), their errors, and what
they import."""

import subprocess
import sys

import numpy as np
from PIL import Image

from learn.design.design_file import write_design
from learn.design.print_cost import PAPER
from learn.runs.config import TrainConfig
from learn.runs.folder import save_config
from learn.sim.adapted_urdf import ADAPTATION_RGBA
from learn.sim.demos import DEMO_DESIGNS
from learn.sim.envs import EnvConfig

NO_TORCH = ("import sys; from learn.cli.main import main; main(sys.argv[1:], standalone_mode=False); "
            "assert 'torch' not in sys.modules, 'torch was imported'")


def run(*args, cwd):
    return subprocess.run([sys.executable, "-m", "learn.cli.main", *args], cwd=cwd, capture_output=True, text=True)


def adaptation_pixels(path) -> int:
    """Pixels near the adaptation's colour (its shaded sides are darker than the colour itself)."""
    rgb = np.asarray(Image.open(path).convert("RGB"), dtype=float) / 255.0
    return int((np.linalg.norm(rgb - np.asarray(ADAPTATION_RGBA[:3]), axis=2) < 0.3).sum())


def test_render_shows_the_adaptation(tmp_path):
    out = tmp_path / "box.png"
    result = run("render", "--task", "box", "--design", "handle", "--params", "[0.8, 0.8]", "--out", str(out),
                 cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert Image.open(out).size == (640, 480)
    assert adaptation_pixels(out) > 500
    bare = tmp_path / "bare.png"
    result = run("render", "--task", "box", "--design", "none", "--out", str(bare), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert adaptation_pixels(bare) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bare.png", "box.png"]  # no temporary left


def test_render_refuses_a_wrong_design_vector_and_writes_nothing(tmp_path):
    out = tmp_path / "bad.png"
    result = run("render", "--task", "drawer", "--design", "mesh", "--params", "[1, 2]", "--out", str(out),
                 cwd=tmp_path)
    assert result.returncode == 1 and "takes 37 values" in result.stderr
    assert "Traceback" not in result.stderr and not out.exists()
    result = run("render", "--design", "handle", "--params", "[NaN, 0]", "--out", str(out), cwd=tmp_path)
    assert result.returncode == 1 and "NaN" in result.stderr
    assert not out.exists()
    result = run("render", "--design", "knob", "--out", str(out), cwd=tmp_path)
    assert result.returncode == 2 and "Invalid value" in result.stderr  # a usage error
    assert not out.exists()


def test_render_and_demo_do_not_import_torch(tmp_path):
    for args in (["render", "--task", "drawer", "--design", "primitive", "--out", str(tmp_path / "a.png")],
                 ["demo", "--task", "drawer", "--episodes", "1"]):
        done = subprocess.run([sys.executable, "-c", NO_TORCH, *args], cwd=tmp_path, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr[-2000:]
    listed = run("--help", cwd=tmp_path)
    assert "train" in listed.stdout and "eval" in listed.stdout


def test_demo_scripts_a_run_folders_design_and_refuses_a_wrong_one(tmp_path):
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    write_design(run_dir, "drawer", "panda", DEMO_DESIGNS["drawer"][1])
    result = run("demo", "--run", str(run_dir), "--episodes", "1", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "drawer panda (primitive): 1/1 successful" in result.stdout
    result = run("demo", "--run", str(run_dir), "--hand", "barrett", cwd=tmp_path)
    assert result.returncode == 1 and "learned its design for panda" in result.stderr
    missing = run("demo", "--run", str(tmp_path / "nope"), cwd=tmp_path)
    assert missing.returncode == 1 and "does not exist" in missing.stderr
    (run_dir / "design.json").write_text("not json")
    broken = run("demo", "--run", str(run_dir), cwd=tmp_path)
    assert broken.returncode == 1 and "Traceback" not in broken.stderr
    both = run("demo", "--run", str(run_dir), "--no-adaptation", cwd=tmp_path)
    assert both.returncode == 2 and "pick one" in both.stderr


def test_demo_scripts_a_run_under_the_friction_it_trained_with(tmp_path):
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    write_design(run_dir, "drawer", "panda", DEMO_DESIGNS["drawer"][1])
    low = EnvConfig(cost=PAPER, task="drawer", hand="panda", design_space="primitive", friction=0.3)
    save_config(run_dir, TrainConfig(env=low))
    result = run("demo", "--run", str(run_dir), "--episodes", "1", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "drawer panda (primitive, friction 0.3): " in result.stdout
    save_config(run_dir, TrainConfig(env=EnvConfig(cost=PAPER, task="box", hand="panda", design_space="handle")))
    other = run("demo", "--run", str(run_dir), cwd=tmp_path)
    assert other.returncode == 1 and "trained box/panda/handle" in other.stderr
    assert "Traceback" not in other.stderr
    (run_dir / "config.json").write_text("not json")
    broken = run("demo", "--run", str(run_dir), cwd=tmp_path)
    assert broken.returncode == 1 and "Traceback" not in broken.stderr


def test_version_is_the_installed_one_and_no_command_prints_pybullets_banner(tmp_path):
    from importlib import metadata

    done = run("--version", cwd=tmp_path)
    assert done.returncode == 0 and done.stdout.strip() == f"learn {metadata.version('robot-adaptations')}"
    for args in (["--help"], ["train", "--help"], ["render", "--design", "none", "--out", str(tmp_path / "a.png")]):
        done = run(*args, cwd=tmp_path)
        assert done.returncode == 0, done.stderr
        assert "pybullet build time" not in done.stdout + done.stderr, args
