import math

import numpy as np
import pytest

from learn.design.geometry import SITE_KINDS, build_mesh, collision_parts
from learn.design.params import (
    ICOSPHERE_HALF_WIDTH,
    DesignError,
    HandleParams,
    MeshAxesParams,
    PrimitiveParams,
    params_to_json,
)
from learn.design.spaces import DESIGN_SPACES, get_design_space, params_from_json


@pytest.mark.parametrize("name", sorted(DESIGN_SPACES))
@pytest.mark.parametrize("site", SITE_KINDS)
def test_random_designs_give_watertight_meshes_within_printable_size(name, site):
    space = get_design_space(name)
    rng = np.random.default_rng(1)
    for _ in range(25):
        params = space.decode(rng.uniform(-1, 1, space.dim)).params
        mesh = build_mesh(params, site)
        if name == "none":
            assert mesh is None and collision_parts(params, site) == []
            continue
        assert mesh.is_volume
        assert mesh.extents.max() <= 0.2 + 1e-9
        assert len(collision_parts(params, site)) >= 1


def test_face_parts_stand_on_the_face():
    for name in ("primitive", "handle", "mesh", "mesh_axes", "chain"):
        space = get_design_space(name)
        for a in (-np.ones(space.dim), np.ones(space.dim), np.zeros(space.dim)):
            assert build_mesh(space.decode(a).params, "face").bounds[0, 2] == pytest.approx(0.0, abs=1e-9)


def test_decode_maps_the_ends_of_the_range_to_the_bounds():
    space = get_design_space("handle")
    low = space.decode([-1, -1]).params
    high = space.decode([1, 1]).params
    assert low == HandleParams(HandleParams.R_MAJOR_M.low, HandleParams.R_MINOR_M.low)
    assert high == HandleParams(HandleParams.R_MAJOR_M.high, HandleParams.R_MINOR_M.high)


def test_primitive_shape_switches_on_the_sign_of_the_first_entry():
    space = get_design_space("primitive")
    assert space.decode([-0.1, 0, 0]).params.shape == "cylinder"
    assert space.decode([0.1, 0, 0]).params.shape == "cuboid"


def test_out_of_range_values_are_clipped_and_reported():
    result = get_design_space("handle").decode([3.0, -0.5])
    assert result.clipped_indices == (0,)
    assert result.params.r_major_m == pytest.approx(HandleParams.R_MAJOR_M.high)


@pytest.mark.parametrize("bad", [[math.nan, 0.0], [0.0, math.inf]])
def test_nan_is_refused(bad):
    with pytest.raises(DesignError, match="NaN"):
        get_design_space("handle").decode(bad)


def test_wrong_length_and_unknown_names_name_the_valid_choices():
    with pytest.raises(DesignError, match="takes 37 values"):
        get_design_space("mesh").decode([0.0, 0.0])
    with pytest.raises(DesignError, match="choose one of"):
        get_design_space("sphere")


@pytest.mark.parametrize("name", sorted(DESIGN_SPACES))
def test_json_round_trip_and_encode_inverts_decode(name):
    space = get_design_space(name)
    action = np.random.default_rng(3).uniform(-1, 1, space.dim)
    params = space.decode(action).params
    assert params_from_json(params_to_json(params)) == params
    if name == "primitive":  # the shape entry encodes to +-0.5, the sizes exactly
        again = space.decode(space.encode(params)).params
        assert again.shape == params.shape
        assert (again.width_m, again.length_m) == pytest.approx((params.width_m, params.length_m))
    elif name != "none":
        np.testing.assert_allclose(space.encode(params), action, atol=1e-12)


def test_loading_refuses_unknown_keys_and_out_of_range_values():
    with pytest.raises(DesignError, match="unknown"):
        params_from_json({"space": "handle", "r_major_m": 0.05, "r_minor_m": 0.008, "colour": "red"})
    with pytest.raises(DesignError, match="outside"):
        params_from_json({"space": "primitive", "shape": "cuboid", "width_m": 0.5, "length_m": 0.05})
    with pytest.raises(DesignError):
        PrimitiveParams("sphere", 0.03, 0.05).validate()


