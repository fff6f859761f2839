"""`fab slice` with the real PrusaSlicer: one plate per part when it fits, the 3MF project that slices
itself, the G-code header held to the profile, the part's grams against the simulation's mass model."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import trimesh
from fab_helpers import HAS_PRUSA

from fab.errors import SlicerError
from fab.gcode_file import read_settings, read_toolpath
from fab.printer_profiles import builtin_profile
from fab.slice import slice_export
from fab.slice_checks import check_gcode_settings

REPO = Path(__file__).resolve().parent.parent
SLEEVE = REPO / "printouts" / "bucket-panda"  # a committed two-half sleeve (16 x 56 x 8 mm halves)
SLEEVE_RUN = json.loads((SLEEVE / "report.json").read_text())["run"]
needs_prusa = pytest.mark.skipif(not HAS_PRUSA, reason="prusa-slicer is not installed (apt-get install prusa-slicer)")


def _copy_export(source: Path, to: Path) -> Path:
    """The part of an export folder slicing reads: report.json and the print STLs."""
    to.mkdir(parents=True)
    report = json.loads((source / "report.json").read_text())
    for piece in report["pieces"]:
        shutil.copy(source / piece["file"], to / piece["file"])
    shutil.copy(source / "report.json", to / "report.json")
    return to


def _plates(folder: Path, sizes_mm: list[tuple[float, float, float]], mass_g: float) -> Path:
    """An export folder of flat boxes, one piece each (what `fab export` writes, as far as slicing reads)."""
    folder.mkdir(parents=True)
    pieces = []
    for n, size in enumerate(sizes_mm):
        box = trimesh.creation.box(extents=size)
        box.apply_translation([0, 0, size[2] / 2])
        name = f"piece{n}"
        (folder / f"plates_{name}.stl").write_bytes(trimesh.exchange.stl.export_stl(box))
        pieces.append({"name": name, "file": f"plates_{name}.stl", "size_mm": list(size), "needs_support": False})
    (folder / "report.json").write_text(json.dumps(
        {"run": "plates", "pieces": pieces, "simulation": {"mass_kg": mass_g / 1000.0}}))
    return folder


@pytest.fixture(scope="module")
def sleeve(tmp_path_factory):
    folder = _copy_export(SLEEVE, tmp_path_factory.mktemp("slice") / "sleeve")
    return folder, slice_export(folder, "ender3")


def _settings_gcode(profile_name: str) -> dict[str, str]:
    return dict(builtin_profile(profile_name).settings)


def test_a_gcode_header_that_contradicts_its_profile_is_refused():
    """PrusaSlicer falls back to a generic printer when a profile cannot be applied: every field that
    matters is read back, and the message names it with both values, on one line."""
    profile = builtin_profile("ender3")
    settings = _settings_gcode("ender3")
    check_gcode_settings(settings, profile)
    check_gcode_settings({**settings, "nozzle_diameter": "0.40", "temperature": "200.0"}, profile)  # same numbers
    for key, value in (("printer_model", ""), ("bed_shape", "0x0,200x0,200x200,0x200"), ("nozzle_diameter", "0.6"),
                       ("temperature", "215"), ("bed_temperature", "0"), ("filament_type", "PETG"),
                       ("max_print_height", "300"), ("layer_height", "0.3")):
        with pytest.raises(SlicerError) as caught:
            check_gcode_settings({**settings, key: value}, profile)
        message = str(caught.value)
        assert f"{key} {value!r} (the ender3 profile: {settings[key]!r})" in message and "\n" not in message
    with pytest.raises(SlicerError, match="nozzle_diameter 'missing'"):
        check_gcode_settings({k: v for k, v in settings.items() if k != "nozzle_diameter"}, profile)
    with pytest.raises(SlicerError, match="support_material '0'"):
        check_gcode_settings({**settings, "support_material": "0"}, profile, support=True)
    with pytest.raises(SlicerError, match="max_print_height"):
        check_gcode_settings(settings, builtin_profile("ender5"))  # the Ender-5's taller build volume


@needs_prusa
def test_the_two_halves_of_a_sleeve_print_on_one_plate(sleeve):
    folder, sliced = sleeve
    assert len(sliced.jobs) == 1 and set(sliced.jobs[0].pieces) == {"half_pos_y", "half_neg_y"}
    job = sliced.jobs[0]
    assert job.gcode == f"{SLEEVE_RUN}_ender3.gcode" and job.project == "part.3mf"
    text = (folder / job.gcode).read_text()
    toolpath = read_toolpath(text)
    # Both halves side by side on the 220 mm bed: the toolpath covers at least both footprints.
    width_mm, length_mm, _ = json.loads((SLEEVE / "report.json").read_text())["pieces"][0]["size_mm"]
    span = [toolpath.xy_max_mm[k] - toolpath.xy_min_mm[k] for k in (0, 1)]
    assert span[0] * span[1] > 2 * 0.95 * width_mm * length_mm
    assert 0 <= toolpath.xy_min_mm[0] and toolpath.xy_max_mm[0] <= 220
    report = json.loads((folder / "report.json").read_text())
    section = report["slicing"]["ender3"]
    assert section["jobs"][0]["gcode"] == job.gcode and section["plate"] == "one job"
    assert not any("slices" in piece for piece in report["pieces"])  # the per-piece G-code of older reports
    assert not list(folder.glob(".*"))  # no temporary file left


@needs_prusa
def test_the_slice_section_has_the_settings_and_the_grams_against_the_mass_model(sleeve):
    folder, sliced = sleeve
    report = json.loads((folder / "report.json").read_text())
    section = report["slicing"]["ender3"]
    settings = section["settings"]
    assert settings["layer_height_mm"] == 0.2 and settings["perimeters"] == 2 and settings["infill_percent"] == 40
    assert settings["filament_type"] == "PLA" and settings["support"] is False
    assert settings["printer_model"] == "ENDER3" and settings["nozzle_temperature_c"] == 200
    mass = section["mass"]
    assert mass["model_g"] == pytest.approx(report["simulation"]["mass_kg"] * 1000, abs=0.01)
    assert mass["sliced_part_g"] == pytest.approx(sum(j["part_g"] for j in section["jobs"]), abs=0.02)
    assert 0 < mass["sliced_part_g"] <= section["filament_g"]
    off = abs(mass["sliced_part_g"] - mass["model_g"]) / mass["model_g"]
    assert mass["within_tolerance"] == (off <= 0.10)
    assert bool(section["warnings"]) == (not mass["within_tolerance"])
    if section["warnings"]:
        assert f"{mass['sliced_part_g']:.1f} g" in section["warnings"][0] and f"{mass['model_g']:.1f} g" in \
            section["warnings"][0]


@needs_prusa
def test_the_3mf_project_slices_itself_with_the_profile(sleeve, tmp_path):
    folder, _ = sleeve
    gcode = tmp_path / "from_project.gcode"
    done = subprocess.run(["prusa-slicer", "--export-gcode", "--output", str(gcode), str(folder / "part.3mf")],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0 and gcode.is_file(), done.stderr[-2000:]
    text = gcode.read_text()
    check_gcode_settings(read_settings(text), builtin_profile("ender3"))  # no generic printer
    sliced_there = read_toolpath((folder / f"{SLEEVE_RUN}_ender3.gcode").read_text())
    assert read_toolpath(text).feature_mm == pytest.approx(sliced_there.feature_mm, rel=1e-3)


@needs_prusa
def test_pieces_that_do_not_fit_one_bed_are_one_job_each(tmp_path):
    folder = _plates(tmp_path / "wide", [(150, 120, 2), (150, 120, 2)], mass_g=60.0)
    sliced = slice_export(folder, "ender3")
    assert [job.pieces for job in sliced.jobs] == [("piece0",), ("piece1",)]
    assert "do not fit the 220 x 220 mm bed together" in sliced.notes[0]
    assert sorted(p.name for p in folder.glob("*.3mf")) == ["part_piece0.3mf", "part_piece1.3mf"]
    # The Ender-5 Plus's 350 mm bed takes both: one plate, and the earlier printer's files stay its own.
    wide = slice_export(folder, "ender5plus")
    assert len(wide.jobs) == 1 and wide.jobs[0].gcode == "plates_ender5plus.gcode"
    report = json.loads((folder / "report.json").read_text())
    assert [j["gcode"] for j in report["slicing"]["ender3"]["jobs"]] == ["plates_piece0_ender3.gcode",
                                                                         "plates_piece1_ender3.gcode"]
    assert all((folder / j["gcode"]).is_file() for j in report["slicing"]["ender3"]["jobs"])


@needs_prusa
def test_a_gcode_whose_header_contradicts_its_profile_writes_nothing(tmp_path):
    """The real CLI with a PrusaSlicer that writes another bed temperature than the profile's."""
    folder = _plates(tmp_path / "one", [(20, 20, 2)], mass_g=1.0)
    before = {p.name: p.read_bytes() for p in folder.iterdir()}
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    fake = bin_dir / "prusa-slicer"
    tamper = "sed -i 's/^; bed_temperature = 60$/; bed_temperature = 0/'"
    fake.write_text(f"#!/bin/sh\n{shutil.which('prusa-slicer')} \"$@\" || exit $?\n"
                    f"for a in \"$@\"; do case \"$a\" in *.gcode) {tamper} \"$a\";; esac; done\n")
    fake.chmod(0o755)
    env = {**os.environ, "PYTHONPATH": str(REPO), "PATH": f"{bin_dir}{os.pathsep}{os.environ['PATH']}"}
    done = subprocess.run([sys.executable, "-m", "fab.cli", "slice", str(folder), "--printer", "ender3"],
                          capture_output=True, text=True, env=env, timeout=600)
    assert done.returncode == 1 and "Traceback" not in done.stderr, done.stderr
    error = done.stderr.splitlines()[0]
    assert error.startswith("Error: ") and "bed_temperature '0' (the ender3 profile: '60')" in error
    assert {p.name: p.read_bytes() for p in folder.iterdir()} == before  # no G-code, no 3MF, report untouched


