"""The real `fab` CLI in a subprocess: export, check, slice, and its errors (message, exit code, no files)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import trimesh
from fab_helpers import HAS_PRUSA, params

from learn.design.design_file import load_design, write_design

REPO = Path(__file__).resolve().parent.parent


def fab(*args, cwd, path=None):
    """Run `python -m fab.cli`; `path` replaces PATH (the programs the CLI can find)."""
    env = {**os.environ, "PYTHONPATH": str(REPO), **({"PATH": str(path)} if path is not None else {})}
    return subprocess.run(
        [sys.executable, "-m", "fab.cli", *map(str, args)],
        cwd=cwd,
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )


def test_export_check_slice(tmp_path):
    write_design(tmp_path / "runs" / "box_primitive", "box", "panda", params("primitive", "min"))
    done = fab(
        "export", "--run", "runs/box_primitive", "--out", "printouts", "--clearance-mm", "0.2", "--no-verify",
        cwd=tmp_path,
    )
    assert done.returncode == 0, done.stderr
    out = tmp_path / "printouts" / "box_primitive"
    for word in ("min_wall", "build_volume", "box_primitive_part.stl", "object_adapted.urdf", str(out)):
        assert word in done.stdout
    report = json.loads((out / "report.json").read_text())
    assert report["options"]["clearance_mm"] == 0.2
    done = fab("check", out / "box_primitive_part.stl", cwd=tmp_path)
    assert done.returncode == 0 and "printable" in done.stdout, done.stdout + done.stderr
    if HAS_PRUSA:
        done = fab("slice", out, "--printer", "ender5", cwd=tmp_path)
        assert done.returncode == 0, done.stderr
        assert (out / "box_primitive_part_ender5.gcode").is_file()
        assert json.loads((out / "report.json").read_text())["slicing"]["ender5"]["print_time_s"] > 0


def test_export_then_slice_in_one_command(tmp_path):
    """`fab export --slice`: the export folder arrives with its G-code, its 3MF project and the slice
    section; without PrusaSlicer, nothing arrives at all."""
    write_design(tmp_path / "runs" / "box_primitive", "box", "panda", params("primitive", "min"))
    no_programs = tmp_path / "empty_path"
    no_programs.mkdir()
    done = fab("export", "--run", "runs/box_primitive", "--out", "printouts", "--no-verify", "--slice",
               cwd=tmp_path, path=no_programs)
    assert done.returncode == 1 and "apt-get install prusa-slicer" in done.stderr and "Traceback" not in done.stderr
    assert not (tmp_path / "printouts").exists()
    if not HAS_PRUSA:
        return
    done = fab("export", "--run", "runs/box_primitive", "--out", "printouts", "--no-verify", "--slice",
               "--printer", "ender3v2", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    out = tmp_path / "printouts" / "box_primitive"
    assert (out / "box_primitive_part_ender3v2.gcode").is_file() and (out / "part.3mf").is_file()
    assert "part.3mf" in done.stdout and "box_primitive_part_ender3v2.gcode" in done.stdout
    report = json.loads((out / "report.json").read_text())
    section = report["slicing"]["ender3v2"]
    assert section["settings"]["layer_height_mm"] == 0.2 and section["settings"]["printer_model"] == "ENDER3V2"
    assert section["jobs"][0]["project"] == "part.3mf" and "part.3mf" in report["files_sha256"]
    assert section["mass"]["model_g"] == round(report["simulation"]["mass_kg"] * 1000, 2)


def test_slice_and_verify_of_the_out_folder_name_the_export_folder_to_give(tmp_path):
    """`fab export --out printouts` writes printouts/<run>/: the parent is not a part, and the error says
    which folder is."""
    write_design(tmp_path / "runs" / "box_primitive", "box", "panda", params("primitive", "min"))
    done = fab("export", "--run", "runs/box_primitive", "--out", "printouts", "--no-verify", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    for command in ("slice", "verify"):
        done = fab(command, "printouts", cwd=tmp_path)
        assert done.returncode == 1 and "Traceback" not in done.stderr, done.stderr
        assert "holds export folders" in done.stderr and "printouts/box_primitive" in done.stderr, done.stderr
    done = fab("slice", "runs", cwd=tmp_path)
    assert done.returncode == 1 and "not an export folder" in done.stderr, done.stderr


def test_missing_design_fails_cleanly(tmp_path):
    (tmp_path / "runs" / "empty").mkdir(parents=True)
    done = fab("export", "--run", "runs/empty", "--out", "printouts", cwd=tmp_path)
    assert done.returncode == 1 and "design.json is missing" in done.stderr
    assert not (tmp_path / "printouts").exists()


def test_a_committed_run_without_its_policy_says_how_to_get_it_back(tmp_path):
    """results/ keeps a run's small files only: exporting it names `learn train --like`, not --resume."""
    from results_helpers import RISING, write_run

    run = write_run(tmp_path / "results", "drawer", "panda", "primitive", "ours", 0, 1.0, RISING)
    done = fab("export", "--run", run, "--out", "printouts", cwd=tmp_path)
    assert done.returncode == 1 and "Traceback" not in done.stderr, done.stderr
    assert f"learn train --like {run} --out runs/{run.name}" in done.stderr
    assert not (tmp_path / "printouts").exists()


