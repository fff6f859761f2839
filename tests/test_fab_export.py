"""`fab export` and `fab slice` end to end: files, report, admesh, PrusaSlicer, URDF in PyBullet."""

from __future__ import annotations

import hashlib
import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yourdfpy
from fab_helpers import HAS_ADMESH, HAS_PRUSA, SPACES, TASKS, params

from fab.errors import FabError, PrintabilityError
from fab.export import export_run, load_stl_bytes
from fab.options import FabOptions, MountDims, Printer
from fab.slice import slice_export
from learn.design.design_file import DesignFileError, load_design, write_design
from learn.design.params import params_to_json
from learn.design.print_estimate import LATEST_ESTIMATOR
from learn.design.spaces import get_design_space

REPO = Path(__file__).resolve().parent.parent


def _export(tmp_path, task, space, point="start", **options):
    run = tmp_path / "runs" / f"{task}_{space}"
    write_design(run, task, "panda", params(space, point))
    return export_run(run, tmp_path / "printouts", FabOptions(**options))


@pytest.fixture(scope="module")
def exports(tmp_path_factory):
    """Every design space x task at the design its training starts from, exported once for the module."""
    root = tmp_path_factory.mktemp("fab")
    return {(t, s): _export(root, t, s) for t in TASKS for s in SPACES}


@pytest.mark.parametrize("space", SPACES)
@pytest.mark.parametrize("task", TASKS)
def test_export_writes_the_folder(exports, task, space):
    result = exports[(task, space)]
    out = result.out_dir
    report = json.loads((out / "report.json").read_text())
    assert report["passed"] and report["params"]["space"] == space and report["params_units"] == "m"
    for name, digest in report["files_sha256"].items():
        assert hashlib.sha256((out / name).read_bytes()).hexdigest() == digest
    assert {p["name"] for p in report["pieces"]} == (
        {"part"} if task != "bucket" else {"half_pos_y", "half_neg_y"}
    )
    for piece in report["pieces"]:
        mesh = load_stl_bytes((out / piece["file"]).read_bytes())
        assert mesh.is_volume and mesh.bounds[0][2] == pytest.approx(0.0, abs=1e-4)
        assert {c["name"] for c in piece["checks"]} >= {
            "watertight",
            "manifold",
            "winding",
            "volume",
            "one_shell",
            "min_wall",
            "overhang",
            "bridges",
            "build_volume",
            "min_feature",
        }
    sim = load_stl_bytes((out / "sim" / "adaptation_attach_frame_m.stl").read_bytes())
    assert sim.is_volume and sim.extents.max() < 0.25  # metres
    # Every STL at the top of the folder is a printable piece in mm (a slicer user drags these).
    top = sorted(p.name for p in out.glob("*.stl"))
    assert top == sorted(p["file"] for p in report["pieces"])
    for name in top:
        assert load_stl_bytes((out / name).read_bytes()).extents.max() > 5.0  # mm, not metres
    assert (out / "part.png").stat().st_size > 10_000
    assert not list(out.parent.glob(".*tmp*"))  # no temporary folder left behind
    assert report["print_estimator"] == LATEST_ESTIMATOR  # a design.json without a run config


def test_the_report_names_the_print_estimator_the_run_priced_with(tmp_path):
    """A run folder from before the setting priced with estimator 1; the report says so, and a config
    that cannot be read is a clear error that writes nothing."""
    run = tmp_path / "runs" / "drawer_primitive"
    run.mkdir(parents=True)
    for name in ("config.json", "design.json"):
        shutil.copy(REPO / "tests" / "data" / "runs" / "drawer_primitive" / name, run / name)
    assert export_run(run, tmp_path / "printouts").report["print_estimator"] == 1
    (run / "config.json").write_text("{not json")
    with pytest.raises(FabError, match="the run's config"):
        export_run(run, tmp_path / "other")
    assert not (tmp_path / "other").exists()


@pytest.mark.skipif(not HAS_ADMESH, reason="admesh is not installed (apt-get install admesh)")
@pytest.mark.parametrize("space", SPACES)
@pytest.mark.parametrize("task", TASKS)
def test_admesh_finds_no_holes_or_disconnected_facets(exports, task, space):
    for stl in exports[(task, space)].out_dir.glob(f"{task}_{space}_*.stl"):
        text = subprocess.run(["admesh", str(stl)], capture_output=True, text=True, check=True).stdout
        stats = {
            k.strip(): v.split()[0]
            for k, v in (ln.split(":", 1) for ln in text.splitlines() if ":" in ln and v_ok(ln))
        }
        assert stats["Number of parts"] == "1", text
        for key in (
            "Total disconnected facets",
            "Facets with 1 disconnected edge",
            "Facets with 2 disconnected edges",
            "Facets with 3 disconnected edges",
            "Degenerate facets",
            "Edges fixed",
            "Facets removed",
            "Facets added",
            "Facets reversed",
            "Backwards edges",
            "Normals fixed",
        ):
            assert stats[key] == "0", f"{stl.name}: {key} = {stats[key]}"


