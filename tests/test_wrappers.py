"""learn.gym.wrappers: one Box action over the dual MDP, for Gymnasium's and Stable-Baselines3's tools."""

from __future__ import annotations

import subprocess
import sys
from functools import partial
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import learn  # noqa: F401  registers the ids
from learn.design.mountability import MountabilityError
from learn.design.print_cost import PAPER, PrintCostConfig
from learn.gym.wrappers import FixedDesignEnv, FlatActionEnv
from learn.runs.config import PPOConfig

REPO = Path(__file__).resolve().parent.parent
BOX = "RobotAdaptations/Box-Panda-v0"
UNMOUNTABLE = np.ones(37)  # a mesh hull wider than the box lid (tests/test_envs.py)


def make(design_space="handle", **kwargs):
    """The box with the paper's free design step (the practical objective refuses every handle)."""
    return gym.make(BOX, design_space=design_space, **{"cost": PAPER, **kwargs})


@pytest.mark.parametrize("wrap", [partial(FixedDesignEnv, design=[0.0, 0.0]), FixedDesignEnv, FlatActionEnv],
                         ids=["fixed", "uniform", "flat"])
def test_the_wrappers_pass_gymnasiums_checker_rendering_included(wrap):
    env = wrap(make(render_mode="rgb_array"))
    assert isinstance(env.action_space, gym.spaces.Box)
    check_env(env)
    env.close()


@pytest.mark.parametrize("wrap", [partial(FixedDesignEnv, design=[0.0, 0.0]), FlatActionEnv], ids=["fixed", "flat"])
def test_the_wrappers_pass_stable_baselines3s_checker(wrap):
    sb3_checker = pytest.importorskip("stable_baselines3.common.env_checker")
    env = wrap(make())
    sb3_checker.check_env(env)
    env.close()


def test_a_flat_episode_is_the_dict_episode_bit_for_bit():
    design = np.array([0.25, -0.5])  # float32-exact: the flat action is float32
    controls = np.random.default_rng(0).uniform(-1, 1, (6, 7)).astype(np.float32)
    raw, flat = make(), FlatActionEnv(make())
    raw_obs, _ = raw.reset(seed=3)
    flat_obs, _ = flat.reset(seed=3)
    np.testing.assert_array_equal(raw_obs, flat_obs)
    steps = [(design, np.zeros(7, np.float32))] + [(np.zeros(2), c) for c in controls]
    for d, c in steps:  # the design part is read at the first step only, the control part after it
        a = raw.step({"design": d} if d is design else {"control": c})
        b = flat.step(np.concatenate([d if d is design else np.full(2, 0.9), c]).astype(np.float32))
        np.testing.assert_array_equal(a[0], b[0])
        assert a[1:4] == b[1:4]
    raw.close()
    flat.close()


def test_a_fixed_design_episode_is_the_dict_episode_after_its_design_step():
    controls = np.random.default_rng(1).uniform(-1, 1, (4, 7)).astype(np.float32)
    costly = {"cost": PrintCostConfig(material_weight_per_g=0.5)}
    raw, fixed = make(**costly), FixedDesignEnv(make(**costly), design=[0.3, -0.2])
    raw.reset(seed=5)
    raw_obs, design_reward, *_ = raw.step({"design": np.array([0.3, -0.2])})
    fixed_obs, info = fixed.reset(seed=5)
    np.testing.assert_array_equal(raw_obs, fixed_obs)
    assert design_reward < 0 and info["design"]["space"] == "handle"
    for i, c in enumerate(controls):
        a, b = raw.step({"control": c}), fixed.step(c)
        np.testing.assert_array_equal(a[0], b[0])
        # the design step's price is paid in the first control step
        assert b[1] == pytest.approx(a[1] + (design_reward if i == 0 else 0.0), abs=1e-12)
    raw.close()
    fixed.close()