def test_out_of_range_clearance_is_refused(tmp_path):
    write_design(tmp_path / "runs" / "r", "box", "panda", params("primitive", "default"))
    done = fab("export", "--run", "runs/r", "--out", "printouts", "--clearance-mm", "2", cwd=tmp_path)
    assert done.returncode == 1 and "clearance_mm" in done.stderr
    assert not (tmp_path / "printouts").exists()


def test_check_rejects_a_non_manifold_stl(tmp_path):
    box = trimesh.creation.box(extents=(10, 10, 10))
    broken = trimesh.Trimesh(box.vertices, box.faces[2:], process=False)
    path = tmp_path / "broken.stl"
    path.write_bytes(trimesh.exchange.stl.export_stl(broken))
    done = fab("check", path, cwd=tmp_path)
    assert done.returncode == 1 and "watertight" in done.stderr and "FAIL" in done.stdout
    assert sorted(p.name for p in tmp_path.iterdir()) == ["broken.stl"]
    done = fab("check", tmp_path / "nope.stl", cwd=tmp_path)
    assert done.returncode == 1 and "does not exist" in done.stderr


def test_slice_without_prusaslicer_says_how_to_install(tmp_path):
    write_design(tmp_path / "runs" / "r", "box", "panda", params("primitive", "default"))
    assert fab("export", "--run", "runs/r", "--out", "printouts", "--no-verify", cwd=tmp_path).returncode == 0
    before = {p.name: p.read_bytes() for p in (tmp_path / "printouts" / "r").iterdir() if p.is_file()}
    no_programs = tmp_path / "empty_path"
    no_programs.mkdir()
    done = fab("slice", "printouts/r", cwd=tmp_path, path=no_programs)  # PrusaSlicer cannot be found
    assert done.returncode == 1 and "apt-get install prusa-slicer" in done.stderr, done.stderr
    assert "Traceback" not in done.stderr
    after = {p.name: p.read_bytes() for p in (tmp_path / "printouts" / "r").iterdir() if p.is_file()}
    assert after == before  # no G-code, report.json untouched


def test_export_of_a_design_that_is_not_text_fails_cleanly(tmp_path):
    run = tmp_path / "runs" / "r"
    run.mkdir(parents=True)
    (run / "design.json").write_bytes(b"\xff\xfe\x00\x81 not a design")
    done = fab("export", "--run", "runs/r", "--out", "printouts", "--no-verify", cwd=tmp_path)
    assert done.returncode == 1 and "Error: runs/r/design.json is not UTF-8 text" in done.stderr, done.stderr
    assert "Traceback" not in done.stderr and "nothing was written" in done.stderr
    assert not (tmp_path / "printouts").exists()


def test_export_into_a_file_fails_cleanly(tmp_path):
    write_design(tmp_path / "runs" / "r", "box", "panda", params("primitive", "default"))
    (tmp_path / "printouts").write_text("a file, not a folder")
    done = fab("export", "--run", "runs/r", "--out", "printouts", "--no-verify", cwd=tmp_path)
    assert done.returncode == 1 and "is a file" in done.stderr, done.stderr
    assert "Traceback" not in done.stderr
    assert (tmp_path / "printouts").read_text() == "a file, not a folder"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["printouts", "runs"]


