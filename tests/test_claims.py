"""The claims' tests over seeds (`learn.experiments.seed_stats`) and their verdicts (`learn.experiments.claims`) on synthetic groups."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from learn.experiments.claims import (
    ABOVE_ZERO,
    AGAINST,
    EVAL,
    FOR,
    GAP,
    INCONCLUSIVE,
    SEEDS_PER_CELL,
    STEPS80,
    Claim,
    Comparison,
    Group,
    Side,
)
from learn.experiments.seed_stats import holm_adjust, welch_test, wilson_interval


def ev(*rates, episodes=50) -> Side:
    """Evaluation success of one seed per rate, over `episodes` episodes each."""
    return Side(Group(tuple(rates), successes=tuple(round(r * episodes) for r in rates),
                      episodes=(episodes,) * len(rates)))


def steps(*at, budget=160_000.0) -> Side:
    """Steps to 80 % per seed; None: never reached it in `budget` steps (a number or one per seed)."""
    budgets = budget if isinstance(budget, tuple) else (budget,) * len(at)
    return Side(Group(tuple(b if s is None else float(s) for s, b in zip(at, budgets, strict=True)),
                      tuple(s is not None for s in at), budgets))


def claim(*comparisons, any_suffices=False) -> Claim:
    return Claim("t", "paper", tuple(comparisons), any_suffices=any_suffices)


# ---------------------------------------------------------------------------------------- seed_stats
def test_wilson_interval_matches_the_textbook_and_is_exact_at_the_ends():
    assert wilson_interval(48, 50) == pytest.approx((0.8654, 0.9890), abs=1e-4)
    assert wilson_interval(0, 50) == (0.0, pytest.approx(0.0713, abs=1e-4))  # lower end exactly 0
    assert wilson_interval(50, 50)[1] == 1.0
    assert wilson_interval(1, 50)[0] > 0.0  # one success: above 0


@pytest.mark.parametrize("a, b", [([0.9, 0.95, 1.0], [0.1, 0.2, 0.15]), ([40e3, 52e3, 47e3], [90e3, 160e3, 120e3]),
                                  ([0.0, 1.0, 0.0], [0.2, 0.5, 0.4, 0.9])])
def test_welch_test_is_scipys_two_sample_welch_test(a, b):
    ours = welch_test([a, b], [1, -1])
    theirs = stats.ttest_ind(a, b, equal_var=False)
    interval = theirs.confidence_interval(0.95)
    assert ours.effect == pytest.approx(np.mean(a) - np.mean(b))
    assert (ours.p, ours.df, ours.low, ours.high) == pytest.approx((theirs.pvalue, theirs.df, interval.low,
                                                                    interval.high))


def test_welch_test_of_a_gap_and_its_degenerate_cases():
    a, b = [0.9, 0.95, 1.0], [0.1, 0.2, 0.15]
    # a difference of differences whose second difference has no spread: the two-sample test, shifted
    gap = welch_test([a, b, [0.5] * 3, [0.3] * 3], [1, -1, -1, 1])
    two = welch_test([a, b], [1, -1])
    assert (gap.effect, gap.low, gap.high, gap.df) == pytest.approx((two.effect - 0.2, two.low - 0.2, two.high - 0.2,
                                                                     two.df))
    assert welch_test([[1.0, 1.0, 1.0], [0.8, 0.8, 0.8]], [1, -1]).p == 0.0  # no spread, a difference
    assert welch_test([[0.8] * 3, [0.8] * 3], [1, -1]).p == 1.0  # no spread, no difference
    assert welch_test([[0.9], [0.1, 0.2]], [1, -1]) is None  # one seed: no spread to measure


def test_holm_adjusts_by_rank_and_keeps_the_order():
    # sorted 0.005 x 4, 0.01 x 3, 0.03 x 2, 0.04 x 1 -> 0.02, 0.03, 0.06, max(0.06, 0.04)
    assert holm_adjust([0.01, 0.04, 0.03, 0.005]) == pytest.approx([0.03, 0.06, 0.06, 0.02])
    assert holm_adjust([0.6, 0.5]) == pytest.approx([1.0, 1.0])


# ---------------------------------------------------------------------------------------- outcomes
def test_a_clear_difference_is_for_or_against_and_a_tie_is_never_agreement():
    high, low = ev(0.9, 0.95, 1.0), ev(0.1, 0.2, 0.15)
    assert Comparison("x", EVAL, high, low).outcome() == FOR
    assert Comparison("x", EVAL, low, high).outcome() == AGAINST
    tie = Comparison("x", EVAL, ev(0.9, 0.95, 1.0), ev(0.85, 0.95, 1.0))
    assert tie.outcome() == INCONCLUSIVE
    assert claim(tie).verdict == "inconclusive (0 of 1 for, none against)"
    assert claim(Comparison("x", EVAL, high, low)).verdict == "agrees (1 of 1, none against)"


def test_bimodal_seeds_are_inconclusive_either_way():
    """0/1/0 against 1/1/1: one seed solved it, two failed; over 3 seeds Welch's p is 0.18."""
    bimodal, solid = ev(0.0, 1.0, 0.0), ev(1.0, 1.0, 1.0)
    assert Comparison("x", EVAL, bimodal, solid).test.p == pytest.approx(0.1835, abs=1e-3)
    assert Comparison("x", EVAL, bimodal, solid).outcome() == INCONCLUSIVE
    assert Comparison("x", EVAL, solid, bimodal).outcome() == INCONCLUSIVE


