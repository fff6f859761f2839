"""`fab.template`: the A4 drilling template of a face mount, at true size; `fab template` refuses rod mounts."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from fab.template import PAGE_MM, PNG_DPI, TemplateError, layout_template, write_template

REPO = Path(__file__).resolve().parent.parent
PRINTOUTS = REPO / "printouts"


def _copy(tmp_path, name):
    folder = tmp_path / name
    shutil.copytree(PRINTOUTS / name, folder, ignore=shutil.ignore_patterns("sim", "*.gif", "*.stl"))
    return folder


def _report(folder):
    return json.loads((folder / "report.json").read_text())


def test_the_pdf_page_is_a4_at_true_size(tmp_path):
    folder = _copy(tmp_path, "drawer-panda")
    write_template(folder, _report(folder), 3.4)
    box = re.search(rb"/MediaBox\s*\[\s*([\d.]+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)\s*\]",
                    (folder / "template.pdf").read_bytes())
    x0, y0, x1, y1 = (float(v) for v in box.groups())
    assert (x1 - x0, y1 - y0) == pytest.approx((210 / 25.4 * 72, 297 / 25.4 * 72), abs=1e-3)
    size_px = Image.open(folder / "template.png").size  # matplotlib truncates 1753.9 px to 1753
    assert size_px == pytest.approx((210 / 25.4 * PNG_DPI, 297 / 25.4 * PNG_DPI), abs=1.0)


def test_hole_centres_are_as_far_apart_as_on_the_flange(tmp_path):
    folder = _copy(tmp_path, "drawer-panda")
    report = _report(folder)
    holes = np.asarray(report["mount"]["screw_holes_mm"])
    flange_distance_mm = float(np.linalg.norm(holes[1] - holes[0]))
    layout = layout_template(report["mount"], report["attach_frame"]["rpy_rad"])
    page = np.asarray(layout.holes_page_mm)
    assert float(np.linalg.norm(page[1] - page[0])) == pytest.approx(flange_distance_mm, abs=1e-9)
    # The PNG at its known dpi: the red crosshairs' centres, measured in pixels, are that far apart too.
    write_template(folder, report, 3.4)
    rgb = np.asarray(Image.open(folder / "template.png").convert("RGB")).astype(int)
    red = (rgb[..., 0] > 200) & (rgb[..., 1] < 120) & (rgb[..., 2] < 120)
    rows, cols = np.nonzero(red)
    mm_per_px = 25.4 / PNG_DPI
    centres = []
    for (px, _py) in page:  # each crosshair is symmetric about its centre: take the red pixels near it
        near = np.abs(cols * mm_per_px - px) < 12.0
        centres.append((cols[near].mean() * mm_per_px, (rgb.shape[0] - rows[near].mean()) * mm_per_px))
    measured = float(np.linalg.norm(np.subtract(centres[1], centres[0])))
    assert measured == pytest.approx(flange_distance_mm, abs=0.5)  # under a millimetre: 3 px at 150 dpi
    for (cx, cy), (px, py) in zip(centres, page, strict=True):
        assert (cx, cy) == pytest.approx((px, py), abs=0.5)


def test_the_drawer_front_says_which_edge_is_up():
    report = json.loads((PRINTOUTS / "drawer-panda" / "report.json").read_text())
    layout = layout_template(report["mount"], report["attach_frame"]["rpy_rad"])
    assert layout.up_face == pytest.approx((0.0, 1.0), abs=1e-9)
    assert "top edge" in layout.up_words
    assert all(0 < v < PAGE_MM[i % 2] for p in layout.holes_page_mm for i, v in enumerate(p))


def test_a_rod_mount_has_no_template_but_steps():
    report = json.loads((PRINTOUTS / "bucket-panda" / "report.json").read_text())
    with pytest.raises(TemplateError):
        layout_template(report["mount"], report["attach_frame"]["rpy_rad"])


def test_fab_template_rewrites_a_face_export_and_refuses_a_rod_mount(tmp_path):
    face = _copy(tmp_path, "drawer-panda")
    run = subprocess.run([sys.executable, "-m", "fab.cli", "template", str(face)], cwd=REPO,
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    section = _report(face)["mount"]["template"]
    assert section["page_mm"] == [210.0, 297.0] and (face / section["pdf"]).is_file()
    assert section["holes_mm"] == _report(PRINTOUTS / "drawer-panda")["mount"]["screw_holes_mm"]
    rod = _copy(tmp_path, "bucket-panda")
    before = sorted(p.name for p in rod.iterdir())
    run = subprocess.run([sys.executable, "-m", "fab.cli", "template", str(rod)], cwd=REPO,
                         capture_output=True, text=True)
    assert run.returncode == 1
    assert run.stderr.startswith("Error: ") and len(run.stderr.strip().splitlines()) == 1
    assert sorted(p.name for p in rod.iterdir()) == before  # nothing written


@pytest.mark.parametrize("task", ["drawer", "bucket"])
def test_export_writes_the_template_of_a_face_mount_and_the_steps_of_a_sleeve(tmp_path, task):
    from fab_helpers import params

    from fab.export import export_run
    from learn.design.design_file import write_design

    run = tmp_path / "runs" / f"{task}_handle"
    write_design(run, task, "panda", params("handle", "start"))
    out = export_run(run, tmp_path / "out").out_dir
    mount = _report(out)["mount"]
    if task == "drawer":
        assert mount["template"]["page_mm"] == [210.0, 297.0]
        assert mount["template"]["holes_mm"] == mount["screw_holes_mm"]
        assert {"template.pdf", "template.png"} <= set(_report(out)["files_sha256"])
    else:
        assert "template" not in mount and len(mount["assembly_steps"]) == 4
        assert not (out / "template.pdf").exists()


def test_a_level_face_names_the_object_axis_instead_of_an_up_edge():
    report = json.loads((PRINTOUTS / "box-panda" / "report.json").read_text())
    layout = layout_template(report["mount"], report["attach_frame"]["rpy_rad"])  # yaw 90 deg, z up
    assert layout.up_face is None and "object's +y axis" in layout.up_words
