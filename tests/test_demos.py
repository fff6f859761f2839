import pytest

from learn.demos import DEMO_DESIGNS, run_demo
from learn.design_spaces import get_design_space
from learn.envs import AdaptationEnv, EnvConfig
from learn.hands import HANDS
from learn.print_cost import PAPER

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