def test_an_unknown_printer_or_a_bad_profile_is_one_line(tmp_path):
    folder = _plates(tmp_path / "one", [(20, 20, 2)], mass_g=1.0)
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    for args, words in ((["--printer", "ender9"], "'ender9' is not one of"),
                        (["--profile", str(tmp_path / "none.ini")], "does not exist"),
                        (["--profile", str(folder / "plates_piece0.stl")], "not a text file")):
        done = subprocess.run([sys.executable, "-m", "fab.cli", "slice", str(folder), *args],
                              capture_output=True, text=True, env=env, timeout=600)
        errors = [line for line in done.stderr.splitlines() if line.startswith("Error: ")]
        assert done.returncode != 0 and len(errors) == 1 and words in errors[0], done.stderr
        assert "Traceback" not in done.stderr


@needs_prusa
def test_a_users_own_profile_slices_under_its_own_name(tmp_path):
    folder = _plates(tmp_path / "one", [(20, 20, 2)], mass_g=1.0)
    own = tmp_path / "my_ender.ini"
    own.write_text(builtin_profile("ender3").path.read_text().replace("\ntemperature = 200\n", "\ntemperature = 210\n"))
    sliced = slice_export(folder, profile_file=own)
    assert sliced.key == "profile-my_ender" and sliced.jobs[0].gcode == "plates_piece0_profile-my_ender.gcode"
    section = json.loads((folder / "report.json").read_text())["slicing"]["profile-my_ender"]
    assert section["profile"] == str(own.resolve()) and section["settings"]["nozzle_temperature_c"] == 210
