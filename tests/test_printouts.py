"""`fab printouts`: the best run of each environment, exported and verified, its run carried along; a clear
error and nothing written for a results folder without finished runs."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from results_helpers import FLAT, RISING, write_run

from fab.printouts import (
    PrintoutError,
    PrintoutOptions,
    candidates,
    carried_runs,
    estimated_print_min,
    load_runs,
    make_printouts,
    ranking_lines,
    setting_text,
    with_carried,
)

REPO = Path(__file__).resolve().parent.parent
TRAINED = REPO / "tests" / "data" / "runs" / "drawer_primitive"  # the main job's 40k-step drawer knob
FAST = [0.5, 0.9, 1.0, 1.0, 1.0]  # 80 % at 400 steps (RISING: at 600)


def _with_policy(run: Path) -> Path:
    (run / "policy.pt").write_bytes(b"")  # only its presence is read when choosing
    return run


def test_the_best_run_with_a_design_of_its_own_is_chosen(tmp_path):
    _with_policy(write_run(tmp_path, "drawer", "panda", "primitive", "ours", 0, 0.9, RISING))
    _with_policy(write_run(tmp_path, "drawer", "panda", "primitive", "random", 0, 0.9, FAST))  # same, sooner at 80 %
    _with_policy(write_run(tmp_path, "drawer", "panda", "primitive", "ours", 1, 1.0, RISING, price=1.0))  # budget
    _with_policy(write_run(tmp_path, "drawer", "panda", "primitive", "control-up", 0, 1.0, RISING))  # no design
    _with_policy(write_run(tmp_path, "drawer", "panda", "none", "ours", 0, 1.0, RISING))  # no adaptation
    write_run(tmp_path, "drawer", "panda", "primitive", "ours", 2, 1.0, RISING)  # no policy.pt
    _with_policy(write_run(tmp_path, "drawer", "panda", "primitive", "cmaes", 0, 0.5, RISING))  # below 0.8
    ranked = candidates(load_runs([tmp_path]), "drawer", "panda", min_success=0.8)
    assert [r.name for r in ranked] == ["drawer-panda-primitive-ours-s1-f1-w1-b0-e2",  # a budget's run counts too
                                        "drawer-panda-primitive-random-s0-f1", "drawer-panda-primitive-ours-s0-f1"]
    assert [setting_text(r) for r in ranked[:2]] == ["print budget", "paper's free design step"]


def test_a_part_within_two_hours_comes_first_then_the_shorter_print_among_equals(tmp_path):
    """The drawer knob at action 0.9 is a 58 x 115 mm cuboid (about a day on the Ender-3), at -0.6 a
    25 x 40 mm cylinder (under 2 h): the small ones come first, even at less success; among parts that
    work as well the small one wins although it reached 80 % later."""
    _with_policy(write_run(tmp_path, "drawer", "panda", "primitive", "ours", 0, 1.0, FAST, action=0.9))
    _with_policy(write_run(tmp_path, "drawer", "panda", "primitive", "ours", 1, 1.0, RISING, action=-0.6))
    _with_policy(write_run(tmp_path, "drawer", "panda", "primitive", "ours", 2, 0.98, FAST, action=-0.6))  # 1 fewer
    ranked = candidates(load_runs([tmp_path]), "drawer", "panda", min_success=0.8)
    assert [r.name[-5:] for r in ranked] == ["s1-f1", "s2-f1", "s0-f1"]  # within 2 h first, though less successful
    assert estimated_print_min(ranked[0]) < 120.0 < 600.0 < estimated_print_min(ranked[2])
    longer_allowed = candidates(load_runs([tmp_path]), "drawer", "panda", min_success=0.8, max_print_min=1e6)
    assert [r.name[-5:] for r in longer_allowed] == ["s1-f1", "s0-f1", "s2-f1"]


def test_list_shows_the_order_and_why_a_run_cannot_be_tried(tmp_path):
    _with_policy(write_run(tmp_path, "drawer", "panda", "primitive", "ours", 0, 1.0, FAST, action=0.9))
    _with_policy(write_run(tmp_path, "drawer", "panda", "primitive", "ours", 1, 1.0, RISING, action=-0.6))
    write_run(tmp_path, "drawer", "panda", "primitive", "random", 0, 1.0, RISING, action=-0.9)  # no policy
    _with_policy(write_run(tmp_path, "drawer", "panda", "primitive", "cmaes", 0, 0.5, RISING))
    lines = ranking_lines([tmp_path], tmp_path / "printouts")
    start = lines.index("drawer-panda: 2 candidate(s) of 4 run(s) with a design")
    block = lines[start + 1:start + 5]
    assert [line.split()[-1] if "(" not in line else line.split("(")[-1] for line in block] == [
        "drawer-panda-primitive-ours-s1-f1", "drawer-panda-primitive-ours-s0-f1", "no policy.pt here)",
        "below the least success)"]
    assert "bucket-barrett: 0 candidate(s) of 0 run(s) with a design" in lines


def test_a_run_carried_by_earlier_printouts_stays_a_candidate(tmp_path):
    """results/ keeps no policies: on a fresh clone the carried run is the one that can be exported again."""
    bare = write_run(tmp_path / "results", "drawer", "panda", "primitive", "ours", 0, 1.0, RISING)  # no policy here
    carried = tmp_path / "printouts" / "drawer-panda" / bare.name
    shutil.copytree(bare, carried)
    _with_policy(carried)
    runs = with_carried(load_runs([tmp_path / "results"]), carried_runs(tmp_path / "printouts"))
    (chosen,) = candidates(runs, "drawer", "panda", min_success=0.8)
    assert chosen.run_dir == carried


def test_environments_without_a_qualifying_run_get_a_line_and_lose_a_stale_part(tmp_path):
    _with_policy(write_run(tmp_path / "results", "box", "panda", "handle", "ours", 0, 0.5, FLAT))
    stale = tmp_path / "printouts" / "box-panda"
    stale.mkdir(parents=True)
    (stale / "report.json").write_text("{}")
    made = make_printouts([tmp_path / "results"], tmp_path / "printouts", PrintoutOptions(slice=False))
    assert [p.run for p in made] == [None] * 6 and not stale.exists()
    readme = (tmp_path / "printouts" / "README.md").read_text()
    assert ("| box-panda | no part: no run reaches 0.8 evaluation success yet (best: "
            "`box-panda-handle-ours-s0-f1`, 0.50) |") in readme
    assert "| drawer-barrett | no part: no finished free run with a design of its own yet |" in readme
    assert sorted(p.name for p in (tmp_path / "printouts").iterdir()) == ["README.md"]


def _fake_export(weakest: dict):
    """export_verified's stand-in: a verified part whose weakest strength check is `weakest[seed]`
    (a layer check for a factor of at least 0.4, else the glued joint)."""
    def export(run, staging, options):
        folder = staging / run.name
        folder.mkdir()
        factor = weakest[run.cell.seed]
        check = "strength_layers_part" if factor >= 0.4 else "strength_joint_part"
        report = {"run_dir": run.name,
                  "strength": {"checks": [{"name": check, "value": factor}, {"name": "strength_x", "value": None}]},
                "parity": {"ratio": 1.0, "exported_success": 1.0, "ideal_success": 1.0, "robust_success": 1.0,
                           "open_loop_success": 1.0},
                "params": {}, "design_space": "primitive", "pieces": [{"size_mm": [20, 30, 40]}],
                "simulation": {"mass_kg": 0.02}}
        (folder / "report.json").write_text(json.dumps(report))
        shutil.copytree(run.run_dir, folder / run.name)  # the run carried along
        return report
    return export


def _four_drawer_runs(results: Path) -> None:
    for seed, success in enumerate((1.0, 0.98, 0.96, 0.9)):  # tried in seed order
        _with_policy(write_run(results, "drawer", "panda", "primitive", "ours", seed, success, RISING))


def test_a_part_predicted_to_break_gives_way_to_the_next_that_holds(tmp_path, monkeypatch):
    _four_drawer_runs(tmp_path / "results")
    monkeypatch.setattr("fab.printouts.export_verified", _fake_export({0: 0.09, 1: 4.0, 2: 0.5, 3: 5.0}))
    made = make_printouts([tmp_path / "results"], tmp_path / "printouts", PrintoutOptions(slice=False))
    (part,) = [p for p in made if p.run is not None]
    assert part.run.name == "drawer-panda-primitive-ours-s1-f1"
    assert part.rejected == (("drawer-panda-primitive-ours-s0-f1", "predicted to break under the design load: "
                              "strength_joint_part safety factor 0.09 (< 3)"),)
    assert sorted(p.name for p in (tmp_path / "printouts").iterdir()) == ["README.md", "drawer-panda"]
    readme = (tmp_path / "printouts" / "README.md").read_text()
    assert "| 1.00 | 4.00 (layers) | not sliced |" in readme
    assert "- drawer-panda: `drawer-panda-primitive-ours-s0-f1`: predicted to break" in readme


def test_a_part_below_the_strength_floor_is_not_printed(tmp_path, monkeypatch):
    _four_drawer_runs(tmp_path / "results")
    monkeypatch.setattr("fab.printouts.export_verified", _fake_export({0: 0.09, 1: 0.6, 2: 2.9, 3: 5.0}))
    made = make_printouts([tmp_path / "results"], tmp_path / "printouts", PrintoutOptions(slice=False, tries=3))
    assert not [p for p in made if p.run is not None]  # seed 3 holds, but lies beyond the 3 tries
    assert not (tmp_path / "printouts" / "drawer-panda").exists()


def test_with_allow_weak_the_strongest_tried_is_printed_with_a_warning(tmp_path, monkeypatch):
    _four_drawer_runs(tmp_path / "results")
    monkeypatch.setattr("fab.printouts.export_verified", _fake_export({0: 0.09, 1: 0.6, 2: 0.5, 3: 5.0}))
    options = PrintoutOptions(slice=False, tries=3, min_strength=1.0, allow_weak=True)
    made = make_printouts([tmp_path / "results"], tmp_path / "printouts", options)
    (part,) = [p for p in made if p.run is not None]
    assert part.run.name == "drawer-panda-primitive-ours-s1-f1"  # seed 3 (holds) lies beyond the 3 tries
    assert [name for name, _ in part.rejected] == ["drawer-panda-primitive-ours-s0-f1",
                                                   "drawer-panda-primitive-ours-s2-f1"]
    assert "| 0.60 (layers, below 1: may break) |" in (tmp_path / "printouts" / "README.md").read_text()


def test_a_carried_part_that_holds_is_not_replaced_by_a_weaker_one(tmp_path, monkeypatch):
    """Better-ranked new runs all break: the part the last printouts carry is tried past the --tries
    budget, and kept, where the strongest of the weak ones would otherwise be printed."""
    _four_drawer_runs(tmp_path / "results")
    _with_policy(write_run(tmp_path / "results", "drawer", "panda", "primitive", "ours", 4, 0.85, RISING))
    kept = tmp_path / "results" / "runs" / "drawer-panda-primitive-ours-s4-f1"
    shutil.copytree(kept, tmp_path / "printouts" / "drawer-panda" / kept.name)
    monkeypatch.setattr("fab.printouts.export_verified", _fake_export({0: 0.09, 1: 0.6, 2: 0.5, 3: 5.0, 4: 2.0}))
    made = make_printouts([tmp_path / "results"], tmp_path / "printouts",
                          PrintoutOptions(slice=False, tries=3, min_strength=1.0, allow_weak=True))
    (part,) = [p for p in made if p.run is not None]
    assert part.run.name == "drawer-panda-primitive-ours-s4-f1"  # seed 3 holds too, but is neither tried nor carried
    assert [name for name, _ in part.rejected] == [f"drawer-panda-primitive-ours-s{seed}-f1" for seed in (0, 1, 2)]
    assert "| 2.00 (layers) |" in (tmp_path / "printouts" / "README.md").read_text()


@pytest.mark.parametrize("make", ["missing", "empty", "unfinished"])
def test_no_finished_runs_is_a_clear_error_and_writes_nothing(tmp_path, make):
    results = tmp_path / "results"
    if make != "missing":
        results.mkdir()
    if make == "unfinished":
        write_run(results, "box", "panda", "handle", "ours", 0, 0.0, FLAT, finished=False)
    done = subprocess.run([sys.executable, "-m", "fab.cli", "printouts", str(results), "--out", str(tmp_path / "out")],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 1 and "Traceback" not in done.stderr, done.stderr
    assert ("does not exist" if make == "missing" else "no finished run") in done.stderr
    assert not (tmp_path / "out").exists()


def test_printouts_export_verify_and_carry_the_run(tmp_path):
    run = write_run(tmp_path / "results", "drawer", "panda", "primitive", "ours", 0, 1.0, RISING)
    for name in ("config.json", "design.json", "policy.pt"):
        shutil.copy2(TRAINED / name, run / name)
    out = tmp_path / "printouts"
    # 3 episodes at a fraction of 0.5: the fixture's trajectories replay open loop in 2 of its first 3
    # seeds (tests/test_fab_verify.py), none of 1
    made = make_printouts([tmp_path / "results"], out, PrintoutOptions(episodes=3, trajectory_fraction=0.5,
                                                                        workers=2, slice=False))
    (part,) = [p for p in made if p.run is not None]
    folder = out / "drawer-panda"
    report = json.loads((folder / "report.json").read_text())
    assert part.env == "drawer-panda" and report["run"] == run.name and report["parity"]["verdict"] == "pass"
    assert (folder / f"{run.name}_part.stl").is_file() and (folder / "part.png").is_file()
    carried = folder / run.name
    assert sorted(p.name for p in carried.iterdir()) == ["config.json", "design.json", "eval.json", "metrics.csv",
                                                          "policy.pt"]
    assert not list(folder.glob("*.gcode")) and not list(out.glob(".printouts.tmp-*"))
    row = f"| drawer-panda | [drawer-panda/](drawer-panda/), [assembly page](drawer-panda/assembly.pdf) | `{run.name}`"
    assert row in (out / "README.md").read_text()
    # A fresh clone has the export folder but not the results: verify finds the run it carries.
    shutil.rmtree(tmp_path / "results")
    from fab.handoff import resolve_run

    assert resolve_run(report, None, folder) == carried
    # and it names that copy, not the folder it came from: nothing in the report is this machine's path
    assert report["run_dir"] == report["parity"]["run_dir"] == run.name
    assert str(tmp_path) not in (folder / "report.json").read_text()


def test_an_example_objects_runs_get_an_environment_after_the_built_in_six(tmp_path):
    _with_policy(write_run(tmp_path, "lever", "panda", "primitive", "ours", 0, 0.95, RISING, action=-0.6))
    lines = ranking_lines([tmp_path], tmp_path / "printouts")
    headers = [line for line in lines if not line.startswith(" ")]
    assert len(headers) == 7 and headers[-1] == "lever-panda: 1 candidate(s) of 1 run(s) with a design"


def test_env_remakes_only_the_named_environment_and_keeps_the_others(tmp_path, monkeypatch):
    """The lever's part is made; the drawer's folder, made earlier, stays byte for byte and README.md
    still lists it, with the run it turned down then."""
    results = tmp_path / "results"
    _four_drawer_runs(results)
    monkeypatch.setattr("fab.printouts.export_verified", _fake_export({0: 0.09, 1: 4.0, 2: 0.5, 3: 5.0, 4: 5.0}))
    out = tmp_path / "printouts"
    make_printouts([results], out, PrintoutOptions(slice=False))
    before = {p.name: p.read_bytes() for p in (out / "drawer-panda").rglob("*") if p.is_file()}
    _with_policy(write_run(results, "lever", "panda", "primitive", "ours", 3, 0.95, RISING, action=-0.6))
    _with_policy(write_run(results, "drawer", "panda", "primitive", "ours", 4, 1.0, RISING))  # would rank first

    made = make_printouts([results], out, PrintoutOptions(slice=False), only=("lever-panda",))
    assert {p.env: p.run.name for p in made if p.run} == {"drawer-panda": "drawer-panda-primitive-ours-s1-f1",
                                                         "lever-panda": "lever-panda-primitive-ours-s3-f1"}
    assert {p.name: p.read_bytes() for p in (out / "drawer-panda").rglob("*") if p.is_file()} == before
    readme = (out / "README.md").read_text()
    assert "| lever-panda | [lever-panda/](lever-panda/) |" in readme
    assert "- drawer-panda: `drawer-panda-primitive-ours-s0-f1`: predicted to break" in readme
    (out / "README.md").unlink()  # printouts copied together from apart: README.md from what is there
    monkeypatch.setattr("fab.printouts.export_verified", None)  # nothing is exported
    make_printouts([results], out, PrintoutOptions(slice=False), readme_only=True)
    assert (out / "README.md").read_text() == readme
    with pytest.raises(PrintoutError, match="--env kettle-panda: no runs of it here"):
        make_printouts([results], out, PrintoutOptions(slice=False), only=("kettle-panda",))


def test_a_part_the_fingers_never_touch_is_turned_down(tmp_path, monkeypatch):
    """A policy that works the object past its part (the lever pushed by its bar) proves nothing about it."""
    _four_drawer_runs(tmp_path / "results")
    untouched = _fake_export({0: 5.0, 1: 4.0, 2: 0.5, 3: 5.0})

    def export(run, staging, options):
        report = untouched(run, staging, options)
        if run.cell.seed == 0:
            report["strength"] = {"load": None, "checks": [], "reason": "the fingers never touched the part"}
        return report

    monkeypatch.setattr("fab.printouts.export_verified", export)
    made = make_printouts([tmp_path / "results"], tmp_path / "printouts", PrintoutOptions(slice=False))
    (part,) = [p for p in made if p.run is not None]
    assert part.run.name == "drawer-panda-primitive-ours-s1-f1"
    assert part.rejected == (("drawer-panda-primitive-ours-s0-f1", "the fingers never touched the part in "
                              "verification: the policy does the task without it"),)
