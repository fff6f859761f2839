import pytest

from learn.demos import DEMO_DESIGNS, run_demo
from learn.design_spaces import get_design_space
from learn.envs import AdaptationEnv, EnvConfig

SEEDS = range(4)
# Seeds 0-7 give 8/8 on each (README); leave room for one slip.
MIN_WINS = {"drawer": 4, "box": 3, "bucket": 3}


@pytest.mark.parametrize("task", sorted(DEMO_DESIGNS))
def test_scripted_demonstration_succeeds_with_its_adaptation(task):
    space, params = DEMO_DESIGNS[task]
    env = AdaptationEnv(EnvConfig(task=task, hand="panda", design_space=space))
    results = [run_demo(env, get_design_space(space).encode(params), seed=s) for s in SEEDS]
    env.close()
    assert sum(r.success for r in results) >= MIN_WINS[task], results


@pytest.mark.parametrize("task", sorted(DEMO_DESIGNS))
def test_the_same_script_fails_on_the_bare_object(task):
    env = AdaptationEnv(EnvConfig(task=task, hand="panda", design_space="none"))
    results = [run_demo(env, [], seed=s) for s in SEEDS]
    env.close()
    assert not any(r.success for r in results), results
