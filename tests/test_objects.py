import math
import re
from pathlib import Path

import pytest

from learn.object_kit.build_barrett import write_barrett
from learn.object_kit.build_builtin import BUILDERS, write_object
from learn.object_kit.build_examples import EXAMPLES, write_example
from learn.objects.catalogue import TASKS, load_object
from learn.sim import bullet_records as bullet
from learn.sim.simulator import Sim

REPO = Path(__file__).resolve().parent.parent


NUMBER = re.compile(r"-?\d+\.?\d*(?:[eE][-+]?\d+)?")


def assert_same_up_to_rounding(fresh: str, committed: str, hint: str) -> None:
    """The generator's text and the committed one are the same, numbers equal to 1e-12 relative:
    trigonometry differs in the last bit between machines (numpy's SIMD paths), and the committed
    file, not a regenerated one, is what every run simulated."""
    assert NUMBER.split(fresh) == NUMBER.split(committed), hint
    pairs = zip(NUMBER.findall(fresh), NUMBER.findall(committed), strict=True)
    assert all(math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=1e-15) for a, b in pairs), hint


def test_committed_assets_match_their_generators(tmp_path):
    for name in BUILDERS:
        fresh = write_object(name, tmp_path)
        committed = REPO / "objects" / name / f"{name}.urdf"
        hint = f"run python -m learn.object_kit.build_builtin ({name})"
        assert_same_up_to_rounding(fresh.read_text(), committed.read_text(), hint)
        assert_same_up_to_rounding((tmp_path / name / "object.json").read_text(),
                                   (REPO / "objects" / name / "object.json").read_text(), hint)
    for name in EXAMPLES:
        fresh = write_example(name, tmp_path)
        hint = f"run python -m learn.object_kit.build_examples ({name})"
        assert_same_up_to_rounding(fresh.read_text(), (REPO / "objects" / name / f"{name}.urdf").read_text(), hint)
        assert_same_up_to_rounding((tmp_path / name / "object.json").read_text(),
                                   (REPO / "objects" / name / "object.json").read_text(), hint)
    barrett = (REPO / "objects/barrett/barrett_hand.urdf").read_text()
    assert_same_up_to_rounding(write_barrett(tmp_path).read_text(), barrett, "run python -m learn.object_kit.build_barrett")


@pytest.mark.parametrize("task", TASKS + tuple(EXAMPLES))
def test_objects_load_in_pybullet_and_name_their_site(task):
    spec = load_object(task)
    sim = Sim()
    body = sim.p.loadURDF(str(spec.urdf_path), useFixedBase=spec.fixed_base)
    assert spec.attach_link in bullet.link_names(sim.p, body)
    assert spec.site.kind in ("face", "rod")
    assert spec.state.target > 0
    sim.close()


def test_unknown_task_names_the_choices():
    from learn.objects.catalogue import ObjectError
    with pytest.raises(ObjectError, match="choose one of"):
        load_object("fridge")


def test_bucket_bail_is_nine_straight_pieces_outside_its_arc_with_the_apex_on_it():
    import numpy as np
    from scipy.spatial.transform import Rotation

    from learn.object_kit.build_builtin import BucketDims, build_bucket

    dims = BucketDims()
    (body, bail), _, _ = build_bucket(dims)
    pieces = [part for part in bail.parts if part.collide]
    assert len(pieces) == 9  # the collision cost of the bucket is mostly bail pieces against the wall
    assert sum(part.collide for part in body.parts) == 21
    radii = []
    for part in pieces:
        axis = Rotation.from_euler("xyz", part.rpy).apply([0.0, 0.0, 1.0])
        core = part.size[1] / 2 - dims.wire_radius_m  # the wire-radius overlap at each end aside
        for s in np.linspace(-core, core, 21):
            radii.append(np.linalg.norm((np.asarray(part.xyz) + s * axis)[1:]))
    # Never inside the arc (a chord would meet the wall early), at most 3 mm outside it.
    assert min(radii) >= dims.bail_radius_m - 1e-9
    assert max(radii) <= dims.bail_radius_m + 0.003
    apex = [part for part in pieces if abs(part.xyz[1]) < 1e-9]
    assert len(apex) == 1 and apex[0].xyz[2] == pytest.approx(dims.bail_radius_m)  # the site is on the wire


