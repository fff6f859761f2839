"""`learn train`'s settings: the defaults in one place (the configuration classes'), a `--config FILE`
with a sweep cell's keys, the options over the file, and clear refusals of a file that is not one."""

from __future__ import annotations

import re

import pytest
from click.testing import CliRunner

from learn.cli.main import main
from learn.design.print_cost import PAPER, PRACTICAL
from learn.runs.config import ConfigError, make_config
from learn.runs.settings import DEFAULTS, RunSettings, load_settings, settings_from


def test_the_defaults_are_the_configuration_classes():
    assert DEFAULTS.to_config() == make_config("box", "panda", "primitive", cost=PRACTICAL)
    assert RunSettings(preset="paper").to_config().env.cost == PAPER  # the paper's preset, the paper's design step


def test_the_help_shows_the_defaults_the_run_gets():
    help_text = " ".join(CliRunner().invoke(main, ["train", "--help"]).output.split())
    for option, value in (("--hand", DEFAULTS.hand), ("--design", DEFAULTS.design), ("--method", DEFAULTS.method),
                          ("--seed", DEFAULTS.seed), ("--steps", DEFAULTS.steps), ("--workers", DEFAULTS.workers),
                          ("--friction", DEFAULTS.friction)):
        shown = re.search(re.escape(option) + r"\b.*?\[default: ([^\]]+)\]", help_text)
        assert shown and shown.group(1) == str(value), option


def test_a_settings_file_under_the_options_given(tmp_path):
    path = tmp_path / "run.toml"
    path.write_text('task = "drawer"\nsteps = 1000\ndemo = { episodes = 4 }\n[ppo]\npolicy_lr = 0.0002\n'
                    "[cost]\nmax_print_min = 60.0\n")
    settings = settings_from(load_settings(path), {"seed": 3, "demo": {"noise": 0.3}, "ppo": {"checkpoint_every": 500}})
    cfg = settings.to_config()
    assert (cfg.env.task, cfg.total_steps, cfg.seed) == ("drawer", 1000, 3)
    assert (cfg.demo.episodes, cfg.demo.noise) == (4, 0.3)  # the tables merge key by key
    assert (cfg.ppo.policy_lr, cfg.ppo.checkpoint_every) == (0.0002, 500)
    assert (cfg.env.cost.max_print_min, cfg.env.cost.max_grams) == (60.0, PRACTICAL.max_grams)
    assert settings_from(load_settings(path), {"task": "box"}).to_config().env.task == "box"


@pytest.mark.parametrize("text, message", [
    ("nosuch = 1\n", "unknown setting"),
    ('steps = "many"\n', "is not a int"),
    ("seed = true\n", "is not a int"),
    ("task = [\n", "cannot read the settings file"),
    ('objective = "cheap"\n', "objective must be one of"),
    ("[demo]\nepisodez = 3\n", "the cost or demo settings"),
    ("[ppo]\npolicy_lr = \"fast\"\n", "PPO setting policy_lr"),
])
def test_a_bad_settings_file_is_one_line_and_writes_nothing(tmp_path, text, message):
    path = tmp_path / "run.toml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=message):
        settings_from(load_settings(path), {}).to_config()
    result = CliRunner().invoke(main, ["train", "--config", str(path), "--out", str(tmp_path / "run")])
    assert result.exit_code == 1 and message in result.output and "Traceback" not in result.output
    assert not (tmp_path / "run").exists()


def test_a_settings_file_that_is_not_text(tmp_path):
    path = tmp_path / "run.toml"
    path.write_bytes(b"\x00\xff\x01")
    result = CliRunner().invoke(main, ["train", "--config", str(path), "--out", str(tmp_path / "run")])
    assert result.exit_code == 1 and "cannot read the settings file" in result.output


def test_resume_and_like_take_no_settings_file(tmp_path):
    path = tmp_path / "run.toml"
    path.write_text("steps = 10\n")
    for args in (["--resume", str(tmp_path)], ["--like", str(tmp_path), "--out", str(tmp_path / "x")]):
        result = CliRunner().invoke(main, ["train", *args, "--config", str(path)])
        assert result.exit_code == 2 and "config.json" in result.output
