"""Printability checks and orientation on meshes whose answer is known."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from fab import orient, printability
from fab.options import PRINTERS, FabOptions


def _checks(mesh, **kw):
    report = printability.check_piece("t", mesh, FabOptions(**kw))
    return {c.name: c for c in report.checks}, report


def _box(extents, centre=(0, 0, 0)):
    return trimesh.creation.box(
        extents=extents,
        transform=trimesh.transformations.translation_matrix(np.asarray(centre) + [0, 0, extents[2] / 2]),
    )


def test_cube_passes_everything():
    checks, report = _checks(_box((20, 20, 20)))
    assert report.passed and not report.needs_support
    assert checks["min_wall"].value == pytest.approx(20.0, rel=1e-3)
    assert checks["volume"].value == pytest.approx(8000.0)


def test_thin_plate_fails_min_wall_with_its_location():
    checks, report = _checks(_box((30, 30, 0.5)))
    assert not checks["min_wall"].passed and checks["min_wall"].value == pytest.approx(0.5, rel=1e-3)
    assert "thinner" in checks["min_wall"].where
    assert not report.passed and "min_wall" in {c.name for c in report.failures()}


def test_larger_nozzle_raises_the_wall_limit():
    checks, _ = _checks(_box((30, 30, 1.0)), nozzle_mm=0.6)
    assert checks["min_wall"].limit == pytest.approx(1.2) and not checks["min_wall"].passed


def test_two_shells_and_open_and_flipped_meshes_fail():
    two = trimesh.util.concatenate([_box((10, 10, 10)), _box((10, 10, 10), (30, 0, 0))])
    assert not _checks(two)[0]["one_shell"].passed
    open_mesh = _box((10, 10, 10))
    open_mesh = trimesh.Trimesh(open_mesh.vertices, open_mesh.faces[1:], process=False)
    checks, report = _checks(open_mesh)
    assert not checks["watertight"].passed and not checks["manifold"].passed and not report.passed
    flipped = _box((10, 10, 10))
    faces = flipped.faces.copy()
    faces[0] = faces[0][::-1]
    assert not _checks(trimesh.Trimesh(flipped.vertices, faces, process=False))[0]["winding"].passed


def test_build_volume_per_printer():
    tall = _box((20, 20, 280))
    assert not _checks(tall, printer=PRINTERS["ender3"])[0]["build_volume"].passed
    assert _checks(tall, printer=PRINTERS["ender5"])[0]["build_volume"].passed


def test_overhang_and_bridge_of_a_table():
    top = _box((40, 40, 3), (0, 0, 20))
    legs = [_box((4, 4, 20), (x, y, 0)) for x in (-18, 18) for y in (-18, 18)]
    table = trimesh.boolean.union([top] + legs, engine="manifold")
    checks, report = _checks(table)
    assert not checks["overhang"].passed and checks["overhang"].severity == "warning"
    # The span is the flat region's narrower extent: an upper bound of the true 32 mm between legs.
    assert 32.0 <= checks["bridges"].value <= 40.0 and not checks["bridges"].passed
    assert report.passed and report.needs_support  # printable, with support


def test_thin_pin_fails_min_feature():
    pin = trimesh.creation.cylinder(radius=0.15, height=5.0, sections=16)
    base = _box((10, 10, 2))
    pin.apply_translation([0, 0, 4.5])
    part = trimesh.boolean.union([base, pin], engine="manifold")
    checks, _ = _checks(part)
    assert not checks["min_feature"].passed and checks["min_feature"].value < 0.4


def test_orientation_lays_an_upright_plate_flat_and_on_z0():
    plate = _box((60, 4, 40))
    chosen = orient.choose_orientation(plate)
    placed = orient.apply_orientation(plate, chosen)
    size = placed.bounds[1] - placed.bounds[0]
    assert size[2] == pytest.approx(4.0)
    assert placed.bounds[0][2] == pytest.approx(0.0, abs=1e-9)
    np.testing.assert_allclose(placed.bounds.mean(axis=0)[:2], 0.0, atol=1e-9)
    assert chosen.bed_contact_area_mm2 == pytest.approx(60 * 40)


def test_mount_bed_face_overrides_the_score():
    plate = _box((60, 4, 40))
    chosen = orient.choose_orientation(plate, bed_normal=(0, 0, -1))
    assert chosen.down == (0.0, 0.0, -1.0) and chosen.reason.startswith("the mount")
