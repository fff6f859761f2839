"""learn.runs.metrics_board: every run writes <run>/tb/ with metrics.csv's numeric columns, changing nothing in it."""

from __future__ import annotations

import pytest
from _ppo_support import deterministic_metrics, tiny_config

from learn.runs.metrics import read_metrics
from learn.runs.metrics_board import TB_DIR, _NoBoard
from learn.training import ppo

event_accumulator = pytest.importorskip("tensorboard.backend.event_processing.event_accumulator")


def test_a_run_writes_its_metrics_as_tensorboard_scalars_and_the_same_metrics_csv(tmp_path, monkeypatch):
    run_dir = tmp_path / "with_tb"
    ppo.train(tiny_config(steps=2000, checkpoint_every=1000), run_dir, processes=False)
    events = list((run_dir / TB_DIR).glob("events.out.tfevents.*"))
    assert events
    board = event_accumulator.EventAccumulator(str(run_dir / TB_DIR))
    board.Reload()
    rows = read_metrics(run_dir)
    numeric = [k for k, v in rows[0].items() if k != "env_steps" and _is_number(v)]
    assert {"charts/success_rate", "charts/episode_return", "losses/value_loss", "design/r_major_m"} <= set(numeric)
    assert set(board.Tags()["scalars"]) == set(numeric)  # the csv's names; text columns (design/action) left out
    success = board.Scalars("charts/success_rate")
    assert [e.step for e in success] == [int(r["env_steps"]) for r in rows]
    assert [e.value for e in success] == pytest.approx([float(r["charts/success_rate"]) for r in rows])

    # Without the event files the run is the same, bit for bit, as far as it goes.
    monkeypatch.setattr(ppo, "metrics_board", lambda *args: _NoBoard())
    plain = tmp_path / "without_tb"
    ppo.train(tiny_config(steps=480, checkpoint_every=1000), plain, processes=False)
    assert not (plain / TB_DIR).exists()
    short = deterministic_metrics(plain)
    assert short == deterministic_metrics(run_dir)[: len(short)]


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True