def test_uniform_designs_come_from_the_reset_seed():
    env = FixedDesignEnv(make())
    first = [env.reset(seed=7)[1]["design_action"]] + [env.reset()[1]["design_action"] for _ in range(2)]
    again = [env.reset(seed=7)[1]["design_action"]] + [env.reset()[1]["design_action"] for _ in range(2)]
    env.close()
    np.testing.assert_array_equal(first, again)
    assert not np.array_equal(first[0], first[1]) and np.all(np.abs(first) <= 1.0)


def test_an_invalid_design_ends_the_episode_in_step_with_the_invalid_design_return():
    flat = FlatActionEnv(make("mesh"))
    obs, _ = flat.reset(seed=0)
    after, reward, terminated, truncated, info = flat.step(np.concatenate([UNMOUNTABLE, np.zeros(7)]))
    assert (terminated, truncated, reward) == (True, False, PPOConfig.invalid_design_return)
    assert "flange" in info["design_error"] and after[0] == 1.0  # the design-phase observation
    flat.close()

    fixed = FixedDesignEnv(make("mesh"), design=UNMOUNTABLE, invalid_design_return=-7.0)
    obs, info = fixed.reset(seed=0)
    assert obs[0] == 1.0 and "flange" in info["design_error"]
    _, reward, terminated, _, info = fixed.step(np.zeros(7, np.float32))
    assert (terminated, reward) == (True, -7.0) and "flange" in info["design_error"]
    fixed.close()


def test_raise_invalid_design_keeps_the_raising_behaviour():
    flat = FlatActionEnv(make("mesh"), raise_invalid_design=True)
    flat.reset(seed=0)
    with pytest.raises(MountabilityError, match="flange"):
        flat.step(np.concatenate([UNMOUNTABLE, np.zeros(7)]))
    flat.close()
    fixed = FixedDesignEnv(make("mesh"), design=UNMOUNTABLE, raise_invalid_design=True)
    with pytest.raises(MountabilityError, match="flange"):
        fixed.reset(seed=0)
    fixed.close()


def test_a_design_of_the_wrong_length_is_refused_at_construction():
    with pytest.raises(ValueError, match="design must have 2 values"):
        FixedDesignEnv(make(), design=[0.0, 0.0, 0.0])


def test_render_before_the_design_step_is_a_frame():
    env = make(render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    env.close()


def test_make_vec_runs_wrapped_envs():
    envs = gym.make_vec(BOX, num_envs=2, vectorization_mode="sync", design_space="handle",
                        wrappers=[partial(FixedDesignEnv, design=[0.0, 0.0])])
    obs, _ = envs.reset(seed=0)
    assert obs.shape == (2, *envs.single_observation_space.shape)
    obs, reward, terminated, truncated, _ = envs.step(envs.action_space.sample())
    assert reward.shape == (2,) and np.all(np.isfinite(reward))
    envs.close()


def test_import_learn_registers_the_ids_without_the_simulator():
    script = ("import sys, gymnasium as gym, learn; "
              "assert 'RobotAdaptations/Box-Panda-v0' in gym.registry; "
              "assert 'pybullet' not in sys.modules and 'learn.sim.envs' not in sys.modules")
    done = subprocess.run([sys.executable, "-c", script], cwd=REPO, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-2000:]


def test_under_the_default_objective_refused_designs_end_their_episode_and_the_checker_passes():
    """gym.make's default (the practical objective, the primitive space) refuses most uniform designs:
    each such episode ends at once with the refusal's return and reason, and Gymnasium's checker passes."""
    env = FixedDesignEnv(gym.make(BOX))
    check_env(env)
    refused = 0
    for seed in range(6):
        obs, info = env.reset(seed=seed)
        if "design_error" in info:
            refused += 1
            _, reward, terminated, _, step_info = env.step(np.zeros(7, np.float32))
            assert terminated and reward <= 0.0 and step_info["design_error"] == info["design_error"]
    assert refused > 0
    env.close()
