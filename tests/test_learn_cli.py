import subprocess
import sys

from PIL import Image


def run(*args, cwd):
    return subprocess.run([sys.executable, "-m", "learn.cli", *args], cwd=cwd, capture_output=True, text=True)


def test_render_writes_a_png(tmp_path):
    out = tmp_path / "box.png"
    result = run("render", "--task", "box", "--design", "handle", "--params", "[0.2, -0.4]", "--out", str(out),
                 cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert Image.open(out).size == (640, 480)


def test_render_refuses_a_wrong_design_vector_and_writes_nothing(tmp_path):
    out = tmp_path / "bad.png"
    result = run("render", "--task", "drawer", "--design", "mesh", "--params", "[1, 2]", "--out", str(out),
                 cwd=tmp_path)
    assert result.returncode == 2 and "takes 37 values" in result.stderr
    assert not out.exists()
    result = run("render", "--design", "handle", "--params", "[NaN, 0]", "--out", str(out), cwd=tmp_path)
    assert result.returncode == 2 and "NaN" in result.stderr
    assert not out.exists()