def test_the_exception_needs_evidence_of_its_own():
    """"A does not beat B": a tie is inconclusive (it used to count as agreement), B ahead is for."""
    assert Comparison("x", EVAL, ev(0.5, 0.9, 0.7), ev(0.6, 0.8, 0.7), expect_better=False).outcome() == INCONCLUSIVE
    assert Comparison("x", EVAL, ev(0.1, 0.2, 0.15), ev(0.9, 0.95, 1.0), expect_better=False).outcome() == FOR
    assert Comparison("x", EVAL, ev(0.9, 0.95, 1.0), ev(0.1, 0.2, 0.15), expect_better=False).outcome() == AGAINST


def test_occasionally_needs_one_seed_above_zero():
    one = Comparison("drawer", ABOVE_ZERO, ev(0.0, 0.02, 0.0))  # 1 of 50 episodes
    none = Comparison("bucket", ABOVE_ZERO, ev(0.0, 0.0, 0.0))
    assert one.outcome() == FOR and none.outcome() == INCONCLUSIVE
    assert claim(none, one, any_suffices=True).verdict == "agrees (1 of 2, one suffices)"
    assert claim(none, any_suffices=True).verdict == "inconclusive (0 of 1)"
    assert claim(none, one, any_suffices=True).family == 0  # no p-values to correct


def test_steps_to_80_lower_is_better_seen_up_to_a_common_horizon():
    fast, slow = steps(40e3, 45e3, 50e3), steps(90e3, 110e3, 100e3)
    assert Comparison("x", STEPS80, fast, slow).outcome() == FOR
    assert Comparison("x", STEPS80, slow, fast).outcome() == AGAINST
    # neither side ever reached 80 %; their runs ended at slightly different steps: no difference
    never = Comparison("x", STEPS80, steps(None, None, None, budget=(160_640.0, 160_600.0, 160_700.0)),
                       steps(None, None, None, budget=160_000.0))
    assert never.horizon == 160_000.0 and never.test.effect == 0.0 and never.outcome() == INCONCLUSIVE
    # Control UP + CMA-ES counts Control UP's 160k: reaching 80 % at 161k is after ours' horizon
    late = Comparison("x", STEPS80, steps(None, None, None), steps(161e3, 162e3, 161e3, budget=320e3))
    assert late.outcome() == INCONCLUSIVE and sum(late.tested_sides[1].group.reached) == 0