def test_bucket_loads_with_its_collision_shapes():
    spec = load_object("bucket")
    sim = Sim()
    body = sim.p.loadURDF(str(spec.urdf_path), flags=sim.p.URDF_USE_SELF_COLLISION)
    shapes = [len(sim.p.getCollisionShapeData(body, link)) for link in range(-1, sim.p.getNumJoints(body))]
    assert shapes == [21, 9]
    sim.close()


def test_link_inertia_is_trimesh_mass_properties_of_the_parts():
    """The closed-form inertia the URDFs hold is that of trimesh's analytic primitives (the mass spread
    over the colliding parts by volume, moved to the link's centre of mass by the parallel-axis theorem)."""
    import numpy as np
    import trimesh

    from learn.object_kit.build_barrett import build_barrett
    from learn.object_kit.build_builtin import link_inertial

    compose = trimesh.transformations.compose_matrix
    links = [link for build, dims in BUILDERS.values() for link in build(dims())[0]] + build_barrett()[0]
    for link in links:
        parts = [p for p in link.parts if p.collide] or link.parts
        solids = [trimesh.primitives.Box(extents=p.size, transform=compose(translate=p.xyz, angles=p.rpy))
                  if p.kind == "box" else
                  trimesh.primitives.Cylinder(radius=p.size[0], height=p.size[1],
                                              transform=compose(translate=p.xyz, angles=p.rpy))
                  for p in parts]
        volumes = np.array([s.volume for s in solids])
        masses = link.mass_kg * volumes / volumes.sum()
        com = sum(m * s.center_mass for m, s in zip(masses, solids, strict=True)) / link.mass_kg
        inertia = np.zeros((3, 3))
        for m, s in zip(masses, solids, strict=True):
            shift = np.eye(4)
            shift[:3, 3] = s.center_mass - com
            inertia += trimesh.inertia.transform_inertia(shift, s.moment_inertia * m / s.volume, parallel_axis=True,
                                                         mass=m)
        closed_com, closed_inertia = link_inertial(link)
        np.testing.assert_allclose(closed_com, com, atol=1e-15, err_msg=link.name)
        np.testing.assert_allclose(closed_inertia, inertia, rtol=1e-12, atol=1e-15 * np.abs(inertia).max(),
                                   err_msg=link.name)


def _user_copy(tmp_path, name="drawer", edit=None):
    """A user's object folder: a copy of a built-in one, its object.json edited by `edit`."""
    import json
    import shutil

    folder = tmp_path / f"my_{name}"
    shutil.copytree(REPO / "objects" / name, folder)
    meta = json.loads((folder / "object.json").read_text())
    if edit is not None:
        edit(meta)
    (folder / "object.json").write_text(json.dumps(meta))
    return folder


def test_an_object_folder_loads_by_its_path_like_the_builtin_one(tmp_path):
    folder = _user_copy(tmp_path)
    mine, builtin = load_object(str(folder)), load_object("drawer")
    assert mine.urdf_path == folder.resolve() / "drawer.urdf"
    assert (mine.site, mine.state, mine.layout, mine.moving_joints) == (builtin.site, builtin.state, builtin.layout,
                                                                         builtin.moving_joints)
    assert mine.moving_joints == ("drawer_slide",)


def _set(path, value):
    def edit(meta):
        table = meta
        for key in path[:-1]:
            table = table[key]
        if value is None:
            del table[path[-1]]
        else:
            table[path[-1]] = value
    return edit


