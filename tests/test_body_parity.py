"""Sim-print parity of the body: the part that is printed has the surface the simulation used.

For every design space and both site kinds, the printed body (`fab.cad.build_body`, mm, before the
mount is added) and the simulated body (`learn.design.geometry.build_mesh`, metres) agree within 0.05 mm,
the handle's tessellation is within 2 x CHORD_TOL_M of the true half-torus, and a chain's collision
pieces are its printed body.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from fab_helpers import SPACES, params
from manifold3d import Manifold, OpType

from fab.bodies import params_to_mm
from fab.cad import build_body
from fab.solids import to_trimesh
from fab.units import m_to_mm
from learn.design.geometry import CHORD_TOL_M, SITE_KINDS, build_mesh, collision_parts
from learn.design.spaces import get_design_space

PARITY_MM = 0.05
SAMPLES = 1500


def _designs(space: str):
    """Named points of the space, with a wide cylinder for the primitive (the default is a cuboid)."""
    designs = [(point, params(space, point)) for point in ("default", "min", "max")]
    if space == "primitive":
        designs.append(("widest cylinder", get_design_space(space).decode([-1.0, 1.0, 1.0]).params))
    return designs


def _surface_points(mesh: trimesh.Trimesh, seed: int) -> np.ndarray:
    sampled, _ = trimesh.sample.sample_surface(mesh, SAMPLES, seed=seed)
    return np.vstack([sampled, mesh.vertices])


def surface_distance_mm(a: trimesh.Trimesh, b: trimesh.Trimesh) -> float:
    """Symmetric distance (mm) between two surfaces: the largest gap from sampled points and
    vertices of either to the other surface."""
    a_to_b = trimesh.proximity.closest_point(b, _surface_points(a, 0))[1]
    b_to_a = trimesh.proximity.closest_point(a, _surface_points(b, 1))[1]
    return float(max(a_to_b.max(), b_to_a.max()))


def _bodies_mm(p, site_kind: str) -> tuple[trimesh.Trimesh, trimesh.Trimesh]:
    printed = to_trimesh(build_body(params_to_mm(p, site_kind), site_kind)[0])
    sim = build_mesh(p, site_kind)
    return printed, trimesh.Trimesh(vertices=m_to_mm(sim.vertices), faces=sim.faces, process=False)


@pytest.mark.parametrize("site_kind", SITE_KINDS)
@pytest.mark.parametrize("space", SPACES)
def test_printed_body_is_the_simulated_body(space, site_kind):
    for name, p in _designs(space):
        printed, sim = _bodies_mm(p, site_kind)
        distance = surface_distance_mm(printed, sim)
        assert distance <= PARITY_MM, f"{space} {name} on a {site_kind}: {distance:.4f} mm apart"
        assert printed.volume == pytest.approx(sim.volume, rel=1e-4)


def test_the_distance_sees_a_tenth_of_a_millimetre():
    """The measure itself: a body 0.1 mm larger is reported about 0.1 mm away."""
    p = params("handle", "default")
    printed, sim = _bodies_mm(p, "face")
    grown = sim.copy()
    grown.vertices += 0.1 * grown.vertex_normals
    assert surface_distance_mm(printed, grown) == pytest.approx(0.1, abs=0.01)


@pytest.mark.parametrize("point", ["default", "min", "max"])
def test_handle_is_within_the_chord_tolerance_of_the_true_half_torus(point):
    p = params("handle", point)
    mesh = build_mesh(p, "face")
    r_major, r_minor = p.r_major_m, p.r_minor_m
    points = _surface_points(mesh, 2)
    tube = points[np.hypot(points[:, 0], points[:, 2]) > 0.5 * r_major]  # not the flat end caps
    tube = tube[tube[:, 2] > 1e-9]
    gap_m = np.abs(np.hypot(np.hypot(tube[:, 0], tube[:, 2]) - r_major, tube[:, 1]) - r_minor)
    assert gap_m.max() <= 2.0 * CHORD_TOL_M + 1e-9
    assert gap_m.max() >= 0.25 * CHORD_TOL_M  # the samples do reach between the vertices
    lo, hi = mesh.bounds
    np.testing.assert_allclose(lo, [-r_major - r_minor, -r_minor, 0.0], atol=1e-9)
    np.testing.assert_allclose(hi, [r_major + r_minor, r_minor, r_major + r_minor], atol=1e-9)


@pytest.mark.parametrize("site_kind", SITE_KINDS)
def test_a_chains_collision_pieces_are_its_printed_body(site_kind):
    """The chain's convex pieces in the simulation (learn) and in the export (fab) are one set, and
    their union is the printed body: the simulation collides with the part that is printed."""
    for name, p in _designs("chain") + [("start", params("chain", "start"))]:
        sim_parts = collision_parts(p, site_kind)
        body, fab_parts = build_body(params_to_mm(p, site_kind), site_kind)
        assert len(fab_parts) == len(sim_parts)
        for a, b in zip(sim_parts, fab_parts, strict=True):
            np.testing.assert_array_equal(a.vertices_m, b.vertices_m)
        union = Manifold.batch_boolean([Manifold.hull_points(m_to_mm(part.vertices_m)) for part in sim_parts],
                                       OpType.Add)
        distance = surface_distance_mm(to_trimesh(body), to_trimesh(union))
        assert distance <= PARITY_MM, f"chain {name} on a {site_kind}: {distance:.4f} mm apart"
        assert union.volume() == pytest.approx(body.volume(), rel=1e-9)
