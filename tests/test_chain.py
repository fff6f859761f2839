"""The chain design space: a non-convex part, where its parameters put it, on both site kinds."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from learn.design.geometry import ROD_BASE_M, SITE_KINDS, build_mesh, chain_base_m, collision_parts
from learn.design.params import ChainParams, DesignError, params_to_json
from learn.design.spaces import get_design_space, params_from_json

SPACE = get_design_space("chain")
TESSELLATION = 0.0185  # the level-2 icosphere's faces lie up to 1.8 % of the radius inside the sphere


def _actions(n: int, seed: int) -> list[np.ndarray]:
    """The corners, the centre, the start and `n` uniform actions."""
    rng = np.random.default_rng(seed)
    ones = np.ones(SPACE.dim)
    return [-ones, ones, 0 * ones, SPACE.initial_action(), *rng.uniform(-1, 1, (n, SPACE.dim))]


def _centres_radii(params: ChainParams, site_kind: str) -> tuple[np.ndarray, np.ndarray]:
    spheres = np.asarray(params.spheres_xzr_m)
    z = np.concatenate([[0.0], spheres[1:, 1] + chain_base_m(site_kind)])
    return np.stack([spheres[:, 0], np.zeros(len(z)), z], axis=1), spheres[:, 2]


def _true_chain(points: np.ndarray, params: ChainParams, site_kind: str) -> tuple[np.ndarray, np.ndarray]:
    """For each point, min over the links of |p - c(t)| - r(t) (the hull of two balls is the union of
    the balls interpolated between them: < 0 inside, the distance outside; convex in t, so a ternary
    search finds it) and that ball's radius; below the base plane only the first sphere counts."""
    centres, radii = _centres_radii(params, site_kind)
    best_gap, best_r = np.full(len(points), np.inf), np.zeros(len(points))
    for i in range(len(radii) - 1):
        a, b, ra, rb = centres[i], centres[i + 1], radii[i], radii[i + 1]

        def gap(t, a=a, b=b, ra=ra, rb=rb):
            return np.linalg.norm(points - (a + t[:, None] * (b - a)), axis=1) - (ra + t * (rb - ra))

        lo, hi = np.zeros(len(points)), np.ones(len(points))
        for _ in range(60):
            m1, m2 = lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0
            left = gap(m1) < gap(m2)
            hi, lo = np.where(left, m2, hi), np.where(left, lo, m1)
        t = 0.5 * (lo + hi)
        g = gap(t)
        better = g < best_gap
        best_gap[better], best_r[better] = g[better], (ra + t * (rb - ra))[better]
    below = points[:, 2] < chain_base_m(site_kind) - 1e-12
    best_gap[below] = np.linalg.norm(points[below] - centres[0], axis=1) - radii[0]
    best_r[below] = radii[0]
    return best_gap, best_r


@pytest.mark.parametrize("site_kind", SITE_KINDS)
def test_every_action_is_one_connected_volume(site_kind):
    for a in _actions(40, seed=0):
        params = SPACE.decode(a).params
        mesh = build_mesh(params, site_kind)
        assert mesh.is_volume and mesh.body_count == 1, a.tolist()
        assert mesh.extents.max() <= 0.2
        for part in collision_parts(params, site_kind):  # each piece is convex and inside the body
            centre = part.vertices_m.mean(axis=0)
            assert mesh.contains(centre + 0.99 * (part.vertices_m - centre)).all()


@pytest.mark.parametrize("site_kind", SITE_KINDS)
def test_the_chain_is_where_its_parameters_put_it(site_kind):
    base = chain_base_m(site_kind)
    for a in _actions(12, seed=1):
        params = SPACE.decode(a).params
        mesh = build_mesh(params, site_kind)
        points = np.vstack([mesh.vertices, trimesh.sample.sample_surface(mesh, 1000, seed=0)[0]])
        gap, radius = _true_chain(points, params, site_kind)
        cut = np.isclose(points[:, 2], base, rtol=0.0, atol=1e-12)
        assert np.all(gap <= 1e-9)  # never outside the true chain
        assert np.all(gap[~cut] >= -TESSELLATION * radius[~cut])  # on its surface, but for the facets
        centres, radii = _centres_radii(params, site_kind)
        top = np.argmax(centres[:, 2] + radii)
        assert mesh.bounds[1, 2] == pytest.approx(centres[top, 2] + radii[top], abs=TESSELLATION * radii[top])
        if site_kind == "face":
            assert mesh.bounds[0, 2] == 0.0  # the first sphere's foot on the face
        else:  # below the base plane there is only the bead around the rod
            low = mesh.vertices[mesh.vertices[:, 2] < base - 1e-9]
            assert np.all(np.linalg.norm(low - centres[0], axis=1) <= radii[0] + 1e-9)