@pytest.mark.parametrize("path, value, message", [
    (("attach_link",), "handle", r"attach_link 'handle' is not a link of the URDF; it has \['cabinet', 'drawer'"),
    (("state", "joint"), "hinge", r"state.joint 'hinge' is not a moving joint of the URDF; it has \['drawer_slide'\]"),
    (("state", "target"), 0.5, r"state.target 0.5 is outside the joint's limits \[0, 0.3\]"),
    (("state", "target"), -0.1, r"state.target -0.1 must be > 0"),
    (("state", "tolerance"), "small", r"state.tolerance must be a finite number"),
    (("site", "kind"), "knob", r"site.kind must be one of \['face', 'rod'\]"),
    (("site", "face_size_m"), [0.1], r"site.face_size_m must be a list of 2 finite numbers"),
    (("layout",), None, r"layout is missing"),
    (("layout", "ee_start_xyzw"), [0, 0, 0, 2], r"layout.ee_start_xyzw must be a unit quaternion"),
    (("urdf",), "../drawer/drawer.urdf", r"urdf '../drawer/drawer.urdf' leads outside the folder"),
    (("urdf",), "missing.urdf", r"missing.urdf does not load"),
    (("name",), "my-drawer", r"name 'my-drawer' must be letters, digits and underscores"),
    (("fixed_base",), "yes", r"fixed_base must be true or false"),
])
def test_a_hand_edited_object_folder_gets_a_one_line_error_naming_the_field(tmp_path, path, value, message):
    from learn.objects.catalogue import ObjectError

    folder = _user_copy(tmp_path, edit=_set(path, value))
    with pytest.raises(ObjectError, match=message) as caught:
        load_object(str(folder))
    assert "\n" not in str(caught.value)


def test_a_folder_that_is_not_an_object_says_what_it_lacks(tmp_path):
    from learn.objects.catalogue import ObjectError

    with pytest.raises(ObjectError, match="has no object.json"):
        load_object(str(tmp_path))
    with pytest.raises(ObjectError, match="does not exist"):
        load_object(str(tmp_path / "nothing"))
    (tmp_path / "object.json").write_text("{not json")
    with pytest.raises(ObjectError, match="not a readable object description"):
        load_object(str(tmp_path))


def test_every_command_that_names_an_object_refuses_a_broken_folder_in_one_line(tmp_path):
    from click.testing import CliRunner

    from learn.cli.main import main

    folder = _user_copy(tmp_path, edit=_set(("state", "target"), 0.9))
    for args in (["train", "--object", str(folder), "--steps", "64", "--out", str(tmp_path / "run")],
                 ["render", "--object", str(folder), "--out", str(tmp_path / "x.png")],
                 ["demo", "--object", str(folder)]):
        result = CliRunner().invoke(main, args)
        assert result.exit_code == 1, (args, result.output)
        assert "state.target 0.9 is outside the joint's limits" in result.output and "Traceback" not in result.output
    assert not (tmp_path / "run").exists() and not (tmp_path / "x.png").exists()
    both = CliRunner().invoke(main, ["render", "--task", "box", "--object", str(folder), "--out", str(tmp_path / "x.png")])
    assert both.exit_code == 2 and "name the object once" in both.output


def test_a_builtin_folder_named_by_its_path_is_the_builtin_object():
    from learn.objects.catalogue import task_name

    assert task_name(REPO / "objects" / "drawer") == "drawer"


def test_a_design_of_an_object_folder_names_the_folder_so_its_run_evaluates_and_exports(tmp_path):
    from learn.design.design_file import design_from_json, design_to_json
    from learn.design.spaces import get_design_space

    folder = str(_user_copy(tmp_path))
    params = get_design_space("primitive").decode([0.0] * get_design_space("primitive").dim).params
    data = design_to_json(folder, "panda", params)
    design = design_from_json(data)
    assert design.task == folder == data["task"]  # as config.json names it, not the object's name 'drawer'
