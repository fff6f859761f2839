"""Run folders: what `learn train` writes and `learn eval`, `--resume` and `fab` read.

    <run>/config.json            TrainConfig (env, method, seed, steps, preset, ppo): rebuilds everything;
                                 format robot-adaptations/run@<version>, older versions migrated on reading
                                 (`learn.runs.migrations`)
    <run>/design.json            the learned design (format robot-adaptations/design@1, `learn.design.design_file`)
    <run>/ckpt_000020000.pt      checkpoints, named by their environment-step count
    <run>/policy.pt              the final agent
    <run>/metrics.csv            one row per iteration (`learn.runs.metrics`)
    <run>/curve.png              the learning curve (`learn.runs.metrics`)
    <run>/eval*.json             evaluations (`learn.training.evaluate`)

This module holds the folder's config, checkpoints and final policy. Every file is written through
`learn.common.atomic_files`, so a kill leaves either the old or the new file. A run folder may come from
someone else, so reading one trusts nothing in it: a config with unknown or missing keys, values of
the wrong type, NaN or out of range is refused; torch files hold tensors and plain data only
(`learn.common.torch_files`); a file that is a symlink out of the folder is not read (`learn.common.folder_files`).
"""

from __future__ import annotations

import dataclasses
import json
import math
import re
import typing
from pathlib import Path

import torch

from learn.common.atomic_files import write_json_atomic
from learn.common.folder_files import path_inside
from learn.common.json_files import read_json
from learn.common.torch_files import load_torch, numpy_rng_state, save_torch, set_numpy_rng_state
from learn.methods.registry import METHODS
from learn.runs.config import TrainConfig, same_run
from learn.runs.metrics import read_metrics
from learn.runs.migrations import RUN_VERSION, migrate

if typing.TYPE_CHECKING:
    from learn.sim.envs import EnvConfig

RUN_FORMAT = f"robot-adaptations/run@{RUN_VERSION}"
RUN_FORMAT_RE = re.compile(r"robot-adaptations/run@([1-9][0-9]{0,8})")  # any version: `learn.runs.migrations`
CONFIG_FILE, POLICY_FILE = "config.json", "policy.pt"
CHECKPOINT_RE = re.compile(r"^ckpt_(\d{9})\.pt$")


class RunError(ValueError):
    """A run folder that cannot be used as asked (foreign run, no checkpoint, bad config)."""


# ---------------------------------------------------------------------------------------- config
def to_jsonable(config) -> dict:
    return json.loads(json.dumps(dataclasses.asdict(config)))


def from_jsonable(cls, data: dict):
    """Rebuild a (nested) frozen dataclass from `to_jsonable` output; unknown and missing keys fail (an
    older run folder lacks nothing once `learn.runs.migrations` has brought it to today's version)."""
    if not isinstance(data, dict):
        raise RunError(f"{cls.__name__} must be a JSON object, got {type(data).__name__}")
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    missing, unknown = set(fields) - set(data), set(data) - set(fields)
    if missing or unknown:
        raise RunError(f"{cls.__name__}: missing keys {sorted(missing)}, unknown keys {sorted(unknown)}")
    values = {}
    for name in fields:
        hint, value = hints[name], data[name]
        values[name] = from_jsonable(hint, value) if dataclasses.is_dataclass(hint) else \
            _checked_value(f"{cls.__name__}.{name}", hint, value)
    return cls(**values)


MAX_JSON_INT = 2**53  # beyond it a JSON number is no count a run uses
MAX_JSON_FLOAT = 1e15
MAX_TEXT = 4096


def _checked_value(name: str, hint, value):
    """`value` as a field of type `hint` (int, float, bool, str, `float | None`, `tuple[int, ...]`), or
    RunError naming the field: a shared config is untrusted, so its types and magnitudes are checked
    before anything is built from it (the ranges each setting allows are `TrainConfig.validate`'s)."""
    args = typing.get_args(hint)
    if type(None) in args:
        if value is None:
            return None
        hint = next(a for a in args if a is not type(None))
    if typing.get_origin(hint) is tuple:
        if not isinstance(value, list) or len(value) > 64:
            raise RunError(f"{name} must be a list of at most 64 numbers, got {_shown(value)}")
        return tuple(_checked_value(name, args[0] if args else int, v) for v in value)
    is_number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if hint is bool and isinstance(value, bool):
        return value
    if hint is int and is_number and isinstance(value, int) and abs(value) <= MAX_JSON_INT:
        return value
    if hint is float and is_number and math.isfinite(value) and abs(value) <= MAX_JSON_FLOAT:
        return float(value)
    if hint is str and isinstance(value, str) and len(value) <= MAX_TEXT:
        return value
    raise RunError(f"{name} must be a {getattr(hint, '__name__', hint)} of sensible size, got {_shown(value)}")


