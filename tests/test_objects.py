from pathlib import Path

import pytest

from learn.objects import TASKS, load_object
from learn.sim import Sim
from objects.build_barrett import write_barrett
from objects.build_objects import BUILDERS, write_object

REPO = Path(__file__).resolve().parent.parent


def test_committed_assets_match_their_generators(tmp_path):
    for name in BUILDERS:
        fresh = write_object(name, tmp_path)
        committed = REPO / "objects" / name / f"{name}.urdf"
        assert fresh.read_text() == committed.read_text(), f"run python -m objects.build_objects ({name})"
        assert (tmp_path / name / "object.json").read_text() == (REPO / "objects" / name / "object.json").read_text()
    assert write_barrett(tmp_path).read_text() == (REPO / "objects/barrett/barrett_hand.urdf").read_text()


@pytest.mark.parametrize("task", TASKS)
def test_objects_load_in_pybullet_and_name_their_site(task):
    spec = load_object(task)
    sim = Sim()
    body = sim.p.loadURDF(str(spec.urdf_path), useFixedBase=spec.fixed_base)
    links = [sim.p.getJointInfo(body, j)[12].decode() for j in range(sim.p.getNumJoints(body))]
    assert spec.attach_link in links
    assert spec.site.kind in ("face", "rod")
    assert spec.state.target > 0
    sim.close()


def test_unknown_task_names_the_choices():
    from learn.objects import ObjectError
    with pytest.raises(ObjectError, match="choose one of"):
        load_object("fridge")
