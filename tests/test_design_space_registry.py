"""A design space is one module behind `learn.design.spaces.base.DesignSpace` and one registry entry: a
toy space registered only in this test (a cube knob of one learned side) is decoded, meshed, mounted,
priced, simulated through an episode's design and control steps, and built by `fab.cad`, with no
code of its own anywhere else."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pytest
import trimesh

from fab.cad import build_part
from fab.units import site_to_mm
from learn.design.geometry import ConvexPart, build_mesh, collision_parts
from learn.design.mountability import FACE_MOUNT, Footprint, mount_problem
from learn.design.params import Bounds, DesignError, params_to_json
from learn.design.print_cost import PrintCostConfig
from learn.design.print_estimate import estimate
from learn.design.spaces import DESIGN_SPACES, DesignSpace, get_design_space, params_from_json, space_of
from learn.objects.catalogue import load_object
from learn.sim.demos import grasp_offset_m
from learn.sim.envs import AdaptationEnv, EnvConfig


@dataclass(frozen=True)
class CubeParams:
    """A cube of side `side_m`: on a face standing on it, on a rod centred on the rod."""

    space: ClassVar[str] = "cube"
    SIDE_M: ClassVar[Bounds] = Bounds(0.02, 0.04)

    side_m: float

    def validate(self) -> None:
        if not self.SIDE_M.contains(self.side_m):
            raise DesignError(f"side_m = {self.side_m} is outside [{self.SIDE_M.low}, {self.SIDE_M.high}]")


class CubeSpace(DesignSpace):
    name = "cube"
    dim = 1
    params_type = CubeParams
    print_cost_model = "primitive"  # priced as the primitive's cuboid

    def _decode(self, a):
        return CubeParams(side_m=CubeParams.SIDE_M.decode(a[0]))

    def _encode(self, params):
        return [CubeParams.SIDE_M.encode(params.side_m)]

    def _part(self, params, site_kind):
        z_m = 0.5 * params.side_m if site_kind == "face" else 0.0
        return ConvexPart(kind="box", size_m=(params.side_m,) * 3, xyz_m=(0.0, 0.0, z_m))

    def build_mesh(self, params, site_kind):
        part = self._part(params, site_kind)
        return trimesh.creation.box(extents=part.size_m,
                                    transform=trimesh.transformations.translation_matrix(part.xyz_m))

    def collision_parts(self, params, site_kind):
        return [self._part(params, site_kind)]

    def grasp_offset_m(self, params, site_kind):
        return 0.5 * params.side_m if site_kind == "face" else 0.0

    def face_footprint(self, params, dims=FACE_MOUNT):
        half = np.full(2, 0.5 * params.side_m)
        return Footprint(((-half, half),), -half, half)


@pytest.fixture
def cube_space(monkeypatch):
    """The cube registered for one test: the registry line a new space adds."""
    space = CubeSpace()
    monkeypatch.setitem(DESIGN_SPACES, space.name, space)
    return space


def test_a_registered_space_is_found_by_name_and_by_its_parameters(cube_space):
    params = cube_space.decode([0.0]).params
    assert get_design_space("cube") is cube_space and space_of(params) is cube_space
    assert params == CubeParams(side_m=0.03)
    np.testing.assert_allclose(cube_space.encode(params), [0.0], atol=1e-12)
    assert params_from_json(params_to_json(params)) == params


def test_an_unregistered_space_is_refused():
    with pytest.raises(DesignError, match="unknown design space 'cube'"):
        get_design_space("cube")
    with pytest.raises(DesignError, match="unknown design space 'cube'"):
        params_from_json({"space": "cube", "side_m": 0.03})


def test_the_toy_space_meshes_mounts_and_is_priced_through_the_common_entry_points(cube_space):
    params = CubeParams(side_m=0.03)
    drawer = load_object("drawer").site
    mesh = build_mesh(params, "face")
    assert mesh.is_volume and mesh.bounds[0][2] == pytest.approx(0.0)
    assert np.allclose(mesh.extents, 0.03)
    assert [p.kind for p in collision_parts(params, "rod")] == ["box"]
    assert mount_problem(params, drawer) is None
    assert grasp_offset_m(params, "face") == pytest.approx(0.015)
    assert estimate(params, "face").grams > 0.0


def test_an_environment_resets_and_steps_with_the_toy_space(cube_space):
    env = AdaptationEnv(EnvConfig(task="drawer", hand="panda", design_space="cube", cost=PrintCostConfig()))
    try:
        obs, _ = env.reset(seed=0)
        assert env.action_space["design"].shape == (1,)
        obs, reward, terminated, truncated, info = env.step({"design": np.array([0.5])})
        assert env.params == CubeParams(side_m=0.035) and info["design"] == {"space": "cube", "side_m": 0.035}
        obs, reward, terminated, truncated, info = env.step({"control": np.zeros(7)})
        assert np.all(np.isfinite(obs)) and np.isfinite(reward)
    finally:
        env.close()


@pytest.mark.parametrize("task", ["drawer", "bucket"])
def test_fab_builds_the_toy_space_from_its_simulated_body(cube_space, task):
    site = load_object(task).site
    part = build_part(CubeParams(side_m=0.03), site_to_mm(site), clearance_mm=0.3, min_wall_mm=0.8)
    assert part.design_space == "cube" and part.solid.volume() > 0.03 ** 3 * 1e9 * 0.5
    assert part.mount_info["kind"] == ("flange" if site.kind == "face" else "split sleeve")
