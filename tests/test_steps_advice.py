"""The `--steps` advice: the fewest steps the committed runs of a cell took to reach 80 % success."""

from __future__ import annotations

import csv

from click.testing import CliRunner

from learn.runs.steps_advice import fewest_steps_needed, steps_warning

COLUMNS = ["run", "task", "hand", "design", "method", "steps_to_80", "steps_to_80_sustained", "eval_success"]


def _summary(path, rows):
    with path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS)
        writer.writeheader()
        for row in rows:
            writer.writerow(dict(zip(COLUMNS, row, strict=True)))
    return path


def test_the_fewest_steps_of_the_cells_successful_runs(tmp_path):
    summary = _summary(tmp_path / "summary.csv", [
        ("a", "drawer", "panda", "primitive", "ours", "1000", "3000", "1.0"),
        ("b", "drawer", "panda", "primitive", "random", "500", "", "0.9"),   # no sustained: first reach
        ("c", "drawer", "panda", "primitive", "ours", "100", "200", "0.5"),  # evaluation failed: not counted
        ("d", "drawer", "panda", "handle", "ours", "10", "20", "1.0"),       # another cell
        ("e", "drawer", "panda", "primitive", "ours", "", "", "1.0"),        # never reached 80 %
    ])
    needed = fewest_steps_needed("drawer", "panda", "primitive", (summary,))
    assert (needed.steps, needed.column, needed.run) == (500, "steps_to_80", "b")
    warning = steps_warning("drawer", "panda", "primitive", 64, (summary,))
    assert "--steps 64" in warning and "500" in warning and str(summary) in warning
    assert steps_warning("drawer", "panda", "primitive", 500, (summary,)) is None
    assert steps_warning("bucket", "panda", "primitive", 64, (summary,)) is None  # no committed run
    assert fewest_steps_needed("drawer", "panda", "primitive", (tmp_path / "missing.csv",)) is None


def test_learn_train_warns_of_too_few_steps_and_still_trains(tmp_path):
    from learn.cli.main import main

    run = tmp_path / "run"
    result = CliRunner().invoke(main, ["train", "--task", "drawer", "--steps", "64", "--num-envs", "1",
                                       "--out", str(run)])
    assert result.exit_code == 0, result.output
    warnings = [line for line in result.stderr.splitlines() if line.startswith("warning: --steps 64")]
    assert len(warnings) == 1 and "summary.csv" in warnings[0]
    assert (run / "policy.pt").is_file() and "warning" not in result.stdout
