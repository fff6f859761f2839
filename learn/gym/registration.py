"""Gymnasium ids of the paper's six environments: `RobotAdaptations/<Task>-<Hand>-v0`.

    import gymnasium as gym
    import learn  # registers the ids (or: gym.make("learn:RobotAdaptations/..."))

    env = gym.make("RobotAdaptations/Box-Panda-v0", design_space="handle", friction=0.3)

    env = gym.make("RobotAdaptations/Object-Panda-v0", object="path/to/my_cabinet")  # your own object

Tasks Bucket, Drawer, Box; hands Panda, Barrett. The id fixes the task and the hand (`Object-<Hand>`:
the `object` keyword names an object folder, `learn object init` makes one; every other
`EnvConfig` field (design_space, friction, init_noise_m, control_steps, episode_s, physics) and
`render_mode` are keyword arguments of `gym.make`. The environment ends its own episodes (one design
step and 40 control steps), so the ids set no step limit. `learn.gym.wrappers` turns the Dict action
into one Box for libraries that take no Dict (Stable-Baselines3).

`import learn` imports this module, so it imports gymnasium only: the simulator (pybullet, trimesh)
is imported by the first `gym.make`.
"""

from __future__ import annotations

import dataclasses

import gymnasium as gym

NAMESPACE = "RobotAdaptations"
VERSION = 0
# learn.objects.catalogue.TASKS and learn.sim.hands.HANDS (tests/test_registration.py holds them equal): spelled out
# here because importing those modules imports scipy and pybullet, which `import learn` should not.
TASK_NAMES = ("bucket", "drawer", "box")
HAND_NAMES = ("panda", "barrett")
ENV_IDS: dict[str, tuple[str | None, str]] = {
    f"{NAMESPACE}/{(task or 'object').capitalize()}-{hand.capitalize()}-v{VERSION}": (task, hand)
    for task in (*TASK_NAMES, None) for hand in HAND_NAMES
}


def make_env(task: str | None, hand: str, render_mode: str | None = None, object=None, **config):  # noqa: A002
    """The entry point of the ids: an `AdaptationEnv` of `EnvConfig(task, hand, **config)`; `object`, an
    object folder's path, is the task of the `Object-<Hand>` ids."""
    from learn.objects.catalogue import task_name
    from learn.runs.config import ConfigError, validate_env_config
    from learn.sim.envs import AdaptationEnv, EnvConfig

    if (task is None) == (object is None):
        raise ConfigError("the Object-<Hand> ids take an object folder (object=...), the other ids none"
                          if task is not None else "give the object folder: gym.make(..., object='path/to/folder')")
    fields = {f.name for f in dataclasses.fields(EnvConfig)} - {"task", "hand"}
    unknown = sorted(set(config) - fields)
    if unknown:
        raise ConfigError(f"unknown environment options {unknown}; the options are {sorted(fields)}")
    env_config = EnvConfig(task=task if object is None else task_name(object), hand=hand, **config)
    validate_env_config(env_config)
    return AdaptationEnv(env_config, render_mode=render_mode)


def register_envs() -> None:
    """Register the six ids and the two of a user's object (again: a no-op)."""
    for env_id, (task, hand) in ENV_IDS.items():
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=make_env, kwargs={"task": task, "hand": hand})


register_envs()
