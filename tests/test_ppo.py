"""PPO over the dual MDP: GAE, the design update, smoke runs, determinism and kill-and-resume."""

from __future__ import annotations

import dataclasses
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest
import torch
from _ppo_support import deterministic_metrics, tiny_config

from learn.runs import folder as runs
from learn.runs.config import PRESETS, make_config
from learn.runs.metrics import read_metrics
from learn.training.agent import Agent
from learn.training.ppo import compute_gae, make_batch, ppo_update, train
from learn.training.rollouts import EpisodeRecord

REPO = Path(__file__).resolve().parent.parent


def test_gae_matches_a_hand_calculation():
    gamma, lam = 0.9, 0.8
    # Column 0: a 3-step episode that ends at t = 2. Column 1: ends at t = 0, then padding.
    rewards = torch.tensor([[1.0, 2.0], [0.0, 0.0], [3.0, 0.0]])
    values = torch.tensor([[0.5, 1.0], [1.0, 0.0], [2.0, 0.0]])
    dones = torch.tensor([[0.0, 1.0], [0.0, 1.0], [1.0, 1.0]])
    adv, ret = compute_gae(rewards, values, dones, torch.zeros(2), gamma, lam)
    # Column 0 by hand: deltas d2 = 3 - 2 = 1, d1 = 0 + 0.9 * 2 - 1 = 0.8, d0 = 1 + 0.9 * 1 - 0.5 = 1.4
    a2 = 1.0
    a1 = 0.8 + 0.9 * 0.8 * a2  # 1.52
    a0 = 1.4 + 0.9 * 0.8 * a1  # 2.4944
    assert adv[:, 0].tolist() == pytest.approx([a0, a1, a2])
    assert ret[:, 0].tolist() == pytest.approx([a0 + 0.5, a1 + 1.0, a2 + 2.0])
    # Column 1: one step, no bootstrap: A = 2 - 1 = 1; padding stays 0.
    assert adv[:, 1].tolist() == pytest.approx([1.0, 0.0, 0.0])


def test_gae_bootstraps_from_last_values_when_not_done():
    adv, _ = compute_gae(torch.tensor([[1.0]]), torch.tensor([[0.0]]), torch.tensor([[0.0]]),
                         torch.tensor([2.0]), gamma=0.5, gae_lambda=1.0)
    assert float(adv[0, 0]) == pytest.approx(1.0 + 0.5 * 2.0)


def test_design_policy_moves_toward_the_better_design():
    """A toy dual MDP whose one control step rewards only the design: r = -|a_D - target|^2."""
    cfg = tiny_config(design="handle", episodes_per_iter=32, update_epochs=4)
    agent = Agent(cfg, obs_dim=5)
    optimizer = agent.make_optimizer(cfg.ppo)
    target = np.array([0.6, -0.4])
    generator = torch.Generator().manual_seed(0)
    rng = np.random.default_rng(0)
    torch.set_num_threads(1)
    start = np.linalg.norm(agent.design_mean() - target)
    for _ in range(40):
        designs, logprobs = agent.sample_designs(cfg.ppo.episodes_per_iter, generator)
        records = [EpisodeRecord(np.zeros((1, 5), np.float32), np.zeros((1, 7), np.float32),
                                 np.zeros(1, np.float32), np.zeros(1, np.float32),
                                 np.array([-100.0 * np.sum((d - target) ** 2)], np.float32),
                                 True, False, False, {}, None) for d in designs]
        batch = make_batch(records, designs, logprobs, horizon=1, obs_dim=5, cfg=cfg.ppo)
        ppo_update(agent, optimizer, batch, cfg.ppo, rng)
    end = np.linalg.norm(agent.design_mean() - target)
    assert end < 0.25 * start, (start, end)


def test_the_design_gaussian_starts_at_the_spaces_initial_action_or_the_centre():
    from learn.design.spaces import get_design_space

    space = get_design_space("mesh")
    start = space.initial_action()
    assert start[36] < -0.5  # the 40 mm icosphere, not the 64 mm centre
    learned = Agent(tiny_config(design="mesh"), obs_dim=5)
    assert np.allclose(learned.design_mean(), start, atol=1e-7)
    std = learned.design.log_std.exp().detach().numpy()
    assert np.allclose(std, 0.3 * space.initial_spread()) and std[0] < std[36] < 0.3
    old = Agent(tiny_config(design="mesh", design_init_centre=True), obs_dim=5)
    assert np.array_equal(old.design_mean(), np.zeros(37))
    assert np.allclose(old.design.log_std.exp().detach().numpy(), 0.3)
    handle = Agent(tiny_config(design="handle"), obs_dim=5)  # the simple spaces start as they always did
    assert np.array_equal(handle.design_mean(), np.zeros(2))
    assert torch.equal(handle.design.log_std.detach(), torch.full((2,), float(np.log(0.3))))


