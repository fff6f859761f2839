"""The print-cost estimator against PrusaSlicer's figures, and the design step that uses it."""

from __future__ import annotations

import csv
import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
from _ppo_support import tiny_config

from learn.design import print_cost, print_estimate
from learn.design.design_file import load_design
from learn.design.geometry import build_mesh
from learn.design.params import DesignError
from learn.design.print_cost import PrintCostConfig
from learn.design.spaces import get_design_space
from learn.design.strength import estimate_safety_factor
from learn.objects.catalogue import load_object
from learn.runs.config import ConfigError
from learn.sim.adapted_urdf import PrintedMass
from learn.sim.envs import AdaptationEnv, EnvConfig
from learn.training.agent import NetSpec
from learn.training.ppo import train
from learn.training.rollouts import EpisodeJob, episode_return, run_episode

SAMPLES = json.loads((Path(__file__).parent / "data" / "print_cost_samples.json").read_text())["samples"]
SITES = {"box": "face", "drawer": "face", "bucket": "rod"}


def _relative_errors(version: int) -> dict[str, np.ndarray]:
    """|estimate - slicer| / slicer of every stored sample by estimator `version`."""
    errors = {"grams": [], "minutes": []}
    for s in SAMPLES:
        params = get_design_space(s["space"]).decode(np.asarray(s["action"])).params
        cost = print_estimate.estimate(params, SITES[s["task"]], version=version)
        errors["grams"].append(abs(cost.grams - s["slicer_g"]) / s["slicer_g"])
        errors["minutes"].append(abs(cost.minutes - s["slicer_min"]) / s["slicer_min"])
    return {k: np.asarray(v) for k, v in errors.items()}


TARGETS = {"grams": 0.05, "minutes": 0.15}
"""the estimate's targets against PrusaSlicer: grams within 5 %, minutes within 15 %"""
LATEST_MAX = {"grams": 0.06, "minutes": 0.15}
"""the largest error the latest estimator may make on a stored design: the minutes' target; for grams 6 %,
as 2 of the 342 designs (a flat 18 g chain, a 43 g handle) miss 5 %, by up to 0.7 points
(benchmarks/print_cost_fit.py)"""


def test_the_stored_samples_cover_every_space_and_model_and_the_small_parts():
    assert {s["space"] for s in SAMPLES} == {"primitive", "handle", "mesh", "mesh_axes", "chain"}
    for space in {s["space"] for s in SAMPLES}:
        assert sum(s["space"] == space for s in SAMPLES) >= 30, space
    models = {print_estimate.model_key(s["space"], s["site"]) for s in SAMPLES}
    for model in models:
        assert sum(print_estimate.model_key(s["space"], s["site"]) == model for s in SAMPLES) >= 30, model
    assert sum(s["slicer_min"] < 90.0 and s["slicer_g"] < 20.0 for s in SAMPLES) >= 60  # parts the budgets allow


def test_the_latest_estimator_meets_its_error_targets_on_the_slicer_samples():
    """90 % of the stored designs within the targets, the median well inside, none beyond LATEST_MAX; every
    part the practical print time allows (sliced under 90 min) within the targets."""
    errors = _relative_errors(print_estimate.LATEST_ESTIMATOR)
    small = np.array([s["slicer_min"] < 90.0 for s in SAMPLES])
    for key, target in TARGETS.items():
        assert np.percentile(errors[key], 90) <= target, key
        assert np.median(errors[key]) <= target / 2, key
        assert errors[key].max() <= LATEST_MAX[key], key
        assert errors[key][small].max() <= target, key


def test_the_first_estimator_prices_as_it_did():
    """Version 1 is kept bit for bit, so that run folders priced with it train and evaluate as written:
    its features of every stored design are those recorded when the design was sliced, its coefficients
    the fit of the first set of samples, and the default box knob costs what it did."""
    for s in SAMPLES:
        params = get_design_space(s["space"]).decode(np.asarray(s["action"])).params
        assert print_estimate.features(params, s["site"], version=1) == s["features"]
    first = [s for s in SAMPLES if s["seed"] == 0]
    assert len(first) == 143 and print_estimate.fit(first, 1) == print_estimate.ESTIMATORS[1].coefficients
    knob = get_design_space("primitive").decode(np.zeros(3)).params
    assert print_estimate.estimate(knob, "face", version=1) == print_estimate.PrintCost(60.21481411999998, 416.5469556399999)


def test_the_latest_coefficients_are_the_fit_of_the_samples():
    fitted = print_estimate.fit(SAMPLES, print_estimate.LATEST_ESTIMATOR)
    shipped = print_estimate.ESTIMATORS[print_estimate.LATEST_ESTIMATOR].coefficients
    assert set(fitted) == set(shipped)
    for key, coefficients in fitted.items():
        for target in ("grams", "minutes"):
            assert coefficients[target] == pytest.approx(shipped[key][target], rel=1e-4, abs=1e-5), key