def test_a_learned_mesh_starts_as_the_undeformed_icosphere_the_panda_can_close_on():
    space = get_design_space("mesh")
    start = space.decode(space.initial_action()).params
    assert np.all(np.asarray(start.deltas) == 0.0)
    extents = build_mesh(start, "face").extents
    assert extents == pytest.approx([space.INITIAL_WIDTH_M] * 3, rel=1e-9)
    # the centre of the scale's range would be 64 mm across: most of the Panda's 80 mm opening
    assert build_mesh(space.default(), "face").extents.max() > 0.06 > 0.04 == space.INITIAL_WIDTH_M


def test_mesh_axes_starts_as_the_papers_icosphere_set_into_a_face():
    space, paper = get_design_space("mesh_axes"), get_design_space("mesh")
    ours, theirs = space.decode(space.initial_action()).params, paper.decode(paper.initial_action()).params
    assert np.allclose(build_mesh(ours, "rod").vertices, build_mesh(theirs, "rod").vertices)
    _assert_set_into_the_face(build_mesh(ours, "face"), build_mesh(theirs, "face"))


def _assert_set_into_the_face(ours, hull):
    """`ours` is `hull` (standing on its lowest point) cut at a quarter of its height and lowered onto z = 0."""
    depth = MeshAxesParams.SET_IN_FRACTION * hull.extents[2]
    cut = hull.slice_plane([0, 0, depth], [0, 0, 1], cap=True)
    assert ours.is_volume and ours.bounds[0, 2] == 0.0
    assert ours.extents[2] == pytest.approx(hull.extents[2] - depth)
    assert ours.volume == pytest.approx(cut.volume, rel=1e-9)
    base = ours.vertices[ours.vertices[:, 2] == 0.0]
    assert len(base) >= 3 and np.ptp(base[:, :2], axis=0).min() > 0.5 * hull.extents[:2].min()  # a flat base


def test_mesh_axes_stretches_each_axis_and_equal_scales_are_the_papers_mesh():
    space, paper = get_design_space("mesh_axes"), get_design_space("mesh")
    rng = np.random.default_rng(3)
    for a in rng.uniform(-1, 1, (5, 37)):
        p = paper.decode(a).params
        same = space.decode(np.concatenate([a[:36], [MeshAxesParams.SCALE_AXIS_M.encode(p.scale_m)] * 3])).params
        assert np.allclose(build_mesh(same, "rod").vertices, build_mesh(p, "rod").vertices)
        _assert_set_into_the_face(build_mesh(same, "face"), build_mesh(p, "face"))
    # a fin: long along x, thin along y, tall along z
    fin = space.decode(np.concatenate([np.zeros(36), [1.0, -1.0, 1.0]])).params
    extents = build_mesh(fin, "rod").extents
    assert extents[0] == pytest.approx(extents[2]) and extents[0] > 5 * extents[1]
    assert extents[1] == pytest.approx(2 * ICOSPHERE_HALF_WIDTH * MeshAxesParams.SCALE_AXIS_M.low)


def test_mesh_axes_refuses_a_bad_scale():
    space = get_design_space("mesh_axes")
    good = params_to_json(space.default())
    for bad, match in (([0.02, 0.02], "3 numbers"), ([0.02, 0.02, 0.5], "scale_xyz_m z"),
                       ([0.02, float("nan"), 0.02], "finite"), (0.02, "list of 3")):
        with pytest.raises(DesignError, match=match):
            params_from_json({**good, "scale_xyz_m": bad})


@pytest.mark.parametrize("name", ["mesh", "mesh_axes"])
def test_a_mesh_starts_with_a_size_spread_like_the_simple_spaces(name):
    """One unit of std 0.3 times the spread factors varies the start's size by about 15 %, vertices by 3 %."""
    space = get_design_space(name)
    start, spread = space.initial_action(), 0.3 * space.initial_spread()
    size = build_mesh(space.decode(start).params, "rod").extents[0]
    grown = start.copy()
    grown[36:] += spread[36:]
    assert build_mesh(space.decode(grown).params, "rod").extents[0] / size == pytest.approx(1.15, abs=0.02)
    assert spread[:36] * (MeshAxesParams.DELTA.high - MeshAxesParams.DELTA.low) / 2 == pytest.approx(0.03)


@pytest.mark.parametrize("name", ["none", "primitive", "handle"])
def test_the_other_spaces_start_at_their_centre(name):
    space = get_design_space(name)
    assert np.array_equal(space.initial_action(), np.zeros(space.dim))
    assert np.array_equal(space.initial_spread(), np.ones(space.dim))
