"""config.json's format version: every committed run folder loads and round-trips, migrations are pure,
and a folder from a newer version is refused."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest

from learn.runs import folder as runs
from learn.runs.migrations import MIGRATIONS, RUN_VERSION, migrate

REPO = Path(__file__).resolve().parent.parent
COMMITTED = sorted(p.parent for top in ("results", "printouts", "tests/data")
                   for p in (REPO / top).rglob("config.json"))
OLD = REPO / "tests" / "data" / "runs" / "drawer_primitive"  # written as run@1, before most settings


def test_every_committed_run_folder_loads_and_round_trips(tmp_path):
    assert len(COMMITTED) > 100  # the glob found the results, not nothing
    for folder in COMMITTED:
        cfg = runs.load_config(folder)
        again = tmp_path / folder.relative_to(REPO)
        runs.save_config(again, cfg)
        assert json.loads((again / runs.CONFIG_FILE).read_text())["format"] == runs.RUN_FORMAT
        assert runs.load_config(again) == cfg, folder


def test_new_folders_are_written_with_the_newest_version(tmp_path):
    runs.save_config(tmp_path, runs.load_config(OLD))
    assert json.loads((tmp_path / runs.CONFIG_FILE).read_text())["format"] == f"robot-adaptations/run@{RUN_VERSION}"
    assert RUN_VERSION == len(MIGRATIONS) + 1


def test_a_folder_from_a_newer_version_is_refused_with_a_clear_message(tmp_path):
    data = json.loads((OLD / runs.CONFIG_FILE).read_text())
    data["format"] = f"robot-adaptations/run@{RUN_VERSION + 1}"
    (tmp_path / runs.CONFIG_FILE).write_text(json.dumps(data))
    with pytest.raises(runs.RunError, match="written by a newer robot-adaptations.*upgrade"):
        runs.load_config(tmp_path)


@pytest.mark.parametrize("tag", [None, "robot-adaptations/run", "robot-adaptations/run@0", "robot-adaptations/run@x",
                                 "robot-adaptations/design@1", 1])
def test_a_config_without_a_run_format_is_refused(tmp_path, tag):
    data = json.loads((OLD / runs.CONFIG_FILE).read_text())
    data["format"] = tag
    (tmp_path / runs.CONFIG_FILE).write_text(json.dumps(data))
    with pytest.raises(runs.RunError, match="is not a robot-adaptations run config"):
        runs.load_config(tmp_path)


def test_migrations_leave_their_input_alone_and_a_newest_config_as_it_is(tmp_path):
    old = json.loads((OLD / runs.CONFIG_FILE).read_text())
    old.pop("format")
    kept = copy.deepcopy(old)
    migrated = migrate(old, 1)
    assert old == kept and migrated != old
    runs.save_config(tmp_path, runs.load_config(OLD))
    newest = json.loads((tmp_path / runs.CONFIG_FILE).read_text())
    newest.pop("format")
    assert migrate(newest, RUN_VERSION) == newest == migrate(newest, 1)  # version 1 files may hold any setting
    with pytest.raises(ValueError):
        migrate(newest, RUN_VERSION + 1)


def test_every_migration_says_what_it_fills():
    assert all(m.__doc__ and m.__doc__.strip() for m in MIGRATIONS)


def test_the_reference_names_the_newest_version():
    assert f"robot-adaptations/run@{RUN_VERSION}" in (REPO / "docs" / "reference.md").read_text()


def test_folders_from_before_the_print_estimator_price_with_the_first_one_and_new_runs_with_the_latest(tmp_path):
    """Every committed run folder but the second estimator's own (named -e2) was written before
    `env.cost.estimator`: each loads with estimator 1, so it trains and evaluates as it was written; a
    config that names none (run@19) likewise; new configs get the latest; a value that names no
    estimator is refused with the reason."""
    from learn.design.print_estimate import ESTIMATORS, LATEST_ESTIMATOR
    from learn.runs.config import TrainConfig
    from learn.runs.records import print_estimator

    found = {folder.name: runs.load_config(folder).env.cost.estimator for folder in COMMITTED}
    assert {name: e for name, e in found.items() if "-e2" not in name} == dict.fromkeys(
        [name for name in found if "-e2" not in name], 1)
    assert all(e == 2 for name, e in found.items() if name.endswith("-e2"))
    assert print_estimator(OLD) == 1 and print_estimator(tmp_path) == LATEST_ESTIMATOR  # no config: the latest
    for bad in ("{not json", json.dumps({"format": runs.RUN_FORMAT, "env": {"cost": {"estimator": 2.0}}})):
        (tmp_path / "broken").mkdir(exist_ok=True)
        (tmp_path / "broken" / runs.CONFIG_FILE).write_text(bad)
        with pytest.raises(runs.RunError, match="no print-cost estimator to read"):
            print_estimator(tmp_path / "broken")
    assert TrainConfig().env.cost.estimator == LATEST_ESTIMATOR == max(ESTIMATORS) == 2
    runs.save_config(tmp_path, runs.load_config(OLD))
    data = json.loads((tmp_path / runs.CONFIG_FILE).read_text())
    assert data["env"]["cost"]["estimator"] == 1
    del data["env"]["cost"]["estimator"]
    (tmp_path / runs.CONFIG_FILE).write_text(json.dumps({**data, "format": "robot-adaptations/run@19"}))
    assert runs.load_config(tmp_path).env.cost.estimator == 1
    for bad in (3, 0, True, "2"):
        data["env"]["cost"]["estimator"] = bad
        (tmp_path / runs.CONFIG_FILE).write_text(json.dumps({**data, "format": runs.RUN_FORMAT}))
        with pytest.raises(runs.RunError, match="estimator"):
            runs.load_config(tmp_path)


def test_a_free_design_run_from_before_the_second_estimator_is_the_run_its_spec_asks_for():
    """The campaign's committed runs (the paper's free design step, written when estimator 1 was the only
    one) are the runs their specs ask for today: an unpriced design step prices nothing. A priced run of
    estimator 1 is not estimator 2's run."""
    import dataclasses

    from learn.experiments.sweep_cells import cell_config
    from learn.experiments.sweep_spec import load_spec
    from learn.runs import folder as runs
    from learn.runs.config import same_environment, same_run

    spec = load_spec(REPO / "sweeps" / "campaign" / "campaign_core.toml")
    cell = next(c for c in spec.cells() if c.method == "ours")
    run_dir = REPO / "results" / "campaign" / "runs" / cell.name
    written, asked = runs.load_config(run_dir), cell_config(cell, run_dir, spec)
    assert written.env.cost.estimator == 1 and asked.env.cost.estimator == 2
    assert written != asked and same_run(written, asked) and same_environment(written.env, asked.env)
    priced = dataclasses.replace(asked.env.cost, max_print_min=90.0)
    first = dataclasses.replace(asked, env=dataclasses.replace(asked.env, cost=dataclasses.replace(priced, estimator=1)))
    second = dataclasses.replace(asked, env=dataclasses.replace(asked.env, cost=priced))
    assert not same_run(first, second) and not same_environment(first.env, second.env)
