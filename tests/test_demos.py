from pathlib import Path

import pytest

from learn.design.params import PrimitiveParams
from learn.design.print_cost import PAPER
from learn.design.spaces import get_design_space
from learn.sim.demos import DEMO_DESIGNS, run_demo
from learn.sim.envs import AdaptationEnv, EnvConfig
from learn.sim.hands import HANDS

REPO = Path(__file__).resolve().parent.parent
SEEDS = range(4)
# Seeds 0-7 (docs/notes/scripted-demonstrations.md): Panda drawer 8/8, box 6/8, bucket 8/8; Barrett 8/8 each.
# Room for one slip.
MIN_WINS = {("drawer", "panda"): 4, ("box", "panda"): 3, ("bucket", "panda"): 3,
            ("drawer", "barrett"): 3, ("box", "barrett"): 3, ("bucket", "barrett"): 3}


@pytest.mark.parametrize("hand", HANDS)
@pytest.mark.parametrize("task", sorted(DEMO_DESIGNS))
def test_scripted_demonstration_succeeds_with_its_adaptation(task, hand):
    space, params = DEMO_DESIGNS[task]
    env = AdaptationEnv(EnvConfig(cost=PAPER, task=task, hand=hand, design_space=space))
    results = [run_demo(env, get_design_space(space).encode(params), seed=s) for s in SEEDS]
    env.close()
    assert sum(r.success for r in results) >= MIN_WINS[task, hand], results


# The three-finger hand can close around the bare bail (3/8 of its bucket scripts succeed), as the paper
# notes the Barrett hand sometimes solves a task without an adaptation; the other five pairs cannot.
@pytest.mark.parametrize("task, hand", [(t, h) for t in sorted(DEMO_DESIGNS) for h in HANDS
                                        if (t, h) != ("bucket", "barrett")])
def test_the_same_script_fails_on_the_bare_object(task, hand):
    env = AdaptationEnv(EnvConfig(cost=PAPER, task=task, hand=hand, design_space="none"))
    results = [run_demo(env, [], seed=s) for s in SEEDS]
    env.close()
    assert not any(r.success for r in results), results


@pytest.mark.parametrize("task, length_m", [("toolbox", 0.02), ("wide_drawer", 0.04)])
def test_an_object_without_a_script_of_its_own_is_demonstrated_from_its_joint(task, length_m):
    """The toolbox lid turned along its hinge's arc, the wide drawer slid along its rail: no code of
    theirs, only object.json (seeds 0-7: the toolbox 8 of 8 with a 16 x 20 mm knob, the wide drawer 8 of
    8 with 16 x 40 mm; a drawer knob shorter than about 40 mm leaves the descending fingers on the front)."""
    from learn.sim.demos import has_demonstration

    assert task not in DEMO_DESIGNS and has_demonstration(task)
    space = get_design_space("primitive")
    env = AdaptationEnv(EnvConfig(task=task, hand="panda", design_space="primitive"))
    action = space.encode(PrimitiveParams(shape="cylinder", width_m=0.016, length_m=length_m))
    results = [run_demo(env, action, seed=s) for s in range(2)]
    env.close()
    assert any(r.success for r in results), results


def test_a_task_judged_by_a_height_has_no_generic_demonstration(tmp_path):
    """The bucket's kind of task (a point's height) has its own script only; a copy of it under another
    name has none, and a demonstration start for it is refused before training."""
    import shutil

    from learn.runs.config import ConfigError, DemoStartConfig, make_config
    from learn.sim.demos import has_demonstration

    folder = tmp_path / "pail"
    shutil.copytree(REPO / "objects" / "bucket", folder)
    assert has_demonstration("bucket") and not has_demonstration(str(folder))
    with pytest.raises(ConfigError, match="scripted demonstration"):
        make_config(str(folder), "panda", "primitive", demo=DemoStartConfig(episodes=8))
