"""CAD stage: every design space x task builds one valid solid where its parameters put it."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from fab_helpers import SPACES, TASKS, params
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fab import solids
from fab.bodies import params_to_mm
from fab.cad import build_part
from fab.errors import CadError
from fab.export import build_and_check
from fab.options import FabOptions, MountDims
from fab.units import SiteMM, m_to_mm, mm_to_m, site_to_mm
from learn.design.design_file import Design
from learn.design.geometry import chain_piece_points
from learn.design.mountability import is_mountable, mount_problem
from learn.design.params import ChainParams, NoneParams
from learn.design.spaces import get_design_space
from learn.objects.catalogue import load_object

TOL_MM = 0.05

def _part(task, space, point, clearance_mm=0.3):
    site = site_to_mm(load_object(task).site)
    return build_part(params(space, point), site, clearance_mm, 0.8, MountDims()), site


def _expected_body_bounds(task, p, site_kind):
    """The body's bounding box (mm) straight from the parameters."""
    b = params_to_mm(p, site_kind)
    if hasattr(b, "shape"):
        w, length = b.width_mm, b.length_mm
        if site_kind == "face":
            return np.array([-w / 2, -w / 2, 0]), np.array([w / 2, w / 2, length])
        return np.array([-length / 2, -w / 2, -w / 2]), np.array([length / 2, w / 2, w / 2])
    if hasattr(b, "r_major_mm"):
        R, r = b.r_major_mm, b.r_minor_mm
        return np.array([-R - r, -r, 0.0]), np.array([R + r, r, R + r])
    if hasattr(b, "spheres_xzr_mm"):  # the links' points, placed by learn.design.geometry
        points = m_to_mm(np.vstack(chain_piece_points(mm_to_m(b.spheres_xzr_mm), site_kind)))
        return points.min(axis=0), points.max(axis=0)
    return b.points_mm.min(axis=0), b.points_mm.max(axis=0)


@pytest.mark.parametrize("point", ["default", "min", "max"])
@pytest.mark.parametrize("space", SPACES)
@pytest.mark.parametrize("task", TASKS)
def test_part_is_one_valid_volume_where_parameters_put_it(task, space, point):
    part, site = _part(task, space, point)
    for piece in part.pieces:
        mesh = solids.to_trimesh(piece.solid)
        assert mesh.is_volume, piece.name
        assert len(piece.solid.decompose()) == 1
    assert len(part.solid.decompose()) == 1
    lo, hi = _expected_body_bounds(task, params(space, point), site.kind)
    body_bb = np.asarray(part.body.bounding_box())
    np.testing.assert_allclose(body_bb[:3], lo, atol=TOL_MM)
    np.testing.assert_allclose(body_bb[3:], hi, atol=TOL_MM)
    bb = np.asarray(part.solid.bounding_box())
    # the mount only adds (to what the clearance cut leaves: a chain's bead is open where the rod runs)
    kept = np.asarray((part.body - part.cut).bounding_box())
    assert np.all(bb[:3] <= kept[:3] + TOL_MM) and np.all(bb[3:] >= kept[3:] - TOL_MM)
    if site.kind == "face":
        assert bb[2] == pytest.approx(0.0, abs=1e-6)  # rests on the face, nothing below it
        assert bb[5] == pytest.approx(hi[2], abs=TOL_MM)  # the top is the body's


def test_rod_channel_is_rod_plus_clearance():
    for clearance in (0.1, 0.3, 0.5):
        part, site = _part("bucket", "primitive", "default", clearance)
        assert part.mount_info["channel_diameter_mm"] == pytest.approx(2 * (site.rod_radius_mm + clearance))
        # The axis of the rod is free inside the channel, and the wall starts right outside it.
        probe_in = solids.cylinder_x(site.rod_radius_mm + clearance - 0.01, 10.0, 32)
        probe_out = solids.cylinder_x(site.rod_radius_mm + clearance + 0.2, 10.0, 32)
        assert (probe_in ^ part.solid).volume() < 1e-6
        assert (probe_out ^ part.solid).volume() > 1.0


def test_rod_halves_close_into_the_assembled_part():
    part, _ = _part("bucket", "handle", "default")
    upper, lower = part.pieces
    assert upper.solid.bounding_box()[1] == pytest.approx(0.0, abs=1e-9)
    assert lower.solid.bounding_box()[4] == pytest.approx(0.0, abs=1e-9)
    pins = part.mount_info["pins_xz_mm"]
    assert len(pins) >= 2 and any(x < 0 for x, _ in pins) and any(x > 0 for x, _ in pins)
    # Each half lost exactly its half of the pin holes.
    assert upper.solid.volume() + lower.solid.volume() < part.solid.volume()


def test_face_flange_has_countersunk_m3_holes_and_fits():
    part, site = _part("box", "primitive", "default")
    info = part.mount_info
    assert len(info["screw_holes_mm"]) >= 2 and info["fits_site"]
    assert info["glue_area_mm2"] > 100.0
    for x, y in info["screw_holes_mm"]:
        through = solids.cylinder_z(3.4 / 2 - 0.02, -1.0, 10.0, 32).translate([x, y, 0])
        assert (through ^ part.solid).volume() < 1e-6  # 3.4 mm clear all the way
        sink = solids.cylinder_z(2.9, 2.95, 3.0, 32).translate([x, y, 0])
        assert (sink ^ part.solid).volume() < 1e-6  # countersunk at the top


def test_none_space_has_nothing_to_print():
    with pytest.raises(CadError, match="nothing to print"):
        build_part(NoneParams(), site_to_mm(load_object("box").site), 0.3, 0.8)