def test_a_short_chain_training_run_exports(tmp_path):
    """`learn train --design chain` for a few iterations, then `fab export` of what it learned."""
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    done = subprocess.run(
        [sys.executable, "-m", "learn.cli.main", "train", "--task", "box", "--hand", "panda", "--design", "chain",
         "--steps", "2000", "--num-envs", "1", "--out", "runs/box_chain"],
        cwd=tmp_path, capture_output=True, text=True, env=env, timeout=900,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert load_design(tmp_path / "runs" / "box_chain").design_space == "chain"
    done = fab("export", "--run", "runs/box_chain", "--out", "printouts", "--no-verify", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    report = json.loads((tmp_path / "printouts" / "box_chain" / "report.json").read_text())
    assert report["design_space"] == "chain" and report["passed"]
    assert report["simulation"]["collision"] == "exact convex pieces"
    assert report["simulation"]["collision_parts"] == 4 + 1  # the four links and the flange


def test_version_is_the_installed_one_and_no_banner(tmp_path):
    from importlib import metadata

    done = fab("--version", cwd=tmp_path)
    assert done.returncode == 0 and done.stdout.strip() == f"fab {metadata.version('robot-adaptations')}"
    assert "pybullet build time" not in done.stdout + done.stderr


def test_export_stops_before_verifying_a_run_evaluated_at_success_zero(tmp_path):
    """Verification of a policy that solves nothing can only say "parity undefined", minutes later."""
    from results_helpers import RISING, write_run

    run = write_run(tmp_path / "results", "drawer", "panda", "primitive", "ours", 0, 0.0, RISING)
    done = fab("export", "--run", run, "--out", "printouts", cwd=tmp_path)
    assert done.returncode == 1 and "Traceback" not in done.stderr, done.stderr
    assert "Error: " in done.stderr and "eval.json says success 0.00" in done.stderr and "--force" in done.stderr
    assert not (tmp_path / "printouts").exists()
    forced = fab("export", "--run", run, "--out", "printouts", "--force", cwd=tmp_path)
    assert "success 0.00" not in forced.stderr and "learn train --like" in forced.stderr  # on to verifying
    assert fab("export", "--run", run, "--out", "printouts", "--no-verify", cwd=tmp_path).returncode == 0


def test_check_refuses_a_part_in_metres_and_names_why_a_file_is_not_an_stl(tmp_path):
    trimesh.creation.box((0.05, 0.03, 0.02)).export(tmp_path / "metres.stl")
    done = fab("check", "metres.stl", cwd=tmp_path)
    assert done.returncode == 1 and "Traceback" not in done.stderr, done.stderr
    assert "Error: metres.stl looks like metres" in done.stderr and "scale by 1000" in done.stderr

    (tmp_path / "notes.stl").write_text("hello, these are notes\n")
    trimesh.creation.box((50, 30, 20)).export(tmp_path / "box.stl")
    (tmp_path / "cut.stl").write_bytes((tmp_path / "box.stl").read_bytes()[:300])
    for name, why in (("notes.stl", "text, but not an ASCII STL: that starts with 'solid'"),
                      ("cut.stl", "not a binary STL: its header counts 12 triangles, which take 684 bytes, "
                                  "but the file has 300")):
        done = fab("check", name, cwd=tmp_path)
        assert done.returncode == 1 and f"{name} is not a readable STL: {why}" in done.stderr, done.stderr


def test_check_json_is_the_report(tmp_path):
    trimesh.creation.box((50, 30, 20)).export(tmp_path / "box.stl")
    done = fab("check", "box.stl", "--json", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert report["passed"] and report["triangles"] == 12 and sorted(report["size_mm"]) == [20, 30, 50]
    assert {c["name"] for c in report["checks"]} >= {"watertight", "min_wall", "build_volume"}
    trimesh.creation.box((300, 30, 20)).export(tmp_path / "long.stl")  # longer than the Ender 3's bed
    done = fab("check", "long.stl", "--json", cwd=tmp_path)
    report = json.loads(done.stdout)
    assert done.returncode == 1 and not report["passed"]
    assert [c["name"] for c in report["checks"] if not c["passed"]] == ["build_volume"]
