"""`learn report`: RESULTS.md from a tiny constructed results folder, with verdicts that follow the numbers."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from results_helpers import FLAT, RISING, write_run

from learn.experiments.claims import EVAL, FOR, INCONCLUSIVE, STEPS80
from learn.experiments.sweep_spec import load_spec
from learn.runs.records import load_results


@pytest.fixture()
def results(tmp_path):
    """drawer-panda primitive: ours clearly above random and no adaptation (3 seeds each); box-panda handle:
    ours below CMA-ES and below no adaptation; a priced run; one run still training."""
    for seed, (ours, random) in enumerate([(0.90, 0.10), (0.95, 0.20), (1.00, 0.15)]):
        write_run(tmp_path, "drawer", "panda", "primitive", "ours", seed, ours, RISING)
        write_run(tmp_path, "drawer", "panda", "primitive", "random", seed, random, FLAT)
        write_run(tmp_path, "drawer", "panda", "none", "ours", seed, 0.0, FLAT)
        write_run(tmp_path, "box", "panda", "handle", "ours", seed, [0.2, 0.3, 0.25][seed], FLAT)
        write_run(tmp_path, "box", "panda", "handle", "cmaes", seed, [0.9, 0.95, 1.0][seed], RISING)
        write_run(tmp_path, "box", "panda", "none", "ours", seed, [0.5, 0.6, 0.55][seed], FLAT)
    write_run(tmp_path, "drawer", "panda", "primitive", "ours", 0, 0.4, FLAT, price=1.0)
    write_run(tmp_path, "drawer", "panda", "primitive", "ours", 3, 0.0, FLAT, finished=False)
    spec = tmp_path / "tiny.toml"
    spec.write_text('name = "tiny"\nobjective = "paper"\ntasks = ["drawer"]\nhands = ["panda"]\n'
                    'designs = ["primitive"]\nmethods = ["ours", "random"]\nseeds = [0, 1, 2, 3]\n')
    return tmp_path


def _verdicts(text: str) -> dict[str, str]:
    rows = [line.split(" | ") for line in text.splitlines() if line.startswith("| ") and "**" in line]
    return {cells[0].lstrip("| "): cells[1].split("**")[1] for cells in rows}


def test_report_verdicts_follow_the_numbers(results):
    done = subprocess.run([sys.executable, "-m", "learn.cli.main", "report", str(results), "--out", str(results / "docs"),
                           "--spec", str(results / "tiny.toml")], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    text = (results / "docs" / "RESULTS.md").read_text()
    verdicts = _verdicts(text)
    assert verdicts["Optimised beats random, every task and design space"] == "agrees (1 of 1, none against)"
    # ours reaches 80 % at 600 steps on every seed, random never (its 1000-step budget)
    assert verdicts["Optimised beats random in sample efficiency, every task and design space"] == (
        "agrees (1 of 1, none against)")
    assert verdicts["Ours beats CMA-ES in converged performance"] == "against (1 of 1, none for)"
    assert verdicts["Ours beats CMA-ES in sample efficiency"] == "against (1 of 1, none for)"
    assert verdicts["Adaptations beat no adaptation"] == "mixed (1 for, 1 against of 2)"  # drawer for, box against
    assert verdicts["At low friction the gap between ours and random is larger"] == "not yet run"
    assert verdicts["Meshes are worst"] == "not yet run"
    assert ("1 of 17 comparisons run, 3 seed(s) a group; Welch's t-test, Holm over a family of 1: 1 for, "
            "0 inconclusive, 0 against") in text
    assert ("| Optimised beats random, every task and design space | **agrees (1 of 1, none against)** *so far* |"
            in text)
    row = next(line for line in text.splitlines() if line.startswith("| drawer-panda primitive: ours vs random | eval"))
    assert "| 0.95 +- 0.03 (3 seeds) | 0.15 +- 0.03 (3 seeds) | +0.80 [+0.69, +0.91] | < 0.001 | < 0.001 | for |" in row
    # seeds 0-2 finished, seed 3's ours training, its random not: two runs of the spec's steps left
    steps = load_spec(results / "tiny.toml").steps
    assert f"| `tiny.toml` | 8 | 6 | 1 | 1 | {2 * steps / 1e6:.2f}M |" in text
    assert f"{2 * steps / 1e6:.2f}M environment steps left in all, 2 runs" in text
    priced = text.split("## Variants of the paper's setting")[1]
    assert "| drawer-panda | primitive | ours | w1-b0-e2 | 0 | 0.40 | 0.40 [0.28, 0.54] |" in priced
    assert priced.rstrip().endswith("| 0.95 +- 0.03 |")  # its counterpart in the paper's setting
    # ours' RISING curve touches 0.9 at 600 steps but its 5 iterations average 0.7: first yes, sustained never
    drawer = text.split("### drawer-panda")[1].splitlines()
    ours = next(line for line in drawer if line.startswith("| primitive | ours"))
    assert "| 0.95 +- 0.03 | 0.90 [0.79, 0.96]; " in ours and "; 1.00 [0.93, 1.00] |" in ours  # 45 and 50 of 50
    assert "| 1k +- 0k (3/3) | never (0/3) |" in ours
    assert (results / "docs" / "fig3_success.png").is_file() and "![fig3_success](fig3_success.png)" in text
    assert "skipped fig4_low_friction.png" in done.stdout and "not drawn, none of its runs" in text


def test_a_run_with_its_own_ppo_settings_is_a_variant(results):
    """A spec's [ppo] table makes a variant, read from config.json (a folder renamed by hand still counts)."""
    from learn.experiments.claims import paper_claims
    from learn.experiments.groups import group_runs

    run = write_run(results / "more", "box", "panda", "handle", "random", 0, 1.0, RISING)
    config = json.loads((run / "config.json").read_text())
    config["ppo"]["policy_lr"] = 1e-4
    (run / "config.json").write_text(json.dumps(config))
    records = load_results(results).runs + load_results(results / "more").runs
    (tuned,) = [r for r in records if r.run_dir == run]
    assert tuned.variant and tuned.setting == "ppo.policy_lr=0.0001"
    claims = {c.title: c for c in paper_claims(group_runs(records))}
    assert not any(c.label.startswith("box-panda handle") for c in claims["Optimised beats random, every task and "
                                                                         "design space"].run)


