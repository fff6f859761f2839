import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from learn.design.mountability import MountabilityError, is_mountable
from learn.design.params import DesignError, HandleParams, PrimitiveParams
from learn.design.print_cost import PAPER
from learn.design.spaces import get_design_space
from learn.objects.catalogue import TASKS
from learn.sim import bullet_records as bullet
from learn.sim.envs import HOLDING_REWARD, SUCCESS_REWARD, AdaptationEnv, EnvConfig
from learn.sim.hands import HANDS
from learn.training.agent import NetSpec
from learn.training.rollouts import EpisodeJob, run_episode

SIX = [(t, h) for t in TASKS for h in HANDS]


def design_action(env, rng):
    """A random design the environment accepts (it refuses those `fab export` could not mount)."""
    while True:
        a = rng.uniform(-1, 1, max(env.space.dim, 1))
        if env.space.dim == 0 or is_mountable(env.space.decode(a).params, env.spec_obj.site):
            return a


@pytest.mark.parametrize("task,hand", SIX)
def test_each_environment_resets_and_steps_with_every_design_space(task, hand):
    rng = np.random.default_rng(0)
    for space in ("none", "primitive", "handle", "mesh", "mesh_axes", "chain"):
        env = AdaptationEnv(EnvConfig(cost=PAPER, task=task, hand=hand, design_space=space))
        obs, _ = env.reset(seed=0)
        assert obs[0] == 1.0 and obs.shape == env.observation_space.shape
        obs, reward, terminated, truncated, info = env.step({"design": design_action(env, rng)})
        assert reward == 0.0 and obs[0] == 0.0 and not terminated
        # No penetration at the start, whatever the design.
        p = env.sim.p
        p.performCollisionDetection()
        assert all(c.distance > -1e-3 for c in bullet.contact_points(p, bodyA=env.hand.body, bodyB=env.object_body))
        for _ in range(3):
            obs, reward, terminated, truncated, info = env.step({"control": rng.uniform(-1, 1, 7)})
            assert np.all(np.isfinite(obs)) and reward <= HOLDING_REWARD + SUCCESS_REWARD + 100
            assert set(info) >= {"r_obj", "r_holding", "r_target", "r_success", "success"}
        env.close()


@pytest.mark.parametrize("hand", HANDS)
def test_gymnasium_env_checker_passes(hand):
    env = AdaptationEnv(EnvConfig(cost=PAPER, task="drawer", hand=hand, design_space="primitive"))
    check_env(env, skip_render_check=True)
    env.close()


def test_episode_is_a_design_step_then_forty_control_steps():
    env = AdaptationEnv(EnvConfig(cost=PAPER, task="drawer", design_space="handle"))
    env.reset(seed=1)
    env.step({"design": np.zeros(2)})
    steps, done = 0, False
    while not done:
        _, reward, terminated, truncated, info = env.step({"control": np.zeros(7)})
        steps += 1
        done = terminated or truncated
        assert info["r_obj"] == pytest.approx(reward - info["r_holding"] - info["r_target"] - info["r_success"])
        assert info["r_obj"] <= 0.0
    assert steps == 40 and truncated and not info["success"]
    env.close()


def test_holding_bonus_is_paid_once_and_success_ends_the_episode():
    from scipy.spatial.transform import Rotation

    from learn.sim.demos import DEMO_DESIGNS, TASK_MOTIONS, action_toward, grasp_offset_m

    space, params = DEMO_DESIGNS["drawer"]
    env = AdaptationEnv(EnvConfig(cost=PAPER, task="drawer", design_space=space))
    env.reset(seed=0)
    env.step({"design": get_design_space(space).encode(params)})
    site = env.site_pose()
    grasp = site[:3, 3] + site[:3, 2] * grasp_offset_m(env.params, "face")
    rot = Rotation.from_quat(env.hand.state().orientation_xyzw)
    plan = [(grasp - rot.as_matrix()[:, 2] * 0.1, False)] * 8 + [(grasp, False)] * 6 + [(grasp, True)] * 3
    holding_paid, infos = 0.0, []
    terminated = truncated = False
    for target, close in plan:
        _, _, terminated, truncated, info = env.step({"control": action_toward(env, target, rot, close)})
        infos.append(info)
    while not (terminated or truncated):
        target, rotation = TASK_MOTIONS["drawer"](env, rot, 0.0)
        _, reward, terminated, truncated, info = env.step({"control": action_toward(env, target, rotation, True)})
        infos.append(info)
    holding_paid = sum(i["r_holding"] for i in infos)
    assert holding_paid == HOLDING_REWARD
    assert terminated and infos[-1]["success"] and infos[-1]["r_success"] == SUCCESS_REWARD
    assert sum(i["r_success"] for i in infos) == SUCCESS_REWARD
    # Progress is paid as distance reduction: the sum of r_target is 100 x the state's gain.
    assert sum(i["r_target"] for i in infos) == pytest.approx(100 * 0.15, abs=100 * 0.015)
    env.close()


