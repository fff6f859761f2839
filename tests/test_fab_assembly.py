"""`fab.assembly`: the A4 assembly page of an export (what it says, its size), drawn by `fab export`,
`fab slice` and `fab assembly`; the CLI's errors; `fab verify`'s check of an export with the page."""

from __future__ import annotations

import copy
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from fab_helpers import HAS_PRUSA, params
from PIL import Image

from fab.assembly import PDF_FILE, PNG_FILE, report_page_text, write_assembly
from fab.assembly_text import page_text
from fab.durations import format_duration
from fab.export import export_run, sha256_of
from fab.handoff import check_unchanged
from fab.options import FabOptions
from fab.slice import slice_export
from fab.strength import weakest_factor
from fab.template import PNG_DPI
from learn.design.design_file import write_design

REPO = Path(__file__).resolve().parent.parent
PRINTOUTS = REPO / "printouts"
A4_PT = (210 / 25.4 * 72, 297 / 25.4 * 72)  # 595.3 x 841.9


def _copy(tmp_path, name, sim=False):
    """A copy of a committed printout without its carried run (and, unless `sim`, its part and sim files)."""
    folder = tmp_path / name
    run = json.loads((PRINTOUTS / name / "report.json").read_text())["run"]
    ignore = ("*.gif",) if sim else ("sim", "*.gif", "*.stl")
    shutil.copytree(PRINTOUTS / name, folder, ignore=shutil.ignore_patterns(*ignore, run))
    return folder


def _report(folder):
    return json.loads((Path(folder) / "report.json").read_text())


def _text(report) -> str:
    return "\n".join(page_text(report).lines())


def _panda_report_of_today() -> dict:
    """The committed drawer-panda report with the sections a report of today's `fab export --slice`
    has and it predates: the slicer's settings and jobs, the drilling template, the robot, the verdict."""
    report = copy.deepcopy(json.loads((PRINTOUTS / "drawer-panda" / "report.json").read_text()))
    report["slicing"]["ender3"].update(
        settings={"layer_height_mm": 0.15, "perimeters": 3, "infill_percent": 25.0, "infill_pattern": "gyroid",
                  "support": False, "filament_type": "PETG", "nozzle_temperature_c": 230.0},
        jobs=[{"pieces": ["part"], "gcode": "drawer_part_ender3.gcode", "project": "part.3mf"}])
    report["mount"]["template"] = {"pdf": "template.pdf", "png": "template.png", "hole_diameter_mm": 3.4,
                                   "up": "the top edge of this page goes UP on the object"}
    report["robot"] = {"object_pose_in_robot_base": {"xyz_m": [0.6, 0.0, 0.0], "xyzw": [0.0, 0.0, 1.0, 0.0]},
                       "robot_base_in_object_frame": {"xyz_m": [0.6, -0.012, 0.0], "xyzw": [0.0, 0.0, 1.0, 0.0]},
                       "start_joints_rad": [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785],
                       "files": {"ros2": "trajectory_panda_ros2.yaml", "franky": "run_on_franka.py",
                                 "csv": "trajectory_panda.csv"}}
    report["verdict"] = {"result": "pass", "parity": "pass", "open_loop": "pass", "reason": "..."}
    return report


def test_the_pdf_page_is_a4_and_the_png_at_its_dpi(tmp_path):
    folder = _copy(tmp_path, "drawer-panda")
    section = write_assembly(folder, _report(folder))
    box = re.search(rb"/MediaBox\s*\[\s*([\d.]+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)\s*\]",
                    (folder / PDF_FILE).read_bytes())
    x0, y0, x1, y1 = (float(v) for v in box.groups())
    assert (x1 - x0, y1 - y0) == pytest.approx(A4_PT, abs=1.0)
    assert Image.open(folder / PNG_FILE).size == pytest.approx((210 / 25.4 * PNG_DPI, 297 / 25.4 * PNG_DPI), abs=1.0)
    assert section["pdf"] == PDF_FILE and section["png"] == PNG_FILE


def test_a_face_mount_page_says_the_print_time_the_parity_and_to_drill_with_the_template():
    report = _panda_report_of_today()
    text = _text(report)
    assert format_duration(report["slicing"]["ender3"]["print_time_s"]) in text  # "3 h 01 min"
    assert "PrusaSlicer's figures" in text and f"{report['slicing']['ender3']['filament_g']:.1f} g" in text
    assert f"parity ratio {report['parity']['ratio']:.2f}" in text
    assert "Drill with template.pdf printed at 100 %" in text
    holes = ", ".join(f"({x:.2f}, {y:.2f})" for x, y in report["mount"]["screw_holes_mm"])
    assert f"{holes} mm" in text and "3.4 mm" in text
    assert "layer 0.15 mm, 3 walls" in text and "infill 25 % gyroid" in text and "PETG" in text
    assert "part.3mf" in text
    assert "verdict PASS: parity pass, open loop pass" in text
    factor, check = weakest_factor(report["strength"])
    where = "glued joint" if check.startswith("strength_joint") else "layer bond"
    assert f"weakest safety factor {factor:.2f} ({where})" in text