def _shown(value) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def save_config(run_dir: Path, cfg) -> None:
    write_json_atomic(Path(run_dir) / CONFIG_FILE, {"format": RUN_FORMAT, **to_jsonable(cfg)})


def format_version(tag, path: Path) -> int:
    """The run format version that the "format" tag `tag` of config.json `path` names, or RunError: not
    a run config, or one written by a newer robot-adaptations than this one (it may hold settings this
    one does not know)."""
    match = RUN_FORMAT_RE.fullmatch(tag) if isinstance(tag, str) else None
    if match is None:
        raise RunError(f"{path} is not a robot-adaptations run config (format \"robot-adaptations/run@<version>\")")
    version = int(match.group(1))
    if version > RUN_VERSION:
        raise RunError(f"{path} was written by a newer robot-adaptations (run format version {version}; this "
                       f"one reads up to {RUN_VERSION}); upgrade robot-adaptations to use it")
    return version


def load_config(run_dir: Path):
    """The TrainConfig of a run folder, of any run format version up to RUN_VERSION: the migrations
    of `learn.runs.migrations` bring an older one to today's fields, at the values it trained with."""
    path = path_inside(run_dir, CONFIG_FILE, RunError)
    if not path.is_file():
        raise RunError(f"{run_dir} is not a run folder: {CONFIG_FILE} is missing")
    data = read_json(path, RunError)
    if not isinstance(data, dict):
        raise RunError(f"{path} is not a robot-adaptations run config")
    version = format_version(data.pop("format", None), path)
    try:
        cfg = from_jsonable(TrainConfig, migrate(data, version))
        cfg.validate()
    except (TypeError, ValueError) as exc:  # RunError, ConfigError, and the typed errors of unknown names
        raise RunError(f"{path}: {exc}") from None
    return cfg


def prepare_run_dir(run_dir: Path, cfg, resume: bool) -> None:
    """Check that `run_dir` may hold `cfg` (new/empty folder, or a resume of the same run)."""
    run_dir = Path(run_dir)
    if resume:
        saved = load_config(run_dir)
        if not same_run(saved, cfg):
            raise RunError(f"{run_dir} holds a different run than the one asked for")
        latest_checkpoint(run_dir)
        return
    if run_dir.exists() and not run_dir.is_dir():
        raise RunError(f"{run_dir} exists and is not a folder")
    if run_dir.is_dir() and any(run_dir.iterdir()):
        if (run_dir / CONFIG_FILE).is_file():
            try:
                same = same_run(load_config(run_dir), cfg)
            except RunError:
                same = False
            if same and not list_checkpoints(run_dir) and not reached_its_steps(run_dir, cfg):
                return  # killed before its first checkpoint: starting again loses nothing
            if same and not list_checkpoints(run_dir):
                raise RunError(f"{run_dir} holds this run, finished (its checkpoints are not kept): "
                               "nothing to train; choose another --out to train it again")
            if same:
                raise RunError(f"{run_dir} already holds this run; continue it with --resume {run_dir}")
            raise RunError(f"{run_dir} already holds a different run; choose another --out")
        raise RunError(f"{run_dir} is not empty and not a run folder; choose another --out")
    try:
        save_config(run_dir, cfg)
    except OSError as exc:
        raise RunError(f"cannot write the run folder {run_dir}: {exc}") from None


def is_finished(run_dir: Path, cfg) -> bool:
    """Has the run in `run_dir` (of `cfg`) finished: its final policy is there, or it was kept without
    policy and checkpoints (results/ holds only the small files) evaluated and at its steps?"""
    run_dir = Path(run_dir)
    return (run_dir / POLICY_FILE).is_file() or (
        (run_dir / "eval.json").is_file() and (run_dir / CONFIG_FILE).is_file()
        and not list_checkpoints(run_dir) and reached_its_steps(run_dir, cfg))


def folder_is_finished(run_dir: Path) -> bool:
    """`is_finished` with the folder's own config (False without a readable one)."""
    try:
        return is_finished(run_dir, load_config(run_dir))
    except RunError:
        return False


def last_logged_steps(run_dir: Path) -> int | None:
    """The environment steps of the last metrics row in `run_dir` (None without readable metrics)."""
    try:
        rows = read_metrics(run_dir)
    except (OSError, ValueError):
        return None
    return int(float(rows[-1].get("env_steps") or 0)) if rows else None


def start_steps(cfg) -> int:
    """The step count a run of `cfg` starts from. A method that builds on another run (up-cmaes on its
    Control UP run) counts on from that run's steps; without its metrics (a clone of results/ that lacks
    it) that offset is unknown: 0."""
    if not METHODS[cfg.method].starts_from:
        return 0
    return last_logged_steps(Path(cfg.cmaes.up_run)) or 0