def test_same_seed_gives_the_same_episode():
    def rollout():
        env = AdaptationEnv(EnvConfig(cost=PAPER, task="bucket", hand="panda", design_space="primitive"))
        rng = np.random.default_rng(5)
        obs, _ = env.reset(seed=11)
        trace = [obs]
        obs, *_ = env.step({"design": rng.uniform(-1, 1, 3)})
        trace.append(obs)
        for _ in range(10):
            obs, reward, *_ = env.step({"control": rng.uniform(-1, 1, 7)})
            trace.append(np.append(obs, reward))
        env.close()
        return np.concatenate(trace)

    np.testing.assert_array_equal(rollout(), rollout())


def test_bad_actions_get_clear_errors():
    env = AdaptationEnv(EnvConfig(cost=PAPER, task="box", design_space="handle"))
    env.reset(seed=0)
    with pytest.raises(DesignError, match="NaN"):
        env.step({"design": np.array([np.nan, 0.0])})
    with pytest.raises(DesignError, match="takes 2 values"):
        env.step({"design": np.zeros(3)})
    _, _, _, _, info = env.step({"design": np.array([2.0, 0.0])})
    assert info["clipped"] == [0]
    with pytest.raises(ValueError, match="NaN"):
        env.step({"control": np.full(7, np.nan)})
    env.close()


def test_unknown_names_are_refused_with_the_choices():
    with pytest.raises(ValueError, match="choose one of"):
        AdaptationEnv(EnvConfig(cost=PAPER, hand="shadow"))
    with pytest.raises(ValueError, match="choose one of"):
        AdaptationEnv(EnvConfig(cost=PAPER, task="fridge"))


def test_low_friction_option_reaches_the_adaptation_link():
    env = AdaptationEnv(EnvConfig(cost=PAPER, task="box", design_space="handle", friction=0.3))
    env.reset(seed=0)
    env.step({"design": np.zeros(2)})
    assert bullet.dynamics_info(env.sim.p, env.object_body, env.adaptation_index).lateral_friction == pytest.approx(0.3)
    env.close()


def test_the_simulated_part_weighs_what_the_print_will():
    """Training simulates the print's shell and infill (the model `fab export` writes), not a solid block."""
    from learn.design.geometry import build_mesh
    from learn.sim.adapted_urdf import PLA_DENSITY_KG_M3, SOLID, PrintedMass

    masses = {}
    for name, mass in (("printed", PrintedMass()), ("solid", SOLID)):
        env = AdaptationEnv(EnvConfig(cost=PAPER, task="drawer", design_space="primitive", mass=mass))
        env.reset(seed=0)
        env.step({"design": np.zeros(3)})
        masses[name] = bullet.dynamics_info(env.sim.p, env.object_body, env.adaptation_index).mass
        env.close()
    body = build_mesh(get_design_space("primitive").decode(np.zeros(3)).params, "face")
    solid_kg = body.volume * PLA_DENSITY_KG_M3
    assert masses["solid"] == pytest.approx(solid_kg, rel=1e-3)
    fraction = PrintedMass().solid_fraction(body)
    assert 0.4 < fraction < 0.6  # a 40 % infill inside two perimeters, for a part this size
    assert masses["printed"] == pytest.approx(solid_kg * fraction, rel=1e-3)


