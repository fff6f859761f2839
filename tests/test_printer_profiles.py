"""The printer profiles `fab slice` loads: the built-in Enders against Creality's published figures,
and a user's own PrusaSlicer .ini (checked before slicing, one-line errors)."""

from __future__ import annotations

import subprocess

import pytest
from fab_helpers import HAS_PRUSA

from fab.options import PRINTERS
from fab.printer_profiles import ProfileError, builtin_names, builtin_profile, read_profile

# Creality's published build volumes (mm) and whether the stock machine probes its bed.
CREALITY = {
    "ender3": ((220, 220, 250), False),
    "ender3v2": ((220, 220, 250), False),
    "ender3s1": ((220, 220, 270), True),
    "ender5": ((220, 220, 300), False),
    "ender5plus": ((350, 350, 400), True),
}
# What the part is printed with, whichever the printer: the simulation's mass model assumes these.
SHARED = ("nozzle_diameter", "filament_diameter", "filament_type", "filament_density", "layer_height",
          "first_layer_height", "perimeters", "top_solid_layers", "bottom_solid_layers", "fill_density",
          "fill_pattern", "extrusion_width", "temperature", "first_layer_temperature", "bed_temperature",
          "first_layer_bed_temperature", "support_material", "support_material_threshold")


def test_the_builtin_profiles_are_the_five_enders():
    assert builtin_names() == sorted(CREALITY)
    assert {name: p.build_volume_mm for name, p in PRINTERS.items()} == {
        name: tuple(float(v) for v in volume) for name, (volume, _) in CREALITY.items()}


@pytest.mark.parametrize("name", sorted(CREALITY))
def test_a_profile_names_its_printer_sources_and_probe(name):
    profile = builtin_profile(name)
    volume, probes = CREALITY[name]
    assert profile.build_volume_mm == tuple(float(v) for v in volume)
    assert profile.settings["printer_model"] == name.upper()  # PrusaSlicer's Creality bundle's model ids
    assert f"{volume[0]} x {volume[1]} x {volume[2]} mm" in profile.description
    head = profile.path.read_text().split("\n", 12)[:12]
    assert any(line.startswith("# Sources:") for line in head), "the sources are named at the top"
    start = profile.settings["start_gcode"].split("\\n")
    assert ("G29" in start or "M420 S1" in start) == probes
    assert start.index("G28") < (start.index("G29") if probes else len(start))  # probe after homing


def test_every_profile_prints_the_part_alike():
    reference = builtin_profile("ender3").settings
    for name in builtin_names():
        settings = builtin_profile(name).settings
        assert {k: settings[k] for k in SHARED} == {k: reference[k] for k in SHARED}, name


@pytest.mark.skipif(not HAS_PRUSA, reason="prusa-slicer is not installed (apt-get install prusa-slicer)")
@pytest.mark.parametrize("name", sorted(CREALITY))
def test_prusaslicer_reads_every_profile_as_written(name, tmp_path):
    profile = builtin_profile(name)
    saved = tmp_path / "saved.ini"
    subprocess.run(["prusa-slicer", "--load", str(profile.path), "--save", str(saved)], capture_output=True,
                   check=True, timeout=120)
    resolved = read_profile(saved).settings
    for key in ("printer_model", "bed_shape", "max_print_height", "start_gcode", "retract_length"):
        assert resolved[key] == profile.settings[key], key


def test_a_users_profile_is_checked_before_slicing(tmp_path):
    own = tmp_path / "my_ender.ini"
    own.write_text("# exported from PrusaSlicer\nbed_shape = 0x0,230x0,230x230,0x230\nnozzle_diameter = 0.6\n"
                   "max_print_height = 260\n")
    profile = read_profile(own)
    assert profile.name == "my_ender" and profile.build_volume_mm == (230.0, 230.0, 260.0) and not profile.builtin
    cases = {
        tmp_path / "nope.ini": "does not exist",
        tmp_path / "binary.ini": "not a text file",
        tmp_path / "bundle.ini": "config bundle",
        tmp_path / "nobed.ini": "has no bed_shape",
        tmp_path / "badbed.ini": "bed_shape",
    }
    (tmp_path / "binary.ini").write_bytes(b"\x00\x01\xffbed_shape")
    (tmp_path / "bundle.ini").write_text("[printer:Mine]\nbed_shape = 0x0,1x0,1x1\nnozzle_diameter = 0.4\n")
    (tmp_path / "nobed.ini").write_text("nozzle_diameter = 0.4\nlayer_height = 0.2\n")
    (tmp_path / "badbed.ini").write_text("bed_shape = big\nnozzle_diameter = 0.4\n")
    for path, words in cases.items():
        with pytest.raises(ProfileError, match=words) as caught:
            read_profile(path)
        assert "\n" not in str(caught.value)
    with pytest.raises(ProfileError, match="unknown printer 'ender9'"):
        builtin_profile("ender9")
