"""The demonstration-seeded start (learn.training.demo_start): noisy scripted episodes, cloned into the actor."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
import torch
from _ppo_support import deterministic_metrics, tiny_config

from learn.design.spaces import get_design_space
from learn.runs import folder as runs
from learn.runs.config import ConfigError, DemoStartConfig
from learn.sim.demos import DEMO_DESIGNS, DemoResult, run_demo
from learn.sim.envs import AdaptationEnv
from learn.training import demo_start
from learn.training.agent import Agent
from learn.training.demo_start import clone, record_demonstrations
from learn.training.ppo import train


def _config(episodes=2, noise=0.3, **kw):
    return tiny_config("drawer", "panda", "primitive", demo=DemoStartConfig(episodes=episodes, noise=noise,
                                                                            epochs=30), **kw)


def _drawer_action():
    space, params = DEMO_DESIGNS["drawer"]
    return get_design_space(space).encode(params)


def test_a_demonstration_records_every_control_step_and_its_clean_action():
    env = AdaptationEnv(_config().env)
    clean = run_demo(env, _drawer_action(), seed=3)
    noisy = run_demo(env, _drawer_action(), seed=3, noise_std=0.5, noise_seed=1)
    env.close()
    for result in (clean, noisy):
        assert result.observations.shape == (result.steps, env.obs_dim)
        assert result.actions.shape == (result.steps, 7) and result.rewards.shape == (result.steps,)
        assert np.all(np.abs(result.actions) <= 1.0)
        assert result.episode_return == pytest.approx(float(result.rewards.sum()), rel=1e-5)
    assert clean.success
    # Same reset: the first observation is the same, the noise moves the arm elsewhere afterwards.
    np.testing.assert_array_equal(clean.observations[0], noisy.observations[0])
    assert not np.array_equal(clean.observations[5], noisy.observations[5])


def test_recording_is_deterministic_and_cloning_fits_the_script():
    cfg = _config()
    first, second = record_demonstrations(cfg, _drawer_action()), record_demonstrations(cfg, _drawer_action())
    np.testing.assert_array_equal(first.observations, second.observations)
    np.testing.assert_array_equal(first.actions, second.actions)
    assert first.successes >= 1 and first.steps == len(first.returns)
    torch.manual_seed(0)
    agent = Agent(cfg, first.observations.shape[1])
    obs, actions = torch.as_tensor(first.observations), torch.as_tensor(first.actions)
    with torch.no_grad():
        before = float(((agent.control.actor(obs) - actions) ** 2).mean())
    after = clone(agent, first, epochs=60, seed=0)
    assert after < 0.5 * before, (before, after)


def test_training_from_demonstrations_counts_their_steps_and_starts_at_the_scripts_design(tmp_path):
    cfg = _config(steps=120)
    train(cfg, tmp_path / "run", processes=False)
    rows = deterministic_metrics(tmp_path / "run")
    demos = record_demonstrations(cfg, _drawer_action())
    first_iteration = int(rows[0]["env_steps"]) - demos.steps
    assert 0 < first_iteration <= cfg.ppo.episodes_per_iter * cfg.env.control_steps
    # The design Gaussian starts at the script's cylinder and moves only a little in one iteration.
    assert rows[0]["design/shape"] == "cylinder"
    assert float(rows[0]["design/width_m"]) == pytest.approx(DEMO_DESIGNS["drawer"][1].width_m, abs=0.005)
    train(cfg, tmp_path / "again", processes=False)
    assert deterministic_metrics(tmp_path / "again") == rows


def test_demonstrations_that_never_succeed_stop_before_a_run_folder_is_written(tmp_path, monkeypatch):
    def failing_demo(env, design_action, seed=0, noise_std=0.0, noise_seed=0):
        return DemoResult(False, 1, 0.0, 0.0, np.zeros((1, env.obs_dim), np.float32), np.zeros((1, 7), np.float32),
                          np.zeros(1, np.float32))

    monkeypatch.setattr(demo_start, "run_demo", failing_demo)
    with pytest.raises(ConfigError, match="none of 2 scripted drawer demonstrations"):
        train(_config(), tmp_path / "run", processes=False)
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize("design, method", [("none", "ours"), ("primitive", "cmaes"), ("primitive", "control-up")])
def test_a_demonstration_start_needs_a_held_adaptation_and_a_ppo_method(design, method):
    with pytest.raises(ConfigError, match="demonstration-seeded start"):
        tiny_config("drawer", "panda", design, method=method, demo=DemoStartConfig(episodes=4))
    with pytest.raises(ConfigError, match="whole number"):
        tiny_config("drawer", "panda", "primitive", demo=DemoStartConfig(episodes=-1))


def test_a_clone_explores_with_the_std_it_is_given():
    cfg = tiny_config("drawer", "panda", "primitive",
                      demo=DemoStartConfig(episodes=2, noise=0.2, epochs=5, control_std=0.1))
    torch.manual_seed(0)
    agent = Agent(cfg, AdaptationEnv(cfg.env).obs_dim)
    demo_start.seed_from_demonstrations(cfg, agent)
    np.testing.assert_allclose(agent.control.log_std.exp().detach().numpy(), 0.1, rtol=1e-6)
    with pytest.raises(ConfigError, match="control_std"):
        DemoStartConfig(episodes=2, control_std=1.5).validate()


def test_a_held_design_does_not_move_until_its_steps_are_reached(tmp_path):
    held = tiny_config("drawer", "panda", "primitive", steps=400,
                       demo=DemoStartConfig(episodes=2, noise=0.3, epochs=30, hold_design_steps=10**6))
    train(held, tmp_path / "held", processes=False)
    rows = deterministic_metrics(tmp_path / "held")
    assert len(rows) >= 2
    assert {(r["design/action"], r["design/std"]) for r in rows} == {(rows[0]["design/action"], rows[0]["design/std"])}
    start = get_design_space("primitive").encode(DEMO_DESIGNS["drawer"][1])
    np.testing.assert_allclose(json.loads(rows[0]["design/action"]), start, atol=1e-6)
    free = _config(steps=400)
    train(free, tmp_path / "free", processes=False)
    assert len({r["design/action"] for r in deterministic_metrics(tmp_path / "free")}) > 1
    with pytest.raises(ConfigError, match="hold_design_steps"):
        DemoStartConfig(episodes=2, hold_design_steps=-5).validate()


def test_a_demonstration_start_can_narrow_the_design_gaussian_at_the_scripts_design():
    cfg = tiny_config("drawer", "panda", "primitive", demo=DemoStartConfig(episodes=2, design_std=0.05))
    torch.manual_seed(0)
    agent = Agent(cfg, AdaptationEnv(cfg.env).obs_dim)
    action = demo_start.start_at_demo_design(cfg, agent)
    np.testing.assert_allclose(agent.design_mean(), action, atol=1e-6)
    np.testing.assert_allclose(agent.design.log_std.exp().detach().numpy(), 0.05, rtol=1e-6)
    with pytest.raises(ConfigError, match="design_std"):
        DemoStartConfig(episodes=2, design_std=2.0).validate()


def test_a_cloning_term_keeps_training_deterministic_resumable_and_logs_its_loss(tmp_path):
    cfg = tiny_config("drawer", "panda", "primitive", steps=400,
                      demo=DemoStartConfig(episodes=2, noise=0.3, epochs=30, bc_weight=1.0, bc_halflife_steps=200))
    train(cfg, tmp_path / "run", processes=False)
    rows = deterministic_metrics(tmp_path / "run")
    assert all(float(r["losses/bc_loss"]) >= 0.0 for r in rows)
    train(cfg, tmp_path / "again", processes=False)
    assert deterministic_metrics(tmp_path / "again") == rows
    # Resumed from its first checkpoint, the run records the same demonstrations again and ends the same.
    resumed = tmp_path / "resumed"
    shutil.copytree(tmp_path / "run", resumed)
    (resumed / "policy.pt").unlink()
    for _, path in runs.list_checkpoints(resumed)[1:]:
        path.unlink()
    train(cfg, resumed, resume=True, processes=False)
    assert deterministic_metrics(resumed) == rows
    plain = tiny_config("drawer", "panda", "primitive", steps=400,
                        demo=DemoStartConfig(episodes=2, noise=0.3, epochs=30))
    train(plain, tmp_path / "plain", processes=False)
    plain_rows = deterministic_metrics(tmp_path / "plain")
    assert "losses/bc_loss" not in plain_rows[0]
    assert plain_rows[0]["losses/policy_loss"] != rows[0]["losses/policy_loss"]
    with pytest.raises(ConfigError, match="bc_weight"):
        DemoStartConfig(episodes=2, bc_weight=-1.0).validate()


def test_during_the_critic_warmup_the_clones_actor_does_not_move(tmp_path):
    cfg = tiny_config("drawer", "panda", "primitive", steps=400,
                      demo=DemoStartConfig(episodes=2, noise=0.3, epochs=30, critic_warmup_steps=10**6))
    train(cfg, tmp_path / "warm", processes=False)
    rows = deterministic_metrics(tmp_path / "warm")
    assert len(rows) >= 2 and all(abs(float(r["losses/approx_kl"])) < 1e-6 for r in rows)  # rounding only
    assert len({r["charts/control_std"] for r in rows}) == 1
    assert all(float(r["losses/value_loss"]) > 0.0 for r in rows)  # the critic is being fitted
    with pytest.raises(ConfigError, match="critic_warmup_steps"):
        DemoStartConfig(episodes=2, critic_warmup_steps=-1).validate()