SMOKE = [("box", "panda", "handle"), ("drawer", "panda", "primitive"), ("bucket", "panda", "primitive"),
         ("box", "barrett", "mesh"), ("drawer", "barrett", "none"), ("bucket", "barrett", "handle")]


@pytest.mark.parametrize("task,hand,design", SMOKE)
def test_ppo_smoke_run_on_every_environment(tmp_path, task, hand, design):
    cfg = tiny_config(task, hand, design, steps=240)
    final = train(cfg, tmp_path / "run", processes=False)
    rows = read_metrics(tmp_path / "run")
    assert final["env_steps"] >= 240 and len(rows) >= 2
    assert all(np.isfinite(float(r["losses/value_loss"])) for r in rows)
    names = {p.name for p in (tmp_path / "run").iterdir()}
    assert {"config.json", "design.json", "metrics.csv", "curve.png", "policy.pt"} <= names
    assert any(n.startswith("ckpt_") for n in names)


def test_random_method_holds_one_design_and_none_has_no_design_policy(tmp_path):
    cfg = tiny_config("drawer", "panda", "primitive", method="random")
    train(cfg, tmp_path / "random", processes=False)
    actions = {r["design/action"] for r in read_metrics(tmp_path / "random")}
    assert len(actions) == 1 and json.loads(actions.pop()) != [0.0, 0.0, 0.0]
    assert Agent(tiny_config(design="none"), obs_dim=5).design is None


def test_same_seed_gives_identical_metrics_with_or_without_worker_processes(tmp_path):
    cfg = tiny_config("bucket", "panda", "primitive", steps=160, num_envs=2, episodes_per_iter=2)
    train(cfg, tmp_path / "a", processes=True)
    train(cfg, tmp_path / "b", processes=False)
    assert deterministic_metrics(tmp_path / "a") == deterministic_metrics(tmp_path / "b")
    other = dataclasses.replace(cfg, seed=1)
    train(other, tmp_path / "c", processes=False)
    assert deterministic_metrics(tmp_path / "c") != deterministic_metrics(tmp_path / "a")


KILLABLE = textwrap.dedent("""
    import sys
    from pathlib import Path
    sys.path.insert(0, {tests!r})
    from _ppo_support import tiny_config
    from learn.training.ppo import train
    if __name__ == "__main__":
        train(tiny_config("bucket", "panda", "primitive", steps=240, episodes_per_iter=2), Path(sys.argv[1]),
              processes=False)
""")


def test_kill_and_resume_gives_the_uninterrupted_result(tmp_path):
    cfg = tiny_config("bucket", "panda", "primitive", steps=240, episodes_per_iter=2)
    script = tmp_path / "killable.py"
    script.write_text(KILLABLE.format(tests=str(Path(__file__).parent)))
    killed = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, str(script), str(killed)], cwd=REPO,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline and not runs.list_checkpoints(killed):
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    saved = runs.list_checkpoints(killed)
    assert saved and saved[-1][0] < 240, "the run was not killed part-way"
    assert not (killed / "policy.pt").exists()
    train(cfg, killed, resume=True, processes=False)
    train(cfg, tmp_path / "whole", processes=False)
    assert deterministic_metrics(killed) == deterministic_metrics(tmp_path / "whole")
    a = torch.load(killed / "policy.pt", weights_only=False)["agent"]
    b = torch.load(tmp_path / "whole" / "policy.pt", weights_only=False)["agent"]
    assert all(torch.equal(a[k], b[k]) for k in a)
    assert (killed / "design.json").read_text() == (tmp_path / "whole" / "design.json").read_text()


def test_paper_preset_is_table_ii_and_trains(tmp_path):
    paper = PRESETS["paper"]
    assert (paper.policy_hidden, paper.value_hidden) == ((1024, 1024), (128, 128))
    assert (paper.init_std, paper.gamma, paper.gae_lambda) == (0.08208, 0.99, 0.95)
    assert (paper.policy_lr, paper.value_lr, paper.clip_coef, paper.minibatch_size) == (1e-5, 1e-4, 0.2, 160)
    cfg = make_config("drawer", "panda", "primitive", steps=80, num_envs=1, preset="paper",
                      episodes_per_iter=2, update_epochs=1)
    train(cfg, tmp_path / "paper", processes=False)
    agent = torch.load(tmp_path / "paper" / "policy.pt", weights_only=False)["agent"]
    assert agent["control.actor.0.weight"].shape == (1024, cfg_obs_dim(cfg))


def cfg_obs_dim(cfg) -> int:
    from learn.sim.envs import AdaptationEnv

    env = AdaptationEnv(cfg.env)
    try:
        return env.obs_dim
    finally:
        env.close()