@pytest.mark.parametrize("hand", HANDS)
def test_observation_fields_sit_where_the_layout_says(hand):
    env = AdaptationEnv(EnvConfig(cost=PAPER, task="drawer", hand=hand, design_space="primitive"))
    where = env.obs_layout.slices()
    assert sum(s.stop - s.start for s in where.values()) == env.obs_dim == env.observation_space.shape[0]
    obs, _ = env.reset(seed=0)
    assert obs[where["phase"]] == 1.0 and list(obs[where["object_orientation_xyzw"]]) == [0, 0, 0, 1]
    design = np.array([0.25, -0.5, 0.75])
    obs, *_ = env.step({"design": design})
    assert obs[where["phase"]] == 0.0 and obs[where["time"]] == 0.0
    np.testing.assert_allclose(obs[where["design"]], design)
    np.testing.assert_allclose(obs[where["ee_position_m"]], env.hand.state().position_m, atol=1e-6)
    assert where["finger_contacts"].stop - where["finger_contacts"].start == env.hand.n_fingers
    obs, *_ = env.step({"control": np.zeros(7)})
    assert obs[where["time"]] == pytest.approx(1 / env.config.control_steps)
    np.testing.assert_allclose(obs[where["joint_positions"]], [env.joint_angle(env.first_moving_joint)], atol=1e-6)
    with pytest.raises(KeyError, match="not observation fields"):
        env.obs_layout.pack(gripper_width=1.0)
    env.close()


def test_the_design_step_refuses_a_hull_wider_than_the_box_lid():
    env = AdaptationEnv(EnvConfig(cost=PAPER, task="box", design_space="mesh"))
    env.reset(seed=0)
    with pytest.raises(MountabilityError, match=r"flange \(\d+ x \d+ mm\) does not lie on the 200 x 70 mm face"):
        env.step({"design": np.ones(37)})
    policy = NetSpec(env.obs_dim, (8,), (8,), 0.3).build()
    record = run_episode(env, policy, EpisodeJob(np.ones(37), env_seed=0, noise_seed=0, deterministic=True))
    assert "flange" in record.design_error and len(record.rewards) == 0  # scored as an invalid design
    env.close()
    old = AdaptationEnv(EnvConfig(cost=PAPER, task="box", design_space="mesh", refuse_unmountable=False))
    old.reset(seed=0)
    old.step({"design": np.ones(37)})  # run folders written before the check train as they did
    old.close()


@pytest.mark.parametrize("hand", HANDS)
def test_the_gripper_deadband_keeps_the_gripper_between_its_thresholds(hand):
    """With hysteresis a gripper action inside +-band leaves the gripper as it is; without it (the
    paper's command) the sign decides at every step."""
    def closed_after(gripper_actions, band):
        env = AdaptationEnv(EnvConfig(cost=PAPER, task="bucket", hand=hand, design_space="primitive",
                                      gripper_deadband=band))
        env.reset(seed=0)
        env.step({"design": np.zeros(3)})
        states = []
        for g in gripper_actions:
            obs, *_ = env.step({"control": np.array([0, 0, 0, 0, 0, 0, g])})
            states.append(bool(obs[env.obs_layout.slices()["gripper_closed"]][0] > 0.5))
        env.close()
        return states

    actions = [0.8, 0.2, -0.2, 0.3, -0.8, -0.2, 0.4]
    assert closed_after(actions, 0.5) == [True, True, True, True, False, False, False]
    assert closed_after(actions, 0.0) == [True, True, False, True, False, False, True]
    with pytest.raises(ValueError, match="gripper_deadband"):
        EnvConfig(cost=PAPER, gripper_deadband=1.0).validate()


def test_the_default_objective_refuses_a_part_that_prints_too_long_or_would_break():
    """gym.make and EnvConfig() ask for a part of 90 min, 20 g and three times the hand's load: the
    design step refuses others with the reason (a DesignRefusal), and prices the ones it accepts."""
    from learn.design.print_cost import DesignRefusal, PrintBudgetError, StrengthFloorError

    env = AdaptationEnv(EnvConfig(task="drawer", design_space="primitive"))
    space = get_design_space("primitive")
    env.reset(seed=0)
    with pytest.raises(PrintBudgetError, match="over the 90 min budget"):
        env.step({"design": space.encode(PrimitiveParams("cylinder", 0.06, 0.12))})
    env.reset(seed=0)
    _, _, _, _, info = env.step({"design": space.encode(PrimitiveParams("cylinder", 0.02, 0.035))})
    assert info["print_cost"]["minutes"] <= 90.0 and info["print_cost"]["grams"] <= 20.0
    env.close()
    # the smallest handle prints in time (about 67 min, 9 g), but its 4 mm tube would not hold 70 N
    handles = AdaptationEnv(EnvConfig(task="drawer", design_space="handle"))
    handles.reset(seed=0)
    with pytest.raises(StrengthFloorError, match="strength floor of 3"):
        handles.step({"design": get_design_space("handle").encode(HandleParams(0.025, 0.004))})
    handles.close()
    assert issubclass(StrengthFloorError, DesignRefusal) and issubclass(PrintBudgetError, DesignRefusal)