def v_ok(line: str) -> bool:
    return bool(line.split(":", 1)[1].split())


@pytest.mark.parametrize("task", TASKS)
def test_urdf_loads_in_yourdfpy_and_pybullet_from_elsewhere(exports, task, tmp_path):
    out = exports[(task, "handle")].out_dir
    moved = tmp_path / "moved"
    shutil.copytree(out, moved)  # the folder can be moved: mesh paths are relative
    urdf = moved / "sim" / "object_adapted.urdf"
    model = yourdfpy.URDF.load(str(urdf))
    assert "adaptation" in model.link_map
    script = (
        "import sys; from learn.sim.simulator import Sim; from learn.sim.bullet_records import link_names; s = Sim(); "
        "b = s.p.loadURDF(sys.argv[1]); names = link_names(s.p, b); "
        "assert 'adaptation' in names, names; print('ok', len(names))"
    )
    env = {"PYTHONPATH": str(REPO)}
    done = subprocess.run(
        [sys.executable, "-c", script, str(urdf)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env={**__import__("os").environ, **env},
    )
    assert done.returncode == 0 and "ok" in done.stdout, done.stderr[-2000:]


@pytest.mark.skipif(not HAS_PRUSA, reason="prusa-slicer is not installed (apt-get install prusa-slicer)")
@pytest.mark.parametrize("space", SPACES)
@pytest.mark.parametrize("task", TASKS)
def test_prusaslicer_slices_on_the_ender3_profile(exports, task, space):
    out = exports[(task, space)].out_dir
    sliced = slice_export(out, "ender3")
    report = json.loads((out / "report.json").read_text())
    assert report["slicing"]["ender3"]["print_time_s"] > 0 and report["slicing"]["ender3"]["filament_g"] > 0
    assert sorted(name for job in sliced.jobs for name in job.pieces) == sorted(p["name"] for p in report["pieces"])
    for job in sliced.jobs:
        assert (out / job.gcode).is_file() and (out / job.project).is_file()
        assert job.print_time_s > 0 and job.filament_mm > 0 and 0 < job.part_g <= job.filament_g


def test_a_failing_design_writes_nothing(tmp_path):
    with pytest.raises(PrintabilityError, match="min_wall"):
        # A 2 mm flange under a 1.2 mm nozzle (2.4 mm minimum wall) is too thin to print.
        _export(tmp_path, "box", "primitive", nozzle_mm=1.2, mount=MountDims(flange_thickness_mm=2.0))
    assert not (tmp_path / "printouts" / "box_primitive").exists()
    small = Printer("tiny", (50.0, 50.0, 50.0))
    with pytest.raises(PrintabilityError, match="build_volume"):
        _export(tmp_path, "box", "handle", point="max", printer=small)
    assert not (tmp_path / "printouts" / "box_handle").exists()
    assert not (tmp_path / "printouts").exists()  # checks run before anything touches the disk


def test_bad_run_folders_are_named(tmp_path):
    with pytest.raises(DesignFileError, match="design.json is missing"):
        load_design(tmp_path)
    run = tmp_path / "run"
    path = write_design(run, "box", "panda", params("handle", "default"))
    data = json.loads(path.read_text())
    data["params"]["r_major_m"] = math.nan
    path.write_text(json.dumps(data))
    with pytest.raises(DesignFileError, match="finite"):
        load_design(run)
    data["params"]["r_major_m"] = 1.0
    path.write_text(json.dumps(data))
    with pytest.raises(DesignFileError, match="outside"):
        load_design(run)
    data["params"] = params_to_json(params("handle", "max"))
    path.write_text(json.dumps(data))
    with pytest.raises(DesignFileError, match="decodes"):
        load_design(run)
    del data["action"]
    path.write_text(json.dumps(data))
    with pytest.raises(DesignFileError, match="missing"):
        load_design(run)
    none = get_design_space("none")
    data = json.loads(write_design(tmp_path / "none", "box", "panda", none.default()).read_text())
    assert load_design(tmp_path / "none").design_space == "none"  # a valid run, but nothing to print
    with pytest.raises(FabError, match="nothing to print"):
        export_run(tmp_path / "none", tmp_path / "printouts")
    assert not (tmp_path / "printouts").exists() or not list((tmp_path / "printouts").iterdir())