def test_an_estimator_that_does_not_exist_is_refused_by_name():
    params = get_design_space("primitive").decode(np.zeros(3)).params
    with pytest.raises(ValueError, match=r"no print-cost estimator 3: the versions are \[1, 2\]"):
        print_estimate.estimate(params, "face", version=3)
    for bad in (0, 3, True, 2.0, "2"):
        with pytest.raises(ValueError, match="estimator must be a print-cost estimator's version"):
            PrintCostConfig(estimator=bad).validate()
    assert PrintCostConfig().estimator == print_cost.PRACTICAL.estimator == print_estimate.LATEST_ESTIMATOR


def test_the_support_rule_is_fabs():
    """The estimate's overhang and bridge limits are those fab's printability check asks support by."""
    from fab import printability

    assert print_estimate.OVERHANG_DEG == printability.MAX_OVERHANG_DEG
    assert print_estimate.BRIDGE_MM == printability.MAX_BRIDGE_MM


def test_the_design_step_charges_and_refuses():
    cheap = EnvConfig(task="drawer", design_space="primitive", cost=PrintCostConfig(material_weight_per_g=0.5))
    env = AdaptationEnv(cheap)
    env.reset(seed=0)
    _, reward, _, _, info = env.step({"design": np.zeros(3)})
    assert reward == pytest.approx(-0.5 * info["print_cost"]["grams"]) and reward < 0
    env.close()
    budget = EnvConfig(task="drawer", design_space="primitive", cost=PrintCostConfig(max_print_min=30.0))
    env = AdaptationEnv(budget)
    env.reset(seed=0)
    with pytest.raises(DesignError, match="budget"):
        env.step({"design": np.ones(3)})  # the largest cuboid prints for hours
    env.close()


def test_a_design_further_over_the_budget_returns_less():
    """Training sees which way the budget lies: each refusal's return is the invalid-design return
    scaled by how far over the budget its design was, and a design within the budget runs."""
    env = AdaptationEnv(EnvConfig(task="drawer", design_space="primitive", cost=PrintCostConfig(max_print_min=90.0)))
    policy = NetSpec(env.obs_dim, (8,), (8,), 0.3).build()
    designs = {"largest": np.ones(3), "middle": np.zeros(3), "smallest": -np.ones(3)}
    records = {name: run_episode(env, policy, EpisodeJob(a, 0, 0, True)) for name, a in designs.items()}
    env.close()
    returns = {name: episode_return(rec, -50.0) for name, rec in records.items()}
    assert records["largest"].over_budget > records["middle"].over_budget > 0.0
    assert returns["largest"] < returns["middle"] < -50.0
    assert records["smallest"].design_error is None and len(records["smallest"].rewards) > 0
    assert returns["smallest"] == pytest.approx(float(np.sum(records["smallest"].rewards)))


def test_the_material_weight_lowers_the_learned_design_mass(tmp_path):
    grams = {}
    for weight in (0.0, 2.0):
        cfg = tiny_config(task="drawer", design="primitive", steps=1200, design_lr=0.05,
                          cost=PrintCostConfig(material_weight_per_g=weight))
        train(cfg, tmp_path / f"w{weight}", processes=False)
        design = load_design(tmp_path / f"w{weight}")
        grams[weight] = print_estimate.estimate(design.params, "face").grams
    assert grams[2.0] < grams[0.0]


def _start(space, budget_min, cost=None):
    cost = PrintCostConfig(max_print_min=budget_min) if cost is None else cost
    return print_cost.start_within_objective(space, load_object("drawer").site, "panda", cost, budget_min,
                                             PrintedMass(), space.initial_action())


def test_a_budgeted_design_starts_inside_its_budget():
    space = get_design_space("primitive")
    start = _start(space, 90.0)
    assert print_estimate.estimate(space.decode(start).params, "face").minutes <= 0.75 * 90.0
    # the usual start is over this budget, so the start moved; a budget the usual start fits keeps it
    assert print_estimate.estimate(space.decode(space.initial_action()).params, "face").minutes > 90.0
    kept = _start(space, 10_000.0)
    assert np.array_equal(kept, space.initial_action())


def test_the_practical_start_meets_every_budget_with_room():
    space, site = get_design_space("primitive"), load_object("drawer").site
    start = _start(space, 90.0, print_cost.PRACTICAL)
    params = space.decode(start).params
    cost = print_estimate.estimate(params, "face")
    assert cost.minutes <= 0.75 * 90.0 and cost.grams <= 0.75 * 20.0
    mesh = build_mesh(params, "face")
    strength = estimate_safety_factor(params, site, "panda", PrintedMass().solid_fraction(mesh))
    assert strength.safety_factor * 0.75 >= 3.0