def test_a_learned_chain_starts_as_an_arch_the_gripper_can_get_under():
    params = SPACE.decode(SPACE.initial_action()).params
    spheres = np.asarray(params.spheres_xzr_m)
    r_arch = SPACE.INITIAL_ARCH_R_M
    np.testing.assert_allclose(np.hypot(spheres[:, 0], spheres[:, 1]), r_arch, atol=1e-12)
    assert spheres[0, 0] == pytest.approx(-r_arch) and spheres[-1, :2] == pytest.approx([r_arch, 0.0])
    mesh = build_mesh(params, "face")
    feet = mesh.section(plane_origin=[0, 0, 1e-4], plane_normal=[0, 0, 1]).to_2D()[0].polygons_full
    assert len(feet) == 2  # it stands on two feet
    bar_bottom_m = spheres[2, 1] - spheres[2, 2]
    under = np.stack([np.zeros(30), np.zeros(30), np.linspace(1e-3, bar_bottom_m - 2e-3, 30)], axis=1)
    assert not mesh.contains(under).any()  # an opening 3 cm high under the bar
    assert mesh.volume < 0.5 * mesh.convex_hull.volume  # not convex: that is the point
    # the centre of the space is a knob: every sphere but the first on the site's normal
    knob = np.asarray(SPACE.default().spheres_xzr_m)
    assert np.all(knob[:, 0] == 0.0) and np.all(knob[1:, 1] == ChainParams.Z_M.decode(0.0))


def test_the_start_spreads_positions_by_a_third_and_radii_fully():
    start, step = SPACE.initial_action(), 0.3 * SPACE.initial_spread()
    moved = np.asarray(SPACE.decode(start + step).params.spheres_xzr_m) - SPACE.decode(start).params.spheres_xzr_m
    np.testing.assert_allclose(moved[1:], [[0.007, 0.004, 0.0012]] * 4, atol=1e-12)
    np.testing.assert_allclose(moved[0], [0.007, 0.0, 0.0009], atol=1e-12)


def test_on_a_rod_the_chain_keeps_clear_of_the_rod_but_for_its_bead():
    params = SPACE.decode(SPACE.initial_action()).params
    mesh = build_mesh(params, "rod")
    x0, _, r0 = params.spheres_xzr_m[0]
    # the rod's axis runs through the bead, and nowhere else through the chain: the arch's far end
    # stands ROD_BASE_M above it
    rod = np.stack([np.linspace(-0.07, 0.07, 141), np.zeros(141), np.zeros(141)], axis=1)
    inside = mesh.contains(rod)
    assert inside[np.abs(rod[:, 0] - x0) < (1.0 - TESSELLATION) * r0].all()
    assert not inside[np.abs(rod[:, 0] - x0) > r0].any()
    far_end = params.spheres_xzr_m[-1]
    assert far_end[1] == 0.0 and mesh.contains([[far_end[0], 0.0, ROD_BASE_M + 1e-4]]).all()


@pytest.mark.parametrize("change, match", [
    (lambda rows: rows[:4], "5 rows"),
    (lambda rows: [rows[0][:2], *rows[1:]], "5 rows"),
    (lambda rows: [[rows[0][0], 0.01, rows[0][2]], *rows[1:]], "sits on the site"),
    (lambda rows: [*rows[:2], [0.0, 0.03, 0.02], *rows[3:]], "sphere 2 r"),
    (lambda rows: [rows[0], [0.09, 0.03, 0.008], *rows[2:]], "sphere 1 x"),
    (lambda rows: [*rows[:4], [0.0, float("nan"), 0.008]], "NaN"),
])
def test_bad_spheres_are_refused(change, match):
    good = params_to_json(SPACE.default())
    with pytest.raises(DesignError, match=match):
        params_from_json({**good, "spheres_xzr_m": change(good["spheres_xzr_m"])})