def test_a_report_over_two_folders_counts_both(results):
    more = results.parent / "more"
    tuned = write_run(more, "box", "panda", "handle", "random", 0, 1.0, RISING)
    config = json.loads((tuned / "config.json").read_text())
    config["ppo"]["policy_lr"] = 1e-4
    (tuned / "config.json").write_text(json.dumps(config))
    done = subprocess.run([sys.executable, "-m", "learn.cli.main", "report", str(results), str(more), "--out",
                           str(results / "docs"), "--spec", str(results / "tiny.toml")],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    text = (results / "docs" / "RESULTS.md").read_text()
    assert f"learn report {results} {more} --out" in text
    assert "20 finished runs (18 in the paper's setting, 2 variants)" in text
    assert "| box-panda | handle | random | ppo.policy_lr=0.0001 | 0 |" in text


def test_priced_runs_stay_out_of_the_claims(results):
    from learn.experiments.claims import paper_claims
    from learn.experiments.groups import group_runs

    claims = {c.title: c for c in paper_claims(group_runs(load_results(results).runs))}
    (row,) = [c for c in claims["Optimised beats random, every task and design space"].run]
    assert row.claimed.group.n == 3 and row.claimed.mean == pytest.approx(0.95)


def test_report_without_runs_is_a_clear_error(tmp_path):
    done = subprocess.run([sys.executable, "-m", "learn.cli.main", "report", str(tmp_path), "--out", str(tmp_path / "d")],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 1 and "no finished run" in done.stderr and "Traceback" not in done.stderr
    assert not (tmp_path / "d").exists()


def test_design_space_claims_are_read_as_evaluation_and_as_sample_efficiency(results):
    """Both spaces solve the drawer in evaluation (a tie), but the mesh learns slower: the sample-efficiency
    reading of "primitives are best for the drawer" tells them apart."""
    from learn.experiments.claims import paper_claims
    from learn.experiments.groups import group_runs

    slow = [0.0, 0.1, 0.3, 0.6, 0.9]  # 80 % at 1000 steps, primitive's RISING at 600
    for seed in range(3):
        write_run(results, "drawer", "panda", "mesh", "ours", seed, [0.90, 0.95, 1.00][seed], slow)
    claims = {c.title: c for c in paper_claims(group_runs(load_results(results).runs))}
    by_eval, by_steps = (claims["Primitives are best for the drawer"],
                         claims["Primitives are best for the drawer, in sample efficiency"])
    assert [c.measure for c in by_eval.run] == [EVAL] and by_eval.outcomes == [INCONCLUSIVE]
    assert [c.measure for c in by_steps.run] == [STEPS80] and by_steps.outcomes == [FOR]
    assert claims["Meshes are worst, in sample efficiency"].verdict == "agrees (1 of 1, none against)"

def test_the_committed_results_md_is_what_learn_report_makes_of_results(monkeypatch):
    """docs/RESULTS.md is generated: regenerate it (`learn report results/campaign --out docs`) whenever a run,
    a spec or the report changes. The figures are not redrawn here; the document only names them."""
    from learn.experiments.report import FIGURES, render_report, shipped_specs
    from learn.runs.records import load_all

    repo = Path(__file__).resolve().parent.parent
    monkeypatch.chdir(repo)  # the document names the results folder as given
    folder = load_all([Path("results/campaign")])
    drawn = {name: (repo / "docs" / name).is_file() for name in FIGURES}
    text = render_report(folder, "learn report results/campaign --out docs", shipped_specs(), drawn)
    assert text == (repo / "docs" / "RESULTS.md").read_text()


def test_up_cmaes_steps_to_80_are_given_with_and_without_its_control_up_run(tmp_path):
    """Up-cmaes counts its Control UP run's steps first (the paper's accounting); the report also gives its
    own, from that run found beside it by name (the config's path is the training machine's)."""
    import shutil

    from learn.experiments.report import _to80_cell

    up = write_run(tmp_path, "box", "panda", "handle", "control-up", 0, 0.5, FLAT)  # ends at 1000 steps
    run = write_run(tmp_path, "box", "panda", "handle", "ours", 0, 0.9, RISING)
    config = json.loads((run / "config.json").read_text())
    config["method"], config["cmaes"]["up_run"] = "up-cmaes", f"/another/machine/runs/{up.name}"
    (run / "config.json").write_text(json.dumps(config))
    header, *rows = (run / "metrics.csv").read_text().splitlines()
    rows = [",".join([r.split(",")[0], str(int(r.split(",")[1]) + 1000), *r.split(",")[2:]]) for r in rows]
    (run / "metrics.csv").write_text("\n".join([header, *rows]) + "\n")
    (searched,) = [r for r in load_results(tmp_path).runs if r.cell.method == "up-cmaes"]
    assert (searched.start_steps, searched.steps_to_80, searched.own_steps_to_80) == (1000, 1600, 600)
    assert _to80_cell([searched]) == "2k (1/1); its own steps alone: 0.6k"
    shutil.rmtree(up)
    (searched,) = load_results(tmp_path).runs
    assert searched.start_steps is None and "its own steps unknown" in _to80_cell([searched])