def test_the_panda_page_places_the_robot_and_names_its_files():
    text = _text(_panda_report_of_today())
    assert "robot base (panda_link0) in the object's base frame: (x, y, z) = (600.0, -12.0, 0.0) mm, turned 180.0 deg" \
           in text
    assert "0.000, -0.785, 0.000, -2.356, 0.000, 1.571, 0.785" in text
    assert "trajectory_panda_ros2.yaml" in text and "run_on_franka.py" in text


def test_a_page_of_an_older_export_names_what_it_predates():
    """An export made before the template, the robot section and the verdict (as printouts made before
    them are): the page names each and the command that adds it."""
    report = json.loads((PRINTOUTS / "drawer-panda" / "report.json").read_text())
    for section in ("robot", "verdict"):
        report.pop(section, None)
    report["mount"].pop("template", None)
    text = _text(report)
    assert "`fab template FOLDER` writes it" in text and "`fab robot-files FOLDER`" in text
    assert "this report predates the open-loop verdict" in text
    barrett = _text(json.loads((PRINTOUTS / "bucket-barrett" / "report.json").read_text()))
    assert "no trajectory export for the Barrett hand" in barrett


def test_a_rod_mount_page_gives_the_assembly_steps_and_no_template():
    report = json.loads((PRINTOUTS / "bucket-panda" / "report.json").read_text())
    text = _text(report)
    assert "1. dry-fit: put the 4 alignment pins" in text and "4. close around the rod" in text
    assert "template" not in text


def test_an_unsliced_export_shows_the_design_steps_estimate(tmp_path):
    report = json.loads((PRINTOUTS / "drawer-panda" / "report.json").read_text())
    del report["slicing"]
    text = "\n".join(report_page_text(report).lines())
    assert re.search(r"print time about \d+ h \d\d min, about \d+\.\d g of filament: the design step's estimate", text)
    assert "fab/profiles/ender3.ini, as `fab slice` uses it" in text


def test_an_unsliced_exports_estimate_is_the_runs_estimators():
    """The page prices an unsliced export as its run's design step did: by the report's print_estimator,
    version 1 in a report from before it; a version that does not exist gives no estimate."""
    from fab.assembly import design_estimate
    from learn.design.print_estimate import estimate
    from learn.design.spaces import params_from_json

    report = json.loads((PRINTOUTS / "drawer-panda" / "report.json").read_text())
    del report["slicing"]
    assert "print_estimator" not in report
    design = params_from_json(report["params"])
    for version in (None, 1, 2):
        if version is not None:
            report["print_estimator"] = version
        expected = estimate(design, "face", version=version or 1)
        assert design_estimate(report).filament_g == expected.grams, version
    report["print_estimator"] = 7
    assert design_estimate(report) is None


def test_fab_assembly_writes_the_page_and_fab_verify_still_accepts_the_folder(tmp_path):
    folder = _copy(tmp_path, "drawer-panda", sim=True)
    check_unchanged(folder, _report(folder))
    done = _fab("assembly", folder)
    assert done.returncode == 0, done.stderr
    report = _report(folder)
    assert report["assembly"]["pdf"] == PDF_FILE
    for name in (PDF_FILE, PNG_FILE):
        assert report["files_sha256"][name] == sha256_of(folder / name)
    check_unchanged(folder, report)  # the page is derived: verification checks the part and sim files only


def test_fab_assembly_errors_are_one_line_and_write_nothing(tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    broken = tmp_path / "broken"
    broken.mkdir()
    (broken / "report.json").write_text("{not json")
    listed = tmp_path / "listed"
    listed.mkdir()
    (listed / "report.json").write_text("[1, 2]")
    for folder, words in ((tmp_path / "missing", "does not exist"), (empty, "has no report.json"),
                          (broken, "is not a readable report"), (listed, "not an object")):
        done = _fab("assembly", folder)
        assert done.returncode == 1, done.stderr
        lines = [ln for ln in done.stderr.splitlines() if ln.strip()]
        assert len(lines) == 1 and lines[0].startswith("Error: ") and words in lines[0], done.stderr
        assert not (folder / PDF_FILE).exists() and not (folder / PNG_FILE).exists()
    assert (broken / "report.json").read_text() == "{not json"


@pytest.mark.skipif(not HAS_PRUSA, reason="PrusaSlicer not installed")
def test_fab_export_draws_the_page_and_fab_slice_draws_it_with_the_slicers_figures(tmp_path):
    run = tmp_path / "runs" / "drawer_primitive"
    write_design(run, "drawer", "panda", params("primitive", "min"))
    result = export_run(run, tmp_path / "printouts", FabOptions())
    folder = result.out_dir
    report = _report(folder)
    assert report["assembly"]["pdf"] == PDF_FILE and PDF_FILE in report["files_sha256"]
    assert "the design step's estimate" in "\n".join(report_page_text(report).lines())
    before = (folder / PNG_FILE).read_bytes()
    slice_export(folder)
    report = _report(folder)
    text = "\n".join(report_page_text(report).lines())
    assert format_duration(report["slicing"]["ender3"]["print_time_s"]) in text and "PrusaSlicer's figures" in text
    assert (folder / PNG_FILE).read_bytes() != before
    assert report["files_sha256"][PNG_FILE] == sha256_of(folder / PNG_FILE)


def _fab(*args):
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    return subprocess.run([sys.executable, "-m", "fab.cli", *map(str, args)], capture_output=True, text=True,
                          env=env, timeout=600)