def test_the_default_objective_is_practical_and_the_paper_keeps_its_free_design_step(tmp_path):
    """`learn train` without flags trains under 90 min, 20 g and a safety factor of 3; --preset paper and
    --no-print-budget the paper's free design step; the config says which."""
    from click.testing import CliRunner

    from learn.cli.train import train_command
    from learn.runs import folder as runs

    assert EnvConfig().cost == print_cost.PRACTICAL
    assert (print_cost.PRACTICAL.max_print_min, print_cost.PRACTICAL.max_grams,
            print_cost.PRACTICAL.min_safety_factor) == (90.0, 20.0, 3.0)
    for flags, expected in (([], print_cost.PRACTICAL), (["--no-print-budget"], print_cost.PAPER),
                            (["--preset", "paper"], print_cost.PAPER),
                            (["--max-grams", "25"], dataclasses.replace(print_cost.PRACTICAL, max_grams=25.0))):
        out = tmp_path / f"run{len(list(tmp_path.iterdir()))}"
        done = CliRunner().invoke(train_command, ["--task", "drawer", "--steps", "600", "--num-envs", "1",
                                                  "--out", str(out), *flags])
        assert done.exit_code == 0, done.output
        assert runs.load_config(out).env.cost == expected
        written = json.loads((out / "config.json").read_text())["env"]["cost"]
        assert written["max_grams"] == expected.max_grams and written["min_safety_factor"] == expected.min_safety_factor


def test_a_budget_no_design_meets_is_refused_before_any_folder_naming_what_the_space_can_reach(tmp_path):
    from click.testing import CliRunner

    from learn.cli.train import train_command

    for flags, words in ((["--max-print-min", "5"], "the quickest takes"),
                         (["--max-grams", "1"], "the lightest takes"),
                         (["--min-safety-factor", "1000"], "safety factor of 1000")):
        done = CliRunner().invoke(train_command, ["--task", "drawer", "--out", str(tmp_path / "run"), *flags])
        assert done.exit_code != 0 and words in done.output and "Traceback" not in done.output, done.output
        assert not (tmp_path / "run").exists()
    done = CliRunner().invoke(train_command, ["--task", "drawer", "--max-grams", "nan", "--out", str(tmp_path / "r")])
    assert done.exit_code == 2 and not (tmp_path / "r").exists()


def test_designs_under_the_strength_floor_are_refused_and_the_estimate_is_more_cautious_than_fab(tmp_path):
    """The design step's estimate (tip load, a cone of directions) against fab's check of the exported
    part under the same load limit along the pull: the estimate never passes a part fab would fail."""
    from fab import strength
    from fab.export import build_and_check
    from fab.options import FabOptions
    from learn.design.design_file import load_design, write_design
    from learn.design.params import PrimitiveParams

    site = load_object("drawer").site
    for width_m, length_m in ((0.016, 0.08), (0.02, 0.04), (0.03, 0.05), (0.016, 0.06)):
        params = PrimitiveParams("cylinder", width_m, length_m)
        mesh = build_mesh(params, "face")
        estimate = estimate_safety_factor(params, site, "panda", PrintedMass().solid_fraction(mesh))
        run = tmp_path / f"strength-{width_m}-{length_m}"
        write_design(run, "drawer", "panda", params)
        checked, _ = build_and_check(load_design(run), FabOptions())
        piece = checked.pieces[0]
        tip = (0.0, 0.0, length_m * 1000.0 - 4.0)
        load = strength.LoadCase((0.0, 0.0, 70.0), tip, 70.0, 70.0, 0, 0)
        holes = checked.part.mount_info.get("screw_holes_mm", ())
        fab_checks = strength.check_piece_strength("part", piece.mesh_mm, piece.orientation.transform, load, 0.2,
                                                   PrintedMass().solid_fraction(mesh), holes)
        fab_factor = min(c.value for c in fab_checks if c.value is not None)
        assert estimate.safety_factor <= fab_factor * 1.05, (params, estimate, fab_factor)
        cost = dataclasses.replace(print_cost.PAPER, min_safety_factor=3.0)
        if estimate.safety_factor < 3.0:
            with pytest.raises(print_cost.StrengthFloorError, match="strength floor"):
                print_cost.check_design(params, site, "panda", cost, 0.0, PrintedMass())
        else:
            print_cost.check_design(params, site, "panda", cost, 0.0, PrintedMass())


