"""learn.design.mountability: the design step refuses what `fab export` would refuse for the mount or a wall."""

from __future__ import annotations

import numpy as np
import pytest
from fab_helpers import SPACES, TASKS

from fab import mounts
from fab.bodies import params_to_mm
from fab.cad import build_body, build_standing_body
from fab.export import build_and_check
from fab.options import FabOptions, MountDims
from fab.units import m_to_mm, site_to_mm
from learn.design import mountability
from learn.design.design_file import Design
from learn.design.mountability import is_mountable, mount_problem
from learn.design.spaces import get_design_space
from learn.objects.catalogue import load_object

N_DESIGNS = 1000
N_EXPORTS = 12  # per task and design space, with every check of `fab export`
SITES = {task: load_object(task).site for task in TASKS}


def random_params(space: str, n: int, seed: int):
    """`n` designs decoded as the design step decodes a policy's sample: uniform over a little more
    than [-1, 1]^d, so that some entries are clipped onto the range's ends."""
    ds = get_design_space(space)
    rng = np.random.default_rng(seed)
    return [ds.decode(a).params for a in rng.uniform(-1.1, 1.1, (n, ds.dim))]


def _fab_standing_body(params):
    """The solid `fab` stands on a face's flange (body and neck, mm), as `fab export` builds it."""
    body_mm = params_to_mm(params, "face")
    body, _ = build_body(body_mm, "face")
    return build_standing_body(get_design_space(params.space).mount, body, MountDims())[0]


@pytest.mark.parametrize("space", SPACES)
def test_every_design_the_design_step_accepts_fits_its_face(space):
    """N_DESIGNS random designs on each task: where the design step accepts one on a face, `fab` lays
    out its flange (on the solid it builds) on the face. The same designs go to every task."""
    faces = [task for task in TASKS if SITES[task].kind == "face"]
    refused = dict.fromkeys(TASKS, 0)
    for params in random_params(space, N_DESIGNS, seed=10):
        accepted = {task: is_mountable(params, SITES[task]) for task in TASKS}
        refused.update({task: refused[task] + (not ok) for task, ok in accepted.items()})
        if any(accepted[task] for task in faces):
            standing = _fab_standing_body(params)
            for task in faces:
                if accepted[task]:
                    assert mounts.layout_face_mount(standing, site_to_mm(SITES[task]), MountDims()).fits_site, \
                        (task, params)
    if space in ("primitive", "handle"):
        assert refused == dict.fromkeys(TASKS, 0)  # their ranges fit every site by construction


@pytest.mark.parametrize("task", TASKS)
@pytest.mark.parametrize("space", SPACES)
def test_designs_the_design_step_accepts_pass_every_export_check(task, space):
    """A seeded sample with every check of `fab export` (0.03-0.25 s a design): each design the design
    step accepts passes them all."""
    spec = load_object(task)
    for params in random_params(space, N_EXPORTS, seed=20):
        if is_mountable(params, spec.site):
            a = get_design_space(space).encode(params)
            checked, _ = build_and_check(Design(task, "panda", space, tuple(a), params, spec), FabOptions())
            assert checked.passed, (task, space, [c.name for _, c in checked.failures()], a.tolist())


def test_fab_and_the_design_step_lay_the_flange_out_alike():
    """The same footprint from the parameters (sections of hulls) as from the solid (manifold3d slices)."""
    for task in ("box", "drawer"):
        for space in SPACES:
            for params in random_params(space, 40, seed=30):
                site = site_to_mm(SITES[task])
                body_mm = params_to_mm(params, site.kind)
                body, _ = build_body(body_mm, site.kind)
                standing, _ = build_standing_body(get_design_space(params.space).mount, body, MountDims())
                fab_layout = mounts.layout_face_mount(standing, site, MountDims())
                layout = mountability.layout_flange(mountability.face_footprint(params), SITES[task].face_size_m)
                assert layout.fits_site == fab_layout.fits_site
                # Hulls to float32 rounding of manifold3d's vertices; a handle's feet are bounded, not exact.
                tol_mm = 0.1 if space == "handle" else 1e-4
                np.testing.assert_allclose(m_to_mm(layout.pad_lo_m), m_to_mm(fab_layout.pad_lo_m), atol=tol_mm)
                np.testing.assert_allclose(m_to_mm(layout.pad_hi_m), m_to_mm(fab_layout.pad_hi_m), atol=tol_mm)


def test_the_mount_dimensions_are_one_definition():
    assert MountDims().face_mount() == mountability.FACE_MOUNT
    assert FabOptions().min_wall_mm == pytest.approx(m_to_mm(mountability.MIN_WALL_M))


def test_each_wall_rule_refuses_what_fab_finds_too_thin():
    """A design of each kind that the wall rules refuse, and fab's min_wall check on it."""
    cases = []
    for task, space in (("drawer", "mesh"), ("bucket", "mesh_axes")):
        for params in random_params(space, 400, seed=40):
            problem = mount_problem(params, SITES[task])
            if problem is not None and "wall" in problem:
                a = get_design_space(space).encode(params)
                checked, _ = build_and_check(Design(task, "panda", space, tuple(a), params, load_object(task)),
                                             FabOptions())
                if "min_wall" in {c.name for _, c in checked.failures()}:
                    cases.append((task, problem))
                    break
    assert [task for task, _ in cases] == ["drawer", "bucket"], cases
    assert "upright fin" in cases[0][1] and "split on" in cases[1][1]


def test_a_hull_face_nearer_the_split_plane_than_a_wall_is_refused():
    """A bail hull whose edge runs 0.6 mm from the split plane, under a face at 21 deg to it: one half
    keeps a slab thinner than a wall there, though no face crosses the plane at less than 30 deg."""
    a = np.random.default_rng(0).uniform(-1, 1, (200, 39))[188]
    params = get_design_space("mesh_axes").decode(a).params
    assert "split on (y = 0) at 21.0 deg" in mount_problem(params, SITES["bucket"])
    checked, _ = build_and_check(Design("bucket", "panda", "mesh_axes", tuple(a), params, load_object("bucket")),
                                 FabOptions())
    assert {c.name for _, c in checked.failures()} == {"min_wall"}
