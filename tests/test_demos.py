import pytest

from learn.demos import DEMO_DESIGNS, run_demo
from learn.design_spaces import get_design_space
from learn.envs import AdaptationEnv, EnvConfig


@pytest.mark.parametrize("task", sorted(DEMO_DESIGNS))
def test_scripted_demonstration_succeeds_with_its_adaptation(task):
    space, params = DEMO_DESIGNS[task]
    env = AdaptationEnv(EnvConfig(task=task, hand="panda", design_space=space))
    results = [run_demo(env, get_design_space(space).encode(params), seed=s) for s in range(2)]
    env.close()
    assert all(r.success for r in results), results


@pytest.mark.parametrize("task", ["drawer", "box"])
def test_the_same_script_fails_on_the_bare_object(task):
    env = AdaptationEnv(EnvConfig(task=task, hand="panda", design_space="none"))
    result = run_demo(env, [], seed=0)
    env.close()
    assert not result.success
