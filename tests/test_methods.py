"""The method registry (`learn.methods.registry`): every method is one entry, and a new entry is seen by the
configuration, the sweep's name checks, the CLI and training without a change anywhere else."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from learn.experiments.sweep_spec import load_spec
from learn.methods.registry import METHODS, PPO, WITHOUT_ADAPTATION, Method, train_run
from learn.runs.config import ConfigError
from learn.runs.names import SweepError
from tests._ppo_support import TINY_SWEEP_SPEC, tiny_config

REPO = Path(__file__).resolve().parent.parent

# A fixed design at the centre of the space, trained by PPO: none of the design flags set.
CENTRE = Method("centre", "the centre design, fixed", "centre design", PPO, colour="tab:cyan")


@pytest.fixture
def centre(monkeypatch):
    """The toy method, registered for one test."""
    monkeypatch.setitem(METHODS, CENTRE.name, CENTRE)
    return CENTRE


def test_the_names_run_folders_store_are_the_registry_keys():
    assert list(METHODS) == ["ours", "random", "control-up", "cmaes", "up-cmaes"]
    assert all(key == m.name for key, m in METHODS.items())
    assert WITHOUT_ADAPTATION in METHODS
    for m in METHODS.values():
        assert not m.starts_from or m.starts_from in METHODS
        assert m.learns_design + m.random_design + m.universal <= 1, m.name
    stored = {json.loads(p.read_text())["method"] for p in (REPO / "results").glob("*/runs/*/config.json")}
    assert stored <= set(METHODS)


def test_the_cli_offers_the_registered_methods():
    from learn.cli.train import train_command

    (option,) = [p for p in train_command.params if p.name == "method"]
    assert tuple(option.type.choices) == tuple(METHODS)
    assert all(f"{m.name}: {m.summary}" in option.help for m in METHODS.values())


def test_a_registered_method_is_a_choice_of_the_cli():
    script = ("from learn.methods.registry import METHODS, PPO, Method\n"
              "METHODS['centre'] = Method('centre', 'the centre design, fixed', 'centre design', PPO)\n"
              "from learn.cli.train import train_command\n"
              "train_command(['--help'], standalone_mode=False)\n")
    done = subprocess.run([sys.executable, "-c", script], cwd=REPO, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-2000:]
    text = " ".join(done.stdout.split())  # click wraps the help
    assert "up-cmaes|centre]" in text and "centre: the centre design, fixed" in text


def test_the_config_and_the_sweep_take_a_registered_method(centre, tmp_path):
    assert tiny_config(method=centre.name).method == "centre"
    spec_file = tmp_path / "spec.toml"
    spec_file.write_text(TINY_SWEEP_SPEC.replace('methods = ["ours", "random"]', 'methods = ["ours", "centre"]'))
    assert [c.method for c in load_spec(spec_file).cells()] == ["ours", "centre"]
    spec_file.write_text(TINY_SWEEP_SPEC.replace('methods = ["ours", "random"]', 'methods = ["ours", "nope"]'))
    with pytest.raises(SweepError, match="'centre'"):
        load_spec(spec_file)


def test_a_method_that_builds_on_another_runs_after_it(centre, monkeypatch, tmp_path):
    later = dataclasses.replace(centre, name="after-centre", starts_from=centre.name)
    monkeypatch.setitem(METHODS, later.name, later)
    spec_file = tmp_path / "spec.toml"
    spec_file.write_text(TINY_SWEEP_SPEC.replace('methods = ["ours", "random"]',
                                                 'methods = ["after-centre", "centre"]'))
    with pytest.raises(SweepError, match="after-centre needs centre listed before it"):
        load_spec(spec_file)
    spec_file.write_text(TINY_SWEEP_SPEC.replace('methods = ["ours", "random"]',
                                                 'methods = ["centre", "after-centre"]'))
    waves = load_spec(spec_file).waves()
    assert [[c.method for c in wave] for wave in waves] == [["centre"], ["after-centre"]]
    with pytest.raises(ConfigError, match="needs the centre design run"):
        tiny_config(method=later.name)


def test_a_registered_method_trains_with_its_trainer(centre, tmp_path):
    from learn.design.design_file import load_design

    run_dir = tmp_path / "centre"
    train_run(tiny_config(method=centre.name), run_dir, processes=False)
    assert json.loads((run_dir / "config.json").read_text())["method"] == "centre"
    assert np.allclose(load_design(run_dir).action, 0.0)  # the fixed design is the space's centre
