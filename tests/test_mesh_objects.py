"""Objects whose links are meshes (as PartNet-Mobility's are): the test cabinet of
tests/data/objects/build_mesh_cabinet.py loads, its adapted URDF written into another folder carries
copies of its meshes, the reward's surface points lie on its meshes, and a missing mesh is a one-line
ObjectError. The built-in objects (boxes and cylinders only) are written as they always were."""

from __future__ import annotations

import importlib.util
import json
import shutil
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import trimesh

from learn.common.folder_files import check_urdf_meshes, is_inside
from learn.design.geometry import build_mesh, collision_parts
from learn.design.spaces import get_design_space
from learn.objects.catalogue import TASKS, ObjectError, ObjectSpec, load_object, pose_matrix
from learn.sim import bullet_records as bullet
from learn.sim.adapted_urdf import Adaptation, PrintedMass, write_adapted_urdf, write_moved_adaptation
from learn.sim.envs import link_surface_points
from learn.sim.simulator import Sim

REPO = Path(__file__).resolve().parent.parent
DATA = REPO / "tests" / "data" / "objects"
CABINET = DATA / "mesh_cabinet"


def _builder():
    spec = importlib.util.spec_from_file_location("build_mesh_cabinet", DATA / "build_mesh_cabinet.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up while the file runs
    spec.loader.exec_module(module)
    return module


def cabinet_spec(folder: Path = CABINET) -> ObjectSpec:
    """The cabinet as `load_object` reads any object folder."""
    return load_object(str(folder))


def default_adaptation(spec: ObjectSpec) -> Adaptation:
    """The primitive space's middle design, as the environment builds it."""
    space = get_design_space("primitive")
    params = space.decode(np.zeros(space.dim)).params
    mesh = build_mesh(params, spec.site.kind)
    return Adaptation(mesh, tuple(collision_parts(params, spec.site.kind)), PrintedMass().solid_fraction(mesh))


def mesh_names(urdf_path: Path) -> list[str]:
    return [m.get("filename") for m in ET.parse(urdf_path).getroot().iter("mesh")]


def test_the_committed_cabinet_is_its_generators_and_small(tmp_path):
    _builder().write_mesh_cabinet(tmp_path)
    fresh = tmp_path / "mesh_cabinet"
    names = sorted(p.relative_to(fresh) for p in fresh.rglob("*") if p.is_file())
    assert names == sorted(p.relative_to(CABINET) for p in CABINET.rglob("*") if p.is_file())
    for name in names:
        assert (fresh / name).read_bytes() == (CABINET / name).read_bytes(), \
            f"run python tests/data/objects/build_mesh_cabinet.py ({name})"
    assert sum((CABINET / name).stat().st_size for name in names) < 60_000
    urdf_meshes = mesh_names(CABINET / "mesh_cabinet.urdf")
    assert urdf_meshes and all(name.startswith("meshes/") and name.endswith(".obj") for name in urdf_meshes)


def test_the_cabinet_loads_in_pybullet_with_a_hinged_mesh_door():
    spec = cabinet_spec()
    sim = Sim()
    try:
        p = sim.p
        body = p.loadURDF(str(spec.urdf_path), useFixedBase=spec.fixed_base, flags=p.URDF_USE_INERTIA_FROM_FILE)
        door = bullet.link_names(p, body)[spec.attach_link]
        hinge = bullet.joint_info(p, body, bullet.joint_names(p, body)[spec.state.joint])
        assert hinge.type == p.JOINT_REVOLUTE and np.allclose(hinge.axis, (0, 0, 1))
        assert [s[2] for s in p.getCollisionShapeData(body, door)] == [p.GEOM_MESH]
        assert len(p.getCollisionShapeData(body, -1)) == 5
        lo, hi = (np.asarray(v) for v in p.getAABB(body, -1))
        np.testing.assert_allclose(hi - lo, (0.35, 0.40, 0.45), atol=0.01)  # the mm door mesh scaled to metres
        lo, hi = (np.asarray(v) for v in p.getAABB(body, door))
        np.testing.assert_allclose(hi - lo, (0.018, 0.396, 0.444), atol=0.01)
    finally:
        sim.close()


def test_the_adapted_cabinet_written_elsewhere_carries_copies_of_its_meshes(tmp_path):
    spec = cabinet_spec()
    out = tmp_path / "elsewhere" / "sim"
    urdf = write_adapted_urdf(spec, default_adaptation(spec), out / "object_adapted.urdf", out / "meshes")
    meshes = check_urdf_meshes(urdf, ObjectError)  # every mesh named inside the folder
    assert all(is_inside(out, m) and m.is_file() for m in meshes)
    originals = set(mesh_names(spec.urdf_path))
    assert originals.isdisjoint(mesh_names(urdf))
    copies = [m for m in meshes if m.name.startswith("object_")]
    assert len(copies) == len(originals) * 2  # each piece's visual and collision
    assert {m.read_bytes() for m in copies} == {(CABINET / name).read_bytes() for name in originals}
    door = ET.parse(urdf).getroot().find("link[@name='door']/collision/geometry/mesh")
    assert door.get("scale") == "0.001 0.001 0.001"
    files = sorted((out / "meshes").iterdir())
    write_adapted_urdf(spec, default_adaptation(spec), out / "again.urdf", out / "meshes")
    assert sorted((out / "meshes").iterdir()) == files  # copied once per folder

    sim = Sim()
    try:
        p = sim.p
        body = p.loadURDF(str(urdf), useFixedBase=True, flags=p.URDF_USE_INERTIA_FROM_FILE)
        links = bullet.link_names(p, body)
        assert {"door", "adaptation"} <= set(links)
        shapes = p.getCollisionShapeData(body, links["door"])
        assert [Path(s[4].decode()).resolve().parent for s in shapes] == [(out / "meshes").resolve()]
        lo, hi = (np.asarray(v) for v in p.getAABB(body, links["door"]))
        np.testing.assert_allclose(hi - lo, (0.018, 0.396, 0.444), atol=0.01)
    finally:
        sim.close()


def test_an_export_of_the_cabinet_is_self_contained_and_its_moved_mounts_load(tmp_path):
    """`fab export`'s sim/ folder passes `fab verify`'s check that every mesh is inside it, and the
    mount-error copies that verification writes in a scratch folder still find the object's meshes."""
    from fab.cad import build_part
    from fab.export import write_simulation
    from fab.options import FabOptions
    from fab.units import site_to_mm
    from fab.verify import exported_adaptation

    spec = cabinet_spec()
    space = get_design_space("primitive")
    options = FabOptions()
    part = build_part(space.decode(np.zeros(space.dim)).params, site_to_mm(spec.site), options.clearance_mm,
                      options.min_wall_mm)
    folder = tmp_path / "printouts" / "cabinet"
    write_simulation(folder, spec, part, options, use_coacd=False)
    exported = exported_adaptation(folder)
    moved = write_moved_adaptation(exported.urdf_path, tmp_path / "scratch" / "mount_0.urdf",
                                   pose_matrix((0.002, 0.0, 0.0), (0.0, 0.0, 0.0)))
    sim = Sim()
    try:
        for urdf in (exported.urdf_path, moved):
            body = sim.p.loadURDF(str(urdf), useFixedBase=True, flags=sim.p.URDF_USE_INERTIA_FROM_FILE)
            door = bullet.link_names(sim.p, body)["door"]
            shapes = sim.p.getCollisionShapeData(body, door)
            assert [Path(s[4].decode()).resolve().parent for s in shapes] == [(folder / "sim" / "meshes").resolve()]
    finally:
        sim.close()


def test_a_missing_mesh_is_an_object_error_naming_the_urdf_and_the_file(tmp_path):
    folder = tmp_path / "mesh_cabinet"
    shutil.copytree(CABINET, folder)
    (folder / "meshes" / "door_mm.obj").unlink()
    spec = cabinet_spec(folder)
    for write in (lambda: write_adapted_urdf(spec, default_adaptation(spec), tmp_path / "out" / "o.urdf"),
                  lambda: link_surface_points(spec, "door", 10)):
        with pytest.raises(ObjectError) as caught:
            write()
        message = str(caught.value)
        assert "door_mm.obj" in message and str(spec.urdf_path) in message and "\n" not in message


def test_a_mesh_outside_the_object_folder_is_refused(tmp_path):
    folder = tmp_path / "mesh_cabinet"
    shutil.copytree(CABINET, folder)
    urdf = folder / "mesh_cabinet.urdf"
    shutil.copy(folder / "meshes" / "door_mm.obj", tmp_path / "door_mm.obj")
    urdf.write_text(urdf.read_text().replace("meshes/door_mm.obj", "../door_mm.obj"))
    with pytest.raises(ObjectError, match="outside the folder"):
        link_surface_points(cabinet_spec(folder), "door", 10)


def test_surface_points_of_the_mesh_door_lie_on_its_slab():
    """The door's OBJ is in millimetres, scaled and placed by its collision origin: the points must
    be on the slab x in [-0.018, 0], y in [0.002, 0.398], z in [-0.222, 0.222] (door frame)."""
    points = link_surface_points(cabinet_spec(), "door", 400, seed=0)
    centre, half = np.array([-0.009, 0.2, 0.0]), np.array([0.009, 0.198, 0.222])
    ratio = np.abs(points - centre) / half
    assert points.shape == (400, 3)
    assert np.all(ratio <= 1 + 1e-9) and np.allclose(ratio.max(axis=1), 1.0)  # inside, and on a face
    assert np.ptp(points, axis=0) == pytest.approx(2 * half, abs=0.02)  # spread over the whole slab


def test_surface_points_of_a_sphere_and_of_a_turned_stl(tmp_path):
    """A sphere, and an STL rod (along its own z, 10 x 10 x 100 mm, scale 0.001) turned by its origin
    to lie along the link's x: the points lie on each."""
    rod = trimesh.creation.box(extents=(10.0, 10.0, 100.0))
    (tmp_path / "rod.stl").write_bytes(trimesh.exchange.stl.export_stl(rod))
    urdf = tmp_path / "toy.urdf"
    urdf.write_text(
        '<robot name="toy"><link name="ball"><collision><origin xyz="0.1 0 0.2"/>'
        '<geometry><sphere radius="0.05"/></geometry></collision></link>'
        '<link name="rod"><collision><origin xyz="0 0 0.3" rpy="0 1.5707963267948966 0"/>'
        '<geometry><mesh filename="rod.stl" scale="0.001 0.001 0.001"/></geometry></collision></link></robot>')
    spec = cabinet_spec()
    toy = ObjectSpec(**{**vars(spec), "urdf_path": urdf, "attach_link": "ball"})
    distances = np.linalg.norm(link_surface_points(toy, "ball", 200) - (0.1, 0.0, 0.2), axis=1)
    assert np.all((distances > 0.05 * 0.98) & (distances <= 0.05 + 1e-9))
    points = link_surface_points(toy, "rod", 200)
    ratio = np.abs(points - (0.0, 0.0, 0.3)) / (0.05, 0.005, 0.005)
    assert np.all(ratio <= 1 + 1e-6) and np.allclose(ratio.max(axis=1), 1.0)


@pytest.mark.parametrize("task", TASKS)
def test_a_builtin_object_is_written_as_its_committed_urdf(task, tmp_path):
    """No meshes, nothing copied: the object part of every adapted URDF is the bytes it always was."""
    spec = load_object(task)
    written = write_adapted_urdf(spec, None, tmp_path / "sim" / "object.urdf", tmp_path / "sim" / "meshes")
    assert written.read_bytes() == spec.urdf_path.read_bytes()
    assert not any((tmp_path / "sim" / "meshes").iterdir())


def test_a_mesh_urdf_goes_through_init_check_train_eval_and_export_from_the_command_line(tmp_path):
    """A user with only the cabinet's URDF and meshes: `learn object init`, `learn object check`, then
    `learn train --object DIR` (2k steps), `learn eval` and `fab export` read the run: no code of the
    object's own, no scripted demonstration."""
    from click.testing import CliRunner

    from fab.cli import main as fab_main
    from learn.cli.main import main as learn_main

    folder = tmp_path / "cabinet"
    init = ["object", "init", str(CABINET / "mesh_cabinet.urdf"), "--out", str(folder), "--link", "door",
            "--face", "-x", "--joint", "door_hinge", "--target", "1.0"]
    made = CliRunner().invoke(learn_main, init)
    assert made.exit_code == 0, made.output
    assert len(list((folder / "meshes").iterdir())) == 6  # the URDF's meshes travel with the folder
    checked = CliRunner().invoke(learn_main, ["object", "check", str(folder)])
    assert checked.exit_code == 0 and "every check passed" in checked.output, checked.output
    run = tmp_path / "run"
    trained = CliRunner().invoke(learn_main, ["train", "--object", str(folder), "--steps", "2000", "--num-envs", "1",
                                              "--seed", "0", "--out", str(run)])
    assert trained.exit_code == 0, trained.output
    config = json.loads((run / "config.json").read_text())
    assert config["env"]["task"] == str(folder.resolve())
    assert json.loads((run / "design.json").read_text())["task"] == config["env"]["task"]
    evaluated = CliRunner().invoke(learn_main, ["eval", "--run", str(run), "--episodes", "2"])
    assert evaluated.exit_code == 0, evaluated.output
    assert json.loads((run / "eval.json").read_text())["episodes"] == 2
    exported = CliRunner().invoke(fab_main, ["export", "--run", str(run), "--out", str(tmp_path / "exports"),
                                             "--no-verify", "--force"])
    assert exported.exit_code == 0, exported.output
    urdf = tmp_path / "exports" / "run" / "sim" / "object_adapted.urdf"
    meshes = check_urdf_meshes(urdf, AssertionError)  # the cabinet's meshes travel with the export
    assert len(meshes) >= 6 and all(m.is_file() for m in meshes)
    assert list((tmp_path / "exports" / "run").glob("*_part.stl"))