def test_training_under_a_budget_starts_inside_it_and_a_budget_no_design_meets_is_a_clear_error(tmp_path):
    cfg = tiny_config(task="drawer", design="primitive", steps=200, cost=PrintCostConfig(max_print_min=90.0))
    train(cfg, tmp_path / "budget", processes=False)
    with open(tmp_path / "budget" / "metrics.csv", newline="") as f:
        start = np.asarray(json.loads(next(csv.DictReader(f))["design/action"]))
    assert print_estimate.estimate(get_design_space("primitive").decode(start).params, "face").minutes < 90.0
    tiny = tiny_config(task="drawer", design="primitive", steps=200, cost=PrintCostConfig(max_print_min=1.0))
    with pytest.raises(ConfigError, match="no primitive design"):
        train(tiny, tmp_path / "tiny", processes=False)
    assert not (tmp_path / "tiny" / "metrics.csv").exists()


def test_a_refusal_just_over_the_budget_can_cost_no_more_than_a_failed_episode():
    """refusal_at_budget = 0: the return of a refused design starts at zero at the budget and falls by
    one invalid-design return per budget further over; the default (1) starts at a full one."""
    returns = {}
    for at_budget in (1.0, 0.0):
        cost = PrintCostConfig(max_print_min=90.0, refusal_at_budget=at_budget)
        env = AdaptationEnv(EnvConfig(task="drawer", design_space="primitive", cost=cost))
        policy = NetSpec(env.obs_dim, (8,), (8,), 0.3).build()
        record = run_episode(env, policy, EpisodeJob(np.zeros(3), 0, 0, True))
        env.close()
        returns[at_budget] = episode_return(record, -50.0)
        assert record.design_error is not None and record.over_budget > 0.0
        assert returns[at_budget] == pytest.approx(-50.0 * (at_budget + record.over_budget))
    assert returns[1.0] == pytest.approx(returns[0.0] - 50.0)
    with pytest.raises(ValueError, match="refusal_at_budget"):
        PrintCostConfig(max_print_min=90.0, refusal_at_budget=-1.0).validate()


def test_an_annealed_budget_tightens_from_loose_to_the_budget():
    cost = PrintCostConfig(max_print_min=90.0, refusal_at_budget=0.0, budget_anneal_steps=1000)
    budgets = [print_cost.annealed_budget_min(cost, 200.0, steps) for steps in (0, 500, 1000, 5000)]
    assert budgets == pytest.approx([300.0, 195.0, 90.0, 90.0])
    assert print_cost.annealed_budget_min(cost, 20.0, 0) == 90.0  # never looser than needed, never tighter
    held = PrintCostConfig(max_print_min=90.0)
    assert print_cost.annealed_budget_min(held, 200.0, 0) == 90.0
    for bad in (PrintCostConfig(budget_anneal_steps=1000), PrintCostConfig(max_print_min=90.0, budget_anneal_steps=-1),
                PrintCostConfig(max_print_min=90.0, budget_anneal_steps=1.5)):
        with pytest.raises(ValueError, match="budget_anneal_steps"):
            bad.validate()


def test_an_episode_can_carry_its_own_budget():
    """The annealed budget reaches the design step through the episode (reset options), and a bad
    one is a clear error."""
    env = AdaptationEnv(EnvConfig(task="drawer", design_space="primitive", cost=PrintCostConfig(max_print_min=90.0)))
    policy = NetSpec(env.obs_dim, (8,), (8,), 0.3).build()
    held = run_episode(env, policy, EpisodeJob(np.zeros(3), 0, 0, True))
    loose = run_episode(env, policy, EpisodeJob(np.zeros(3), 0, 0, True, 100_000.0))
    assert held.design_error is not None and loose.design_error is None and len(loose.rewards) > 0
    with pytest.raises(ValueError, match="max_print_min"):
        env.reset(seed=0, options={"max_print_min": float("nan")})
    env.close()


def test_training_with_an_annealed_budget_logs_it_shrinking(tmp_path):
    cost = PrintCostConfig(max_print_min=90.0, refusal_at_budget=0.0, budget_anneal_steps=400)
    cfg = tiny_config(task="drawer", design="primitive", steps=600, cost=cost)
    train(cfg, tmp_path / "anneal", processes=False)
    with open(tmp_path / "anneal" / "metrics.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    budgets = [float(r["cost/budget_min"]) for r in rows]
    space = get_design_space("primitive")
    start_min = print_estimate.estimate(space.decode(space.initial_action()).params, "face").minutes
    assert budgets[0] == pytest.approx(1.5 * start_min, rel=1e-3)  # loose around the usual start
    # refused episodes take no steps, so an iteration that refuses everything leaves the budget as it is
    assert np.all(np.diff(budgets) <= 0) and budgets[0] > budgets[-1] == 90.0
    start = np.asarray(json.loads(rows[0]["design/action"]))
    assert print_estimate.estimate(space.decode(start).params, "face").minutes > 90.0  # not moved inside
    with pytest.raises(ConfigError, match="learned design"):
        train(tiny_config(task="drawer", design="primitive", method="random", steps=200, cost=cost),
              tmp_path / "random", processes=False)
