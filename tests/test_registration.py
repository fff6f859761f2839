"""The six Gymnasium ids and a user's object's: gym.make with EnvConfig options as keyword arguments."""

from __future__ import annotations

import copy
import pickle
import shutil
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

from learn.design.print_cost import PRACTICAL, start_within_objective
from learn.design.spaces import get_design_space
from learn.gym.registration import ENV_IDS, HAND_NAMES, TASK_NAMES
from learn.objects.catalogue import TASKS, load_object
from learn.runs.config import ConfigError
from learn.sim.adapted_urdf import PrintedMass
from learn.sim.envs import EnvConfig
from learn.sim.hands import HANDS

REPO = Path(__file__).resolve().parent.parent
IDS = ["RobotAdaptations/Bucket-Panda-v0", "RobotAdaptations/Bucket-Barrett-v0", "RobotAdaptations/Drawer-Panda-v0",
       "RobotAdaptations/Drawer-Barrett-v0", "RobotAdaptations/Box-Panda-v0", "RobotAdaptations/Box-Barrett-v0"]


OBJECT_IDS = ["RobotAdaptations/Object-Panda-v0", "RobotAdaptations/Object-Barrett-v0"]


def test_the_six_ids_are_registered():
    assert sorted(ENV_IDS) == sorted(IDS + OBJECT_IDS)
    assert (TASK_NAMES, HAND_NAMES) == (TASKS, HANDS)  # spelled out there to keep `import learn` light
    assert all(env_id in gym.registry for env_id in IDS)


@pytest.mark.parametrize("env_id", IDS)
def test_make_reset_step_and_the_config_round_trips(env_id):
    env = gym.make(env_id, design_space="primitive", friction=0.3)
    task, hand = ENV_IDS[env_id]
    config = env.unwrapped.config
    assert config == EnvConfig(task=task, hand=hand, design_space="primitive", friction=0.3)
    assert config.cost == PRACTICAL  # gym.make asks for a practical part by default
    space = get_design_space("primitive")
    design = start_within_objective(space, load_object(task).site, hand, PRACTICAL, 90.0, PrintedMass(),
                                    space.initial_action())  # a design the objective accepts
    obs, _ = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step({"design": design, "control": np.zeros(7)})
    assert obs.shape == env.observation_space.shape and info["design"]["space"] == "primitive"
    obs, reward, terminated, truncated, info = env.step({"design": design, "control": np.zeros(7)})
    assert np.isfinite(reward) and not terminated and not truncated
    env.close()
    assert pickle.loads(pickle.dumps(config)) == config and copy.deepcopy(config) == config
    spec = pickle.loads(pickle.dumps(env.spec))  # the recipe, not the simulator
    again = gym.make(spec)
    assert again.unwrapped.config == config
    again.close()


def test_an_object_folder_is_made_by_its_id_and_only_by_it(tmp_path):
    folder = tmp_path / "my_box"
    shutil.copytree(REPO / "objects" / "box", folder)  # a user's copy of a built-in object
    env = gym.make(OBJECT_IDS[0], object=folder, design_space="primitive")
    assert env.unwrapped.config.task == str(folder.resolve()) and env.unwrapped.spec_obj.name == "box"
    env.close()
    with pytest.raises(ConfigError, match="give the object folder"):
        gym.make(OBJECT_IDS[0])
    with pytest.raises(ConfigError, match="take an object folder"):
        gym.make(IDS[0], object=folder)


def test_unknown_and_out_of_range_options_are_refused():
    with pytest.raises(ConfigError, match="unknown environment options"):
        gym.make("RobotAdaptations/Box-Panda-v0", desing_space="handle")
    with pytest.raises(ConfigError, match="friction"):
        gym.make("RobotAdaptations/Box-Panda-v0", friction=9.0)
