"""The adapted URDF's mesh files: the fast OBJ writer writes exactly what trimesh's exporter writes."""

from __future__ import annotations

import numpy as np
import trimesh

from learn.design.geometry import build_mesh, collision_parts
from learn.design.spaces import get_design_space
from learn.sim.adapted_urdf import obj_text


def test_obj_text_is_trimesh_export():
    rng = np.random.default_rng(0)
    meshes = []
    for space in ("primitive", "handle", "mesh"):
        ds = get_design_space(space)
        for site in ("face", "rod"):
            p = ds.decode(rng.uniform(-1, 1, ds.dim)).params
            meshes.append(build_mesh(p, site))
            meshes += [trimesh.Trimesh(vertices=c.vertices_m).convex_hull
                       for c in collision_parts(p, site) if c.kind == "mesh"]
    for mesh in meshes:
        assert obj_text(mesh) == trimesh.exchange.obj.export_obj(mesh, include_normals=False, include_texture=False)
        back = trimesh.load(trimesh.util.wrap_as_stream(obj_text(mesh)), file_type="obj", process=False)
        np.testing.assert_allclose(back.vertices, mesh.vertices, atol=1e-8)
