"""`learn object init` and `learn object check` through click's CliRunner: the built-in drawer and box made
again from their URDFs, portable folders with meshes, every refused input, and folders edited into ones the
robot cannot use."""

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import trimesh
from click.testing import CliRunner
from PIL import Image

from learn.cli.main import main
from learn.object_kit.check import check_object
from learn.object_kit.layout import default_layout
from learn.object_kit.new_folder import plan_object
from learn.object_kit.site import FACE_MARGIN_M
from learn.sim.envs import DOWN_FINGERS_X, DOWN_FINGERS_Y

REPO = Path(__file__).resolve().parent.parent
DRAWER = REPO / "objects" / "drawer"
BOX = REPO / "objects" / "box"
DRAWER_INIT = ("--link", "drawer", "--face", "-x", "--joint", "drawer_slide", "--target", "0.15")
BOX_INIT = ("--link", "lid", "--face", "+z", "--joint", "lid_hinge", "--target", "1.5")


def learn(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


def init(urdf, out, *args):
    return learn("object", "init", urdf, "--out", out, *args)


def assert_refused(result, *phrases):
    assert result.exit_code == 1, result.output
    message = result.output.strip().splitlines()[-1]
    assert message.startswith("Error: ") and len(result.output.strip().splitlines()) == 1, result.output
    for phrase in phrases:
        assert phrase in message, message


def assert_nothing_written(folder: Path, out: Path):
    assert not out.exists()
    assert [p.name for p in folder.iterdir() if p.name.startswith(".")] == []  # no temporary folder left


def edited(folder: Path, change) -> Path:
    meta = json.loads((folder / "object.json").read_text())
    change(meta)
    (folder / "object.json").write_text(json.dumps(meta))
    return folder


@pytest.fixture(scope="module")
def drawer_folder(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("made") / "my_drawer"
    result = init(DRAWER / "drawer.urdf", out, *DRAWER_INIT)
    assert result.exit_code == 0, result.output
    return out


def test_init_makes_the_drawer_again(drawer_folder):
    made = json.loads((drawer_folder / "object.json").read_text())
    committed = json.loads((DRAWER / "object.json").read_text())
    assert made["name"] == "my_drawer" and made["urdf"] == "drawer.urdf" and made["fixed_base"] is True
    assert made["attach_link"] == committed["attach_link"]
    for key in ("xyz_m", "rpy_rad"):
        assert np.allclose(made["attach_frame"][key], committed["attach_frame"][key], atol=1e-9)
    assert made["site"]["kind"] == "face"
    assert np.allclose(made["site"]["face_size_m"], np.asarray(committed["site"]["face_size_m"]) - 2 * FACE_MARGIN_M)
    assert {k: made["state"][k] for k in ("kind", "joint", "target", "unit")} == \
        {k: committed["state"][k] for k in ("kind", "joint", "target", "unit")}
    assert made["state"]["tolerance"] == pytest.approx(0.0075)  # 5 % of 0.15 m
    layout = made["layout"]
    assert layout["object_yaw_rad"] == committed["layout"]["object_yaw_rad"] == 0.0
    assert np.allclose(layout["ee_start_xyzw"], committed["layout"]["ee_start_xyzw"])
    assert np.allclose(layout["ee_start_xyzw"], DOWN_FINGERS_Y)
    # the front (the site) travels from 0.65 to 0.50 m ahead of the robot: centred at 0.575 m
    assert layout["object_xyz_m"] == pytest.approx([0.85, 0.0, 0.0])
    assert layout["ee_start_m"] == pytest.approx([0.55, 0.0, 0.40])  # 0.10 m out of the front, 0.12 m above


def test_the_drawer_folder_is_portable_and_passes_check(drawer_folder, tmp_path):
    moved = tmp_path / "elsewhere"
    shutil.copytree(drawer_folder, moved)
    result = learn("object", "check", moved)
    assert result.exit_code == 0, result.output
    for check in ("joint range", "joint moves", "site in workspace", "reach site at start", "reach site at target"):
        assert any(line.startswith(check) and line.rstrip().endswith("ok") for line in result.output.splitlines()), \
            result.output
    assert "every check passed" in result.output
    assert Image.open(moved / "check.png").size[0] > Image.open(moved / "check.png").size[1]  # two panels


def test_the_box_lid_opens_upward_and_passes_check(tmp_path):
    # lid_hinge turns about +y and the lid reaches toward -x from it: a positive angle lifts its front
    out = tmp_path / "lid"
    result = init(BOX / "box.urdf", out, *BOX_INIT)
    assert result.exit_code == 0, result.output
    made = json.loads((out / "object.json").read_text())
    assert np.allclose(made["attach_frame"]["rpy_rad"], [0.0, 0.0, np.pi / 2])
    assert np.allclose(made["attach_frame"]["xyz_m"], [-0.075, 0.0, 0.01])  # the lid's top, centred
    assert np.allclose(made["site"]["face_size_m"], [0.19, 0.14])
    assert made["state"]["unit"] == "rad" and made["state"]["tolerance"] == pytest.approx(0.075)
    # the box's own start orientation (the fingers close across a handle's bar on the lid)
    committed = json.loads((BOX / "object.json").read_text())
    assert np.allclose(made["layout"]["ee_start_xyzw"], committed["layout"]["ee_start_xyzw"])
    assert np.allclose(made["layout"]["ee_start_xyzw"], DOWN_FINGERS_X)
    result = learn("object", "check", out)
    assert result.exit_code == 0, result.output
    assert (out / "check.png").is_file()


def write_cabinet_with_a_mesh_door(folder: Path) -> Path:
    """A cabinet whose door (a mesh in another folder) turns on a hinge whose axis opens it toward negative
    angles: the URDF a user might bring."""
    assets = folder / "assets"
    assets.mkdir(parents=True)
    door = trimesh.creation.box(extents=(0.02, 0.30, 0.40))
    door.apply_translation((0.0, 0.15, 0.0))  # the hinge at the door's edge
    door.export(assets / "door.obj")
    urdf_dir = folder / "urdf"
    urdf_dir.mkdir()
    (urdf_dir / "cabinet.urdf").write_text(f"""<?xml version="1.0"?>
<robot name="cabinet">
  <link name="body">
    <inertial><mass value="10"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><origin xyz="0.2 0 0.25"/><geometry><box size="0.36 0.34 0.5"/></geometry></collision>
    <visual><origin xyz="0.2 0 0.25"/><geometry><box size="0.36 0.34 0.5"/></geometry></visual>
  </link>
  <link name="door">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><mesh filename="../assets/door.obj"/></geometry></collision>
    <visual><geometry><mesh filename="{assets / 'door.obj'}"/></geometry></visual>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="body"/><child link="door"/>
    <origin xyz="0.0 -0.15 0.25"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.6" upper="0" effort="20" velocity="2"/>
  </joint>
</robot>
""")
    return urdf_dir / "cabinet.urdf"


def test_a_mesh_door_opening_toward_negative_angles(tmp_path):
    urdf = write_cabinet_with_a_mesh_door(tmp_path / "src")
    out = tmp_path / "door"
    door = ("--link", "door", "--face", "-x", "--joint", "hinge")
    assert_refused(init(urdf, out, *door, "--target", "-1.2"), "below the start position 0", "--flip-axis")
    assert_nothing_written(tmp_path, out)
    result = init(urdf, out, *door, "--target", "1.2", "--flip-axis")
    assert result.exit_code == 0, result.output
    assert "reversed in the copied URDF" in result.output
    text = (out / "cabinet.urdf").read_text()
    assert 'filename="meshes/door.obj"' in text and "../assets" not in text and str(tmp_path) not in text
    assert sorted(p.name for p in (out / "meshes").iterdir()) == ["door.obj"]  # both names, one file
    assert 'xyz="0.0 0.0 1.0"' in text and 'lower="0.0" upper="1.6"' in text
    made = json.loads((out / "object.json").read_text())
    assert made["state"]["target"] == 1.2 and np.allclose(made["site"]["face_size_m"], [0.29, 0.39])
    shutil.rmtree(tmp_path / "src")  # the folder needs nothing outside it
    # The checks on the bare object (their own simulator); the picture's environment samples the link's
    # collision geometry, boxes and cylinders only until mesh links land there.
    report = check_object(out)
    assert report.failures == (), report.rows


def test_the_default_layout_turns_a_side_face_to_the_robot_and_lifts_a_low_site():
    # a face whose normal is the object's +y, 2 cm above the floor, moving out along +y by 0.1 m
    frame = np.eye(4)
    frame[:3, :3] = np.column_stack([(-1.0, 0.0, 0.0), (0.0, 0.0, 1.0), (0.0, 1.0, 0.0)])
    poses = np.repeat(frame[None], 5, axis=0)
    poses[:, :3, 3] = np.column_stack([np.zeros(5), np.linspace(0.2, 0.3, 5), np.full(5, 0.02)])
    layout = default_layout(poses, "face", "+y", lowest_m=0.0)
    assert layout["object_yaw_rad"] == pytest.approx(np.pi / 2)  # the normal turns to world -x
    assert layout["object_xyz_m"] == pytest.approx([0.825, 0.0, 0.06])  # path 0.625 .. 0.525 ahead, site at 8 cm
    assert layout["ee_start_m"] == pytest.approx([0.525, 0.0, 0.20])  # 0.10 out of the face, 0.12 above it
    assert np.allclose(layout["ee_start_xyzw"], DOWN_FINGERS_Y)


BAR_URDF = """<?xml version="1.0"?>
<robot name="toolbox">
  <link name="box">
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.2 0.3 0.2"/></geometry></collision>
  </link>
  <link name="bar">
    <collision><origin xyz="0 0 0.06" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.006" length="0.16"/>
    </geometry></collision>
  </link>
  <joint name="swing" type="revolute">
    <parent link="box"/><child link="bar"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="5" velocity="2"/>
  </joint>
</robot>
"""


def test_a_rod_site_runs_along_the_rod(tmp_path):
    urdf = tmp_path / "toolbox.urdf"
    urdf.write_text(BAR_URDF)
    plan = plan_object(urdf, "toolbox", "bar", None, "swing", 1.0)
    assert plan.meta["site"] == {"kind": "rod", "rod_radius_m": pytest.approx(0.006), "rod_axis": "x"}
    assert np.allclose(plan.meta["attach_frame"]["xyz_m"], [0.0, 0.0, 0.06], atol=1e-6)
    assert np.allclose(plan.meta["attach_frame"]["rpy_rad"], [0.0, 0.0, np.pi / 2])  # x along the link's y
    assert plan.meta["layout"]["object_yaw_rad"] == 0.0  # the bar already runs across the reach
    assert np.allclose(plan.meta["layout"]["ee_start_xyzw"], DOWN_FINGERS_X)  # the fingers close across it
    assert plan.notes == ("links without <inertial>, which PyBullet gives 1 kg: bar",)  # the fixed base's is moot
    # the bucket's bail is an arch: the centre of its bounds is off the wire
    assert_refused(init(REPO / "objects/bucket/bucket.urdf", tmp_path / "bail", "--link", "bail", "--rod",
                        "--joint", "bail_pivot", "--target", "1.0"), "off its geometry")


@pytest.mark.parametrize("case", ["missing", "not xml", "not a robot", "link", "joint", "fixed", "continuous",
                                  "beyond limits", "negative", "small face", "missing mesh", "not empty"])
def test_init_refuses_bad_input_and_writes_nothing(tmp_path, case):
    out = tmp_path / "out"
    drawer_text = (DRAWER / "drawer.urdf").read_text()
    urdf = tmp_path / "object.urdf"
    args = DRAWER_INIT
    urdf.write_text(drawer_text)
    phrases: tuple[str, ...]
    if case == "missing":
        urdf.unlink()
        phrases = ("does not exist",)
    elif case == "not xml":
        urdf.write_text(drawer_text[:200])
        phrases = ("does not parse",)
    elif case == "not a robot":
        urdf.write_text("<sdf version='1.6'/>")
        phrases = ("does not parse", "<sdf>")
    elif case == "link":
        args = ("--link", "drawr", *DRAWER_INIT[2:])
        phrases = ("--link 'drawr' is not a link", "it has: cabinet, drawer")
    elif case == "joint":
        args = (*DRAWER_INIT[:4], "--joint", "slide", "--target", "0.15")
        phrases = ("--joint 'slide' is not a joint", "drawer_slide")
    elif case == "fixed":
        urdf.write_text(drawer_text.replace('type="prismatic"', 'type="fixed"'))
        phrases = ("--joint 'drawer_slide' is fixed",)
    elif case == "continuous":
        urdf = BOX / "box.urdf"
        urdf_text = urdf.read_text().replace('type="revolute"', 'type="continuous"')
        urdf = tmp_path / "box.urdf"
        urdf.write_text(urdf_text)
        args = BOX_INIT
        phrases = ("--joint 'lid_hinge' is continuous", "no limits")
    elif case == "beyond limits":
        args = (*DRAWER_INIT[:-1], "0.5")
        phrases = ("--target 0.5 m is outside the limits", "[0, 0.3]")
    elif case == "negative":
        args = (*DRAWER_INIT[:-1], "-0.1")
        phrases = ("--target -0.1 m is below the start position 0", "--flip-axis")
    elif case == "small face":
        urdf.write_text((BOX / "box.urdf").read_text())
        args = ("--link", "lid", "--face", "+x", *BOX_INIT[4:])  # the lid's 10 mm thick edge
        phrases = ("--face +x", "too small for the smallest design", "190 x 0 mm")
    elif case == "missing mesh":
        urdf.write_text(drawer_text.replace('<box size="0.02 0.415 0.125" />', '<mesh filename="front.obj" />', 1))
        phrases = ("mesh file 'front.obj' is missing",)
    else:
        out.mkdir()
        (out / "keep.txt").write_text("mine")
        phrases = ("exists and is not empty", "--force")
    result = init(urdf, out, *args)
    assert_refused(result, *phrases)
    if case == "not empty":
        assert [p.name for p in out.iterdir()] == ["keep.txt"]
        assert init(urdf, out, *args, "--force").exit_code == 0
        assert sorted(p.name for p in out.iterdir()) == ["object.json", "object.urdf"]
        return
    assert_nothing_written(tmp_path, out)


def test_check_takes_a_folder():
    assert_refused(learn("object", "check", "no_such_folder"), "is not a folder")


@pytest.mark.parametrize("case", ["target beyond limits", "out of reach", "not json", "covered face"])
def test_check_refuses_a_folder_edited_into_an_unusable_one(drawer_folder, tmp_path, case):
    folder = tmp_path / "edited"
    shutil.copytree(drawer_folder, folder)
    if case == "covered face":  # the drawer's back, inside the cabinet: a face, but nothing reaches it
        assert init(DRAWER / "drawer.urdf", folder, *DRAWER_INIT[:2], "--face", "+x", *DRAWER_INIT[4:],
                    "--force").exit_code == 0
        phrases = ("site at the start", "link cabinet: the face is covered")
    elif case == "target beyond limits":
        edited(folder, lambda meta: meta["state"].update(target=0.45))
        phrases = ("state.target", "outside the joint's limits")
    elif case == "out of reach":
        edited(folder, lambda meta: meta["layout"].update(object_xyz_m=[1.35, 0.0, 0.0], ee_start_m=[0.6, 0.0, 0.4]))
        phrases = ("outside the workspace", "beyond its reach")
    else:
        (folder / "object.json").write_text("{")
        phrases = ("object.json", "JSON")
    result = learn("object", "check", folder)
    assert result.exit_code == 1, result.output
    message = result.output.strip().splitlines()[-1]
    for phrase in phrases:
        assert phrase in message, message


@pytest.mark.parametrize("name", ["drawer", "box", "wide_drawer", "toolbox", "lever"])
def test_every_committed_joint_object_passes_its_own_check(name):
    """The example objects are what a user copies: their layout must let the Panda reach the site at the
    start and at the target (the toolbox's first layout left the opened lid's site out of reach)."""
    found = check_object(REPO / "objects" / name)
    assert not found.failures, [(r.check, r.value) for r in found.failures]
