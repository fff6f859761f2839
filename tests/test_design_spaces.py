import math

import numpy as np
import pytest

from learn.design_spaces import (
    DESIGN_SPACES,
    DesignError,
    HandleParams,
    PrimitiveParams,
    get_design_space,
    params_from_json,
    params_to_json,
)
from learn.geometry import SITE_KINDS, build_mesh, collision_parts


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
    for name in ("primitive", "handle", "mesh"):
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


@pytest.mark.parametrize("name", ["none", "primitive", "handle"])
def test_the_other_spaces_start_at_their_centre(name):
    space = get_design_space(name)
    assert np.array_equal(space.initial_action(), np.zeros(space.dim))
