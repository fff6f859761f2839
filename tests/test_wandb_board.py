"""learn.runs.wandb_board: a run with `wandb` logs metrics.csv's numeric columns to an offline W&B run in
<run>/wandb/, continues it when resumed without logging a row twice, and changes nothing in training;
`learn train --wandb` without the wandb package is refused before any folder is written."""

from __future__ import annotations

import json
import struct
import subprocess
import sys
from pathlib import Path

import pytest
from _ppo_support import deterministic_metrics, tiny_config

from learn.runs import folder as runs
from learn.runs.metrics import read_metrics
from learn.runs.metrics_board import TB_DIR
from learn.runs.wandb_board import STATE_FILE, WANDB_DIR
from learn.training import ppo

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture
def wandb_home(tmp_path, monkeypatch):
    """No network, no account, and W&B's per-user files in tmp_path; WANDB_MODE unset, so the run's
    own default (offline) is what is tested."""
    pytest.importorskip("wandb")
    monkeypatch.delenv("WANDB_MODE", raising=False)
    monkeypatch.delenv("WANDB_PROJECT", raising=False)
    for name in ("WANDB_CONFIG_DIR", "WANDB_CACHE_DIR", "WANDB_DATA_DIR"):
        monkeypatch.setenv(name, str(tmp_path / "wandb-home" / name))
    monkeypatch.delenv("WANDB_API_KEY", raising=False)


def test_a_resumed_run_logs_every_metrics_row_once_to_one_offline_wandb_run(tmp_path, wandb_home, monkeypatch):
    cfg = tiny_config(steps=1600, checkpoint_every=640, wandb=True)
    run_dir = tmp_path / "with_wandb"
    real_bar = ppo.progress_bar

    def stopping_bar(*args):  # a Ctrl-C past the first checkpoint: rows W&B has, the checkpoint has not
        bar = real_bar(*args)
        update = bar.update

        def update_then_stop(steps, row):
            update(steps, row)
            if row["env_steps"] >= 960:
                raise KeyboardInterrupt
        bar.update = update_then_stop
        return bar

    monkeypatch.setattr(ppo, "progress_bar", stopping_bar)
    with pytest.raises(KeyboardInterrupt):
        ppo.train(cfg, run_dir, processes=False)
    checkpoint_steps = runs.list_checkpoints(run_dir)[-1][0]
    assert checkpoint_steps < runs.last_logged_steps(run_dir)  # the resume computes some rows again
    monkeypatch.setattr(ppo, "progress_bar", real_bar)
    ppo.train(cfg, run_dir, resume=True, processes=False)

    rows = read_metrics(run_dir)
    offline = sorted((run_dir / WANDB_DIR).glob("offline-run-*"))
    assert len(offline) == 2  # one per segment, `wandb sync` puts both into one W&B run
    state = json.loads((run_dir / WANDB_DIR / STATE_FILE).read_text())
    history, run_ids, config = [], set(), None
    for folder in offline:
        for record in _records(next(folder.glob("run-*.wandb"))):
            kind = record.WhichOneof("record_type")
            if kind == "history":
                history.append({_key(i): json.loads(i.value_json) for i in record.history.item})
            elif kind == "run":
                run_ids.add(record.run.run_id)
                config = config or {_key(i): json.loads(i.value_json) for i in record.run.config.update}
    assert run_ids == {state["id"]} and config["wandb"] is True and config["seed"] == cfg.seed

    # Every metrics.csv row once, at its env_steps, with its numeric columns under their own names.
    assert [h["_step"] for h in history] == [int(r["env_steps"]) for r in rows]
    numeric = {k for k, v in rows[0].items() if k != "env_steps" and _is_number(v)}
    assert {"charts/success_rate", "losses/value_loss", "design/r_major_m"} <= numeric
    assert {k for k in history[0] if not k.startswith("_")} == numeric
    assert [h["charts/success_rate"] for h in history] == pytest.approx([float(r["charts/success_rate"]) for r in rows])
    assert [h["losses/value_loss"] for h in history] == pytest.approx([float(r["losses/value_loss"]) for r in rows])

    # W&B changes nothing in training: a run without it is the same, bit for bit, as far as it goes.
    plain = tmp_path / "without_wandb"
    ppo.train(tiny_config(steps=480, checkpoint_every=640), plain, processes=False)
    assert not (plain / WANDB_DIR).exists() and runs.load_config(plain).wandb is False
    short = deterministic_metrics(plain)
    assert short == deterministic_metrics(run_dir)[: len(short)]


def test_wandb_without_the_package_is_one_line_and_no_run_folder(tmp_path):
    out = tmp_path / "run"
    # sys.modules[name] = None makes `import wandb` fail as if it were not installed.
    launcher = "import sys; sys.modules['wandb'] = None; from learn.cli.main import main; main()"
    done = subprocess.run([sys.executable, "-c", launcher, "train", "--steps", "640", "--num-envs", "1",
                           "--out", str(out), "--wandb"], cwd=REPO, capture_output=True, text=True, timeout=300)
    assert done.returncode == 1, done.stderr
    assert "Traceback" not in done.stderr
    (error,) = [line for line in done.stderr.splitlines() if line.startswith("Error:")]
    assert "pip install wandb" in error
    assert not out.exists()


def test_run_folders_written_before_the_setting_load_without_wandb():
    committed = sorted(REPO.glob("results/*/runs/*/config.json"))
    assert committed
    data = json.loads(committed[0].read_text())
    assert "wandb" not in data
    assert runs.load_config(committed[0].parent).wandb is False
    assert TB_DIR != WANDB_DIR


# ---------------------------------------------------------------------------------------- W&B's files
BLOCK_BYTES, HEADER_BYTES, CHUNK_HEADER_BYTES = 32768, 7, 7  # W&B's LevelDB-style transaction log
FULL, LAST = 1, 4


def _records(path: Path):
    """The protobuf Records of an offline run's `run-<id>.wandb` (wandb ships no reader of its own):
    a 7-byte header, then 32 KiB blocks of chunks (crc32 4 bytes, length 2, type 1: full, first, middle,
    last), a block's tail shorter than a chunk header left as zeros."""
    from wandb.proto import wandb_internal_pb2

    data = path.read_bytes()
    assert data[:4] == b":W&B"
    pos, pending = HEADER_BYTES, b""
    while pos + CHUNK_HEADER_BYTES <= len(data):
        left = BLOCK_BYTES - pos % BLOCK_BYTES
        if left < CHUNK_HEADER_BYTES:
            pos += left
            continue
        _crc, length, kind = struct.unpack("<IHB", data[pos:pos + CHUNK_HEADER_BYTES])
        if kind == 0 and length == 0:  # zeros to the end of the block
            pos += left
            continue
        pending += data[pos + CHUNK_HEADER_BYTES:pos + CHUNK_HEADER_BYTES + length]
        pos += CHUNK_HEADER_BYTES + length
        if kind in (FULL, LAST):
            record = wandb_internal_pb2.Record()
            record.ParseFromString(pending)
            pending = b""
            yield record


def _key(item) -> str:
    return item.key or "/".join(item.nested_key)


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True