def _failures(task, space, a) -> set[str]:
    """Names of the failed error checks of the design `a` (CadError and MountError propagate)."""
    ds = get_design_space(space)
    design = Design(task, "panda", space, tuple(a), ds.decode(a).params, load_object(task))
    checked, _ = build_and_check(design, FabOptions())
    if checked.passed:
        for piece in checked.pieces:
            assert piece.mesh_mm.is_volume
            assert piece.mesh_mm.bounds[0][2] == pytest.approx(0.0, abs=1e-4)  # on the bed
    return {c.name for _, c in checked.failures()}


def _grid(space):
    """Corners, centre and mid-range points of the design space."""
    dim = get_design_space(space).dim
    if space == "mesh":
        rng = np.random.default_rng(0)
        return [np.zeros(dim), -np.ones(dim), -0.5 * np.ones(dim), *rng.uniform(-0.5, 0.5, (4, dim))]
    if space == "mesh_axes":  # scales up to a third of the range: hulls up to 80 mm, that fit every site
        rng = np.random.default_rng(0)
        start = get_design_space(space).initial_action()
        random = np.hstack([rng.uniform(-0.5, 0.5, (4, 36)), rng.uniform(-1.0, -0.3, (4, 3))])
        return [start, -np.ones(dim), *random]
    if space == "chain":
        rng = np.random.default_rng(0)
        return [get_design_space(space).initial_action(), *_corners(dim), *rng.uniform(-1, 1, (4, dim))]
    values = (-1.0, 0.0, 1.0) if dim == 3 else (-1.0, -0.5, 0.0, 0.5, 1.0)
    points = [np.array(a) for a in itertools.product(values, repeat=dim)]
    return points + [np.array(a) for a in itertools.product((-0.5, 0.5), repeat=dim)] if dim == 3 else points


def params_at(space: str, a: np.ndarray):
    return get_design_space(space).decode(a).params


def _corners(dim: int) -> list[np.ndarray]:
    return [np.zeros(dim), -np.ones(dim), np.ones(dim)]


@pytest.mark.parametrize("space", SPACES)
@pytest.mark.parametrize("task", TASKS)
def test_designs_across_the_space_pass_every_check(task, space):
    for a in _grid(space):
        assert _failures(task, space, a) == set(), (task, space, a.tolist())


@pytest.mark.parametrize("point", [1.0, 0.5])
def test_a_wide_mesh_hull_on_the_box_lid_fails_on_the_flange_only(point):
    a = point * np.ones(get_design_space("mesh").dim)
    assert _failures("box", "mesh", a) == {"fits_site"}
    assert "flange" in mount_problem(get_design_space("mesh").decode(a).params, load_object("box").site)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(task=st.sampled_from(TASKS), space=st.sampled_from(SPACES), seed=st.integers(0, 2**31 - 1))
def test_random_designs_pass_unless_the_design_step_refuses_them(task, space, seed):
    a = np.random.default_rng(seed).uniform(-1, 1, get_design_space(space).dim)
    if is_mountable(get_design_space(space).decode(a).params, load_object(task).site):
        assert _failures(task, space, a) == set(), (task, space, a.tolist())


@pytest.mark.parametrize("task", TASKS)
def test_random_chains_build_and_pass_every_check(task):
    """Every action of the chain space is a design that can be printed and mounted (none is refused:
    benchmarks/chain_designs.py runs a few hundred per task)."""
    for a in np.random.default_rng(7).uniform(-1, 1, (12, get_design_space("chain").dim)):
        assert _failures(task, "chain", a) == set(), (task, a.tolist())


@pytest.mark.parametrize("spheres, body_loops, flange_loops", [
    # an arch whose middle dips onto the flange: three feet, two loops through the flange
    (((-0.055, 0.0, 0.012), (-0.045, 0.05, 0.008), (-0.005, 0.0, 0.008), (0.035, 0.05, 0.008), (0.05, 0.0, 0.008)),
     0, 2),
    # a hook whose tip curls back onto its own first link, clear of the flange: a loop of its own
    (((-0.05, 0.0, 0.012), (-0.04, 0.05, 0.008), (0.02, 0.05, 0.008), (0.03, 0.02, 0.008), (-0.03, 0.03, 0.008)),
     1, 0),
])
def test_a_chain_closing_loops_through_the_flange_or_on_itself_builds(spheres, body_loops, flange_loops):
    a = get_design_space("chain").encode(ChainParams(spheres_xzr_m=spheres))
    part = build_part(params_at("chain", a), site_to_mm(load_object("box").site), 0.3, 0.8, MountDims())
    holes = len(part.mount_info["screw_holes_mm"])
    assert part.body.genus() == body_loops and part.solid.genus() == holes + body_loops + flange_loops
    assert _failures("box", "chain", a) == set()


def test_a_hook_curled_onto_itself_prints_on_a_rod_as_two_halves_with_the_hole():
    spheres = ((-0.05, 0.0, 0.012), (-0.04, 0.05, 0.008), (0.02, 0.05, 0.008), (0.03, 0.02, 0.008),
               (-0.03, 0.03, 0.008))
    a = get_design_space("chain").encode(ChainParams(spheres_xzr_m=spheres))
    part = build_part(params_at("chain", a), site_to_mm(load_object("bucket").site), 0.3, 0.8)
    assert part.solid.genus() == 2 and [piece.solid.genus() for piece in part.pieces] == [1, 1]
    assert _failures("bucket", "chain", a) == set()


def test_a_chain_refuses_a_rod_too_thick_for_its_base_plane():
    p = params("chain", "start")
    with pytest.raises(CadError, match="too close"):
        build_part(p, SiteMM(kind="rod", rod_radius_mm=4.0), 0.3, 0.8, MountDims())
