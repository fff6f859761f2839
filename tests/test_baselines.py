"""Baselines as training methods: Control UP (a universal control policy over uniform designs)."""

from __future__ import annotations

import json

import numpy as np
import torch
from _ppo_support import tiny_config

from learn.training.agent import Agent
from learn.training.evaluate import evaluate
from learn.training.ppo import train


def test_control_up_draws_a_uniform_design_per_episode_and_learns_none():
    cfg = tiny_config(method="control-up")
    agent = Agent(cfg, obs_dim=40)
    designs, logprobs = agent.sample_designs(64, torch.Generator().manual_seed(0))
    assert designs.shape == (64, 2) and np.all(np.abs(designs) <= 1.0) and np.all(logprobs == 0)
    assert designs.std(axis=0).min() > 0.4  # uniform on [-1, 1] has std 0.58
    assert agent.design is None and not agent.learns_design


def test_control_up_run_folder_and_evaluation_over_random_designs(tmp_path):
    run = tmp_path / "up"
    train(tiny_config(method="control-up"), run, processes=False)
    for name in ("config.json", "design.json", "metrics.csv", "policy.pt"):
        assert (run / name).is_file(), name
    assert json.loads((run / "config.json").read_text())["method"] == "control-up"
    result = evaluate(run, episodes=3, processes=False, num_envs=1)
    assert result["designs"].startswith("uniform") and result["episodes"] == 3


def test_cmaes_run_folder_resume_and_open_loop_evaluation(tmp_path):
    """CMA-ES writes a normal run folder; a resumed run ends exactly as an uninterrupted one; its
    policy is the open-loop sequence, which `learn eval` replays."""
    import dataclasses

    from _ppo_support import deterministic_metrics

    from learn.runs import folder as runs
    from learn.runs.config import CmaesConfig
    from learn.training.cmaes import train_cmaes

    small = CmaesConfig(popsize=4, episodes_per_candidate=1)
    cfg = dataclasses.replace(tiny_config(method="cmaes", steps=400, checkpoint_every=150), cmaes=small)
    whole = tmp_path / "whole"
    train_cmaes(cfg, whole, processes=False)
    for name in ("config.json", "design.json", "metrics.csv", "policy.pt", "curve.png"):
        assert (whole / name).is_file(), name
    rows = deterministic_metrics(whole)
    assert int(rows[-1]["env_steps"]) >= 400 and len(rows) >= 2

    cut = tmp_path / "cut"
    train_cmaes(cfg, cut, processes=False)
    first = runs.list_checkpoints(cut)[0][1]
    for path in cut.iterdir():  # as if killed right after the first checkpoint
        if path.name.startswith("ckpt_") and path != first or path.name == "policy.pt":
            path.unlink()
    train_cmaes(cfg, cut, resume=True, processes=False)
    assert deterministic_metrics(cut) == rows
    assert (cut / "policy.pt").read_bytes() == (whole / "policy.pt").read_bytes()

    result = evaluate(whole, episodes=2, processes=False, num_envs=1)
    again = evaluate(whole, episodes=2, processes=False, num_envs=1)
    assert result["episode_returns"] == again["episode_returns"]

    # --resume of a finished run writes its result again from the last checkpoint (how a run written
    # by older code gets the design its search ended on)
    kept = {name: (whole / name).read_bytes() for name in ("design.json", "policy.pt")}
    for name in kept:
        (whole / name).unlink()
    train_cmaes(cfg, whole, resume=True, processes=False)
    assert {name: (whole / name).read_bytes() for name in kept} == kept
    assert deterministic_metrics(whole) == rows


def test_the_learned_design_is_where_the_search_samples_not_its_clipped_mean():
    """cma keeps its mean before the bound transformation; past a bound that mean, clipped, is a
    point the candidates never come near, so the result must go through the transformation."""
    import cma

    from learn.training.cmaes import search_estimate

    es = cma.CMAEvolutionStrategy(np.zeros(3), 0.3, {"bounds": [-1.0, 1.0], "seed": 3, "verbose": -9})
    es.mean = np.array([3.5, -0.1, -2.2])  # where a drawer run's mean had drifted by 200k steps
    es.sigma = 1e-6
    candidates = np.asarray(es.ask())
    estimate = search_estimate(es)
    assert np.all(np.abs(estimate) <= 1.0)
    assert np.allclose(candidates.mean(axis=0), estimate, atol=1e-4)
    assert not np.allclose(np.clip(es.mean, -1.0, 1.0), estimate, atol=0.1)


def test_up_cmaes_searches_a_design_for_the_control_up_policy(tmp_path):
    import dataclasses

    from _ppo_support import deterministic_metrics

    from learn.runs.config import CmaesConfig, ConfigError
    from learn.training.cmaes import train_cmaes

    up = tmp_path / "up"
    train(tiny_config(method="control-up"), up, processes=False)
    up_steps = int(deterministic_metrics(up)[-1]["env_steps"])
    small = CmaesConfig(popsize=4, episodes_per_candidate=1, up_run=str(up))
    cfg = tiny_config(method="up-cmaes", steps=200, cmaes=small)
    run = tmp_path / "up_cmaes"
    train_cmaes(cfg, run, processes=False)
    rows = deterministic_metrics(run)
    assert int(rows[0]["env_steps"]) > up_steps  # the step count includes the Control UP run's
    assert int(rows[-1]["env_steps"]) >= up_steps + 200
    up_policy = torch.load(up / "policy.pt", weights_only=False)["agent"]
    policy = torch.load(run / "policy.pt", weights_only=False)["agent"]
    assert all(torch.equal(policy[k], v) for k, v in up_policy.items() if k.startswith("control."))
    result = evaluate(run, episodes=2, processes=False, num_envs=1)
    assert result["design_action"] == json.loads((run / "design.json").read_text())["action"]
    try:
        dataclasses.replace(cfg, cmaes=CmaesConfig()).validate()
    except ConfigError as exc:
        assert "--up-run" in str(exc)
    else:
        raise AssertionError("up-cmaes without a Control UP run must be refused")
