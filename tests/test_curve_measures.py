"""Training-curve measures (`learn.runs.curve_measures`) on hand-made curves, and their summary.csv columns."""

from __future__ import annotations

import csv

import pytest

from learn.runs.curve_measures import CurveError, final_mean, steps_to_mark, steps_to_sustained_mark

STEPS = [100 * (k + 1) for k in range(12)]  # iteration k ends at 100 (k + 1) steps


def test_a_curve_that_touches_the_mark_once_has_a_first_crossing_and_no_sustained_one():
    touch = [0.1, 0.3, 0.5, 0.8, 0.4, 0.5, 0.6, 0.5, 0.4, 0.5, 0.6, 0.5]
    assert steps_to_mark(STEPS, touch) == 400
    assert steps_to_sustained_mark(STEPS, touch) is None


def test_sustained_is_the_end_of_the_first_five_iterations_averaging_the_mark():
    # iterations 2-6 (0-based) average (0.6 + 0.7 + 0.8 + 0.9 + 1.0) / 5 = 0.8, summed in floats to 3.9999999999999996
    curve = [0.1, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 0.2, 0.2, 0.2, 0.2, 0.2]
    assert steps_to_mark(STEPS, curve) == 500
    assert steps_to_sustained_mark(STEPS, curve) == 700
    assert steps_to_sustained_mark(STEPS, [0.0] * 3 + [0.75] * 9) is None  # never at 0.8
    assert steps_to_sustained_mark(STEPS[:4], [1.0] * 4) is None  # shorter than the window
    assert steps_to_sustained_mark(STEPS[:5], [1.0] * 5) == 500


def test_sixteenths_at_exactly_the_mark_count():
    """16 episodes an iteration: 13/16, 12/16, 13/16, 13/16, 13/16 averages 0.8 exactly."""
    curve = [0.0] * 7 + [13 / 16, 12 / 16, 13 / 16, 13 / 16, 13 / 16]
    assert steps_to_sustained_mark(STEPS, curve) == 1200
    assert steps_to_sustained_mark(STEPS, [0.0] * 7 + [13 / 16, 12 / 16, 12 / 16, 13 / 16, 13 / 16]) is None


def test_final_mean_is_over_the_last_ten_iterations_or_all_of_a_shorter_curve():
    curve = [0.0, 0.0] + [0.5] * 9 + [1.0]
    assert final_mean(curve) == pytest.approx(0.55)
    assert final_mean([0.2, 0.4]) == pytest.approx(0.3)


def test_an_unmeasurable_curve_is_a_clear_error():
    with pytest.raises(CurveError):
        steps_to_mark([], [])
    with pytest.raises(CurveError):
        steps_to_sustained_mark([100, 200], [0.5])
    with pytest.raises(CurveError):
        final_mean([])


def test_summary_rows_append_the_new_measures_and_keep_the_old_columns(tmp_path):
    from learn.experiments.sweep_summary import SUMMARY_COLUMNS, kept_rows, summary_row, write_summary
    from learn.runs.names import Cell

    old = ("run", "task", "hand", "design", "method", "seed", "friction", "steps", "final_success", "best_success",
           "steps_to_80", "eval_success", "eval_return", "wall_s")
    assert SUMMARY_COLUMNS[:len(old)] == old and SUMMARY_COLUMNS[len(old):] == ("steps_to_80_sustained",
                                                                                 "final10_success")
    cell = Cell("box", "panda", "handle", "ours", 0, 1.0, 1200)
    run = tmp_path / "runs" / cell.name
    run.mkdir(parents=True)
    touch = [0.1, 0.3, 0.5, 0.8, 0.4, 0.5, 0.6, 0.5, 0.4, 0.5, 0.6, 0.5]
    (run / "metrics.csv").write_text("iteration,env_steps,charts/success_rate,time/wall_s\n" + "".join(
        f"{k + 1},{s},{v},{k + 1.0}\n" for k, (s, v) in enumerate(zip(STEPS, touch, strict=True))))
    row = summary_row(cell, run, {"success_rate": 0.5, "mean_return": 1.0})
    assert (row["steps_to_80"], row["steps_to_80_sustained"]) == (400, None)
    assert row["final10_success"] == pytest.approx(0.53)

    # A summary written before these columns: its rows are kept, their new cells empty.
    with (tmp_path / "summary.csv").open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=old, lineterminator="\n")
        writer.writeheader()
        writer.writerow(dict.fromkeys(old, "1") | {"run": "old-run"})
    write_summary(tmp_path / "summary.csv", kept_rows(tmp_path, set(), rewritten={cell.name}) + [row])
    rows = list(csv.DictReader((tmp_path / "summary.csv").open()))
    assert list(rows[0]) == list(SUMMARY_COLUMNS)
    assert [(r["run"], r["steps_to_80"], r["steps_to_80_sustained"], r["final10_success"]) for r in rows] == [
        (cell.name, "400", "", "0.53"), ("old-run", "1", "", "")]