def test_the_low_friction_gap_is_a_difference_of_differences():
    wide = Side(ev(1.0, 1.0, 0.98).group, ev(0.1, 0.0, 0.05).group)  # ours - random at friction 0.3
    narrow = Side(ev(1.0, 0.98, 1.0).group, ev(0.9, 0.95, 1.0).group)  # at friction 1
    assert Comparison("x", GAP, wide, narrow).outcome() == FOR
    assert Comparison("x", GAP, narrow, narrow).outcome() == INCONCLUSIVE


# ---------------------------------------------------------------------------------------- verdicts
def _significant(p_target: float) -> Comparison:
    """A comparison for the claim with a raw p-value near `p_target` (3 seeds a side)."""
    for shift in np.linspace(0.0, 0.5, 2001):
        c = Comparison("s", EVAL, ev(0.5 + shift, 0.6 + shift, 0.7 + shift), ev(0.5, 0.6, 0.7))
        if c.test.p <= p_target:
            return c
    raise AssertionError("no shift gives that p-value")


def test_holm_within_a_claim_can_turn_a_lone_significant_comparison_inconclusive():
    borderline = _significant(0.02)
    null = Comparison("n", EVAL, ev(0.5, 0.6, 0.7), ev(0.5, 0.6, 0.7))
    assert claim(borderline).outcomes == [FOR]
    family = claim(borderline, null, null, null, null)
    assert family.family == 5 and family.outcomes[0] == INCONCLUSIVE
    assert family.adjusted_p[0] == pytest.approx(5 * borderline.test.p)


def test_verdict_labels_count_for_and_against():
    high, low = ev(0.9, 0.95, 1.0), ev(0.1, 0.2, 0.15)
    win, loss = Comparison("w", EVAL, high, low), Comparison("l", EVAL, low, high)
    tie = Comparison("t", EVAL, ev(0.5, 0.6, 0.7), ev(0.5, 0.6, 0.7))
    assert claim(win, win, win).verdict == "agrees (3 of 3, none against)"
    assert claim(win, win, tie).verdict == "mostly agrees (2 of 3, none against)"
    assert claim(win, tie, tie).verdict == "inconclusive (1 of 3 for, none against)"
    assert claim(win, win, loss).verdict == "mixed (2 for, 1 against of 3)"
    assert claim(loss, tie, tie).verdict == "against (1 of 3, none for)"
    assert claim(Comparison("n", EVAL, None, low)).verdict == "not yet run"


def test_a_side_of_one_seed_has_no_test_and_counts_as_p_one():
    single = Comparison("x", EVAL, ev(1.0), ev(0.0, 0.1, 0.05))
    assert single.test is None and single.outcome() == INCONCLUSIVE
    c = claim(single, Comparison("w", EVAL, ev(0.9, 0.95, 1.0), ev(0.1, 0.2, 0.15)))
    assert c.family == 2 and c.adjusted_p[0] == 1.0 and "1 without a test" in c.reason


def test_a_verdict_is_final_only_when_every_comparison_has_all_its_seeds():
    """The fewest seeds a group may have for a verdict without "so far" is the campaign's 3; an
    "occasionally" comparison has one side only."""
    full_side = ev(*[0.9] * SEEDS_PER_CELL)
    full = Comparison("a", EVAL, full_side, full_side)
    assert not claim(full).is_partial
    assert claim(full, Comparison("b", EVAL, full_side, ev(*[0.9] * (SEEDS_PER_CELL - 1)))).is_partial
    assert claim(full, Comparison("c", EVAL, None, full_side)).is_partial  # not run yet
    assert not claim(Comparison("d", ABOVE_ZERO, full_side), any_suffices=True).is_partial
    assert not claim(Comparison("e", EVAL, None, None)).is_partial  # "not yet run" says it already