def end_steps(cfg) -> int:
    """The step count a run of `cfg` ends at: its own budget on top of the steps it starts from."""
    return start_steps(cfg) + cfg.total_steps


def reached_its_steps(run_dir: Path, cfg) -> bool:
    """Has the run in `run_dir` logged the steps it ends at? (A finished run whose checkpoints and
    policy were not kept, as in results/, still has its metrics.)"""
    logged = last_logged_steps(run_dir)
    return logged is not None and logged >= end_steps(cfg)


# ---------------------------------------------------------------------------------------- checkpoints
def checkpoint_path(run_dir: Path, env_steps: int) -> Path:
    return Path(run_dir) / f"ckpt_{env_steps:09d}.pt"


def list_checkpoints(run_dir: Path) -> list[tuple[int, Path]]:
    run_dir = Path(run_dir)
    found = [(int(m.group(1)), p) for p in run_dir.iterdir() if (m := CHECKPOINT_RE.match(p.name))] \
        if run_dir.is_dir() else []
    return sorted(found)


def latest_checkpoint(run_dir: Path) -> Path:
    found = list_checkpoints(run_dir)
    if not found:
        raise RunError(f"{run_dir} has no checkpoint (ckpt_*.pt) to resume from")
    return path_inside(run_dir, found[-1][1].name, RunError, "checkpoint")


def save_checkpoint(run_dir: Path, env_steps: int, agent, optimizer, state: dict) -> Path:
    """Weights, optimiser state, training counters (the env and noise seeds derive from them) and
    the global RNG states (unused by training, restored for code that draws from them)."""
    payload = {"agent": agent.state_dict(), "optimizer": optimizer.state_dict(), "state": state,
               "rng": {"torch": torch.get_rng_state(), "numpy": numpy_rng_state()}}
    return save_torch(checkpoint_path(run_dir, env_steps), payload)


def load_checkpoint(path: Path, agent, optimizer) -> dict:
    payload = load_torch(path, ("agent", "optimizer", "state", "rng"), RunError)
    try:
        agent.load_state_dict(payload["agent"])
        optimizer.load_state_dict(payload["optimizer"])
        torch.set_rng_state(payload["rng"]["torch"])
        set_numpy_rng_state(payload["rng"]["numpy"])
        state = dict(payload["state"])
    except (RuntimeError, ValueError, TypeError, KeyError) as exc:  # another network, a foreign layout
        raise RunError(f"{path} does not fit this run: {str(exc).splitlines()[0]}") from None
    return state


def save_policy(run_dir: Path, agent, cfg) -> Path:
    return save_torch(Path(run_dir) / POLICY_FILE, {"agent": agent.state_dict(), "config": to_jsonable(cfg)})


def load_policy(run_dir: Path, agent) -> None:
    path = path_inside(run_dir, POLICY_FILE, RunError)
    if not path.is_file():
        if list_checkpoints(run_dir):
            raise RunError(f"{run_dir} has no final policy ({POLICY_FILE}); finish it with "
                           f"`learn train --resume {run_dir}`")
        raise RunError(f"{run_dir} has no final policy ({POLICY_FILE}) and no checkpoint (results/ keeps neither); "
                       f"train it again with `learn train --like {run_dir} --out runs/{Path(run_dir).name}` "
                       "and use that folder")
    load_weights(path, agent)


def load_weights(path: Path, agent) -> None:
    """The agent's weights (design Gaussian included) from a policy or checkpoint file."""
    weights = load_torch(path, ("agent",), RunError)["agent"]
    try:
        agent.load_state_dict(weights)
    except (RuntimeError, TypeError, AttributeError) as exc:  # weights of another network shape, or no weights
        raise RunError(f"{path} does not fit this run's networks: {str(exc).splitlines()[0]}") from None
    if not all(torch.isfinite(v).all() for v in agent.state_dict().values() if v.is_floating_point()):
        raise RunError(f"{path} holds NaN or infinite weights")


def trained_conditions(run_dir: Path, config: EnvConfig) -> EnvConfig:
    """`config` (a run's task, hand and design space) under the conditions the run trained in: its
    config.json's friction, start noise and physics, so that a low-friction run's part is scripted at low
    friction. A folder with only a design.json keeps `config`. Raises `RunError` for a broken
    config.json or one that trained another task, hand or design space."""
    if not (Path(run_dir) / CONFIG_FILE).is_file():
        return config
    trained = load_config(run_dir).env
    learned = (config.task, config.hand, config.design_space)
    if (trained.task, trained.hand, trained.design_space) != learned:
        raise RunError(f"{run_dir}: its config.json trained {trained.task}/{trained.hand}/"
                            f"{trained.design_space}, its design.json is for {'/'.join(learned)}")
    return trained
