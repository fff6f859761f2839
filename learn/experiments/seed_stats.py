"""Tests over seeds: a binomial interval for one run's evaluation, Welch's t-test for a difference
between groups of seeds, Holm's correction for a family of such tests.

Seeds are the unit: a group is one value per seed (a run's evaluation success, its steps to 80 %),
and the spread between seeds is what a difference is weighed against. Episodes are the unit only
within one run's evaluation (`wilson_interval`).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from scipy import stats

CONFIDENCE = 0.95
ALPHA = 0.05  # the family-wise error rate a claim's tests are held to (Holm)


class StatsError(ValueError):
    """Inputs a test cannot take: counts out of range, groups and weights that do not match."""


def wilson_interval(successes: int, episodes: int, confidence: float = CONFIDENCE) -> tuple[float, float]:
    """Wilson score interval of a success probability from `successes` of `episodes` (independent
    episodes). Its lower end is exactly 0 for no success and above 0 for any; its upper end exactly 1
    when every episode succeeded."""
    if episodes < 1 or not 0 <= successes <= episodes:
        raise StatsError(f"need 0 <= successes <= episodes and episodes >= 1, got {successes} of {episodes}")
    z = float(stats.norm.ppf(0.5 + confidence / 2.0))
    p, n = successes / episodes, episodes
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    # At p = 0 or 1 the two terms cancel; rounding must not move the end off 0 or 1.
    low = 0.0 if successes == 0 else max(0.0, centre - half)
    high = 1.0 if successes == episodes else min(1.0, centre + half)
    return low, high


class WelchTest(NamedTuple):
    """A contrast of group means, sum_i w_i mean_i, tested against 0."""

    effect: float  # the contrast, in the unit of the values
    low: float  # its two-sided confidence interval (CONFIDENCE)
    high: float
    p: float  # two-sided p-value
    df: float  # Welch-Satterthwaite degrees of freedom (inf when no group varies)


def welch_test(groups, weights, confidence: float = CONFIDENCE) -> WelchTest | None:
    """Welch's t-test of the contrast sum_i w_i mean(groups[i]) = 0, the groups independent and each
    with its own variance; None when a group has fewer than 2 values (no spread to measure).

    For two groups with weights (1, -1) this is Welch's two-sample test, scipy's
    `ttest_ind(a, b, equal_var=False)` (p-value and confidence interval); for four, (1, -1, -1, 1), it
    tests a difference of two differences (a gap at one setting against the gap at another). When
    no group varies at all the contrast is known exactly: p = 0 if it is not 0, 1 if it is."""
    groups = [np.asarray(g, dtype=float) for g in groups]
    weights = [float(w) for w in weights]
    if len(groups) != len(weights) or not groups:
        raise StatsError(f"{len(groups)} groups for {len(weights)} weights")
    if any(g.ndim != 1 for g in groups):
        raise StatsError("each group must be one value per seed")
    if any(g.size < 2 for g in groups):
        return None
    effect = float(sum(w * g.mean() for w, g in zip(weights, groups, strict=True)))
    # A group of equal values has variance 0 exactly (np.var can leave ~1e-33 for 0.8, 0.8, 0.8).
    terms = [w * w * (0.0 if np.ptp(g) == 0 else float(g.var(ddof=1))) / g.size
             for w, g in zip(weights, groups, strict=True)]
    var = sum(terms)
    if var == 0.0:
        return WelchTest(effect, effect, effect, 0.0 if effect != 0.0 else 1.0, math.inf)
    df = var * var / sum(t * t / (g.size - 1) for t, g in zip(terms, groups, strict=True))
    se = math.sqrt(var)
    p = float(2.0 * stats.t.sf(abs(effect) / se, df))
    half = float(stats.t.ppf(0.5 + confidence / 2.0, df)) * se
    return WelchTest(effect, effect - half, effect + half, min(p, 1.0), df)


def holm_adjust(pvalues) -> list[float]:
    """Holm's step-down adjusted p-values of a family, in the order given: the family-wise error stays
    at most ALPHA when each test is read as significant where its adjusted p is below ALPHA."""
    p = np.asarray(pvalues, dtype=float)
    if p.ndim != 1 or np.any((p < 0) | (p > 1)):
        raise StatsError("p-values must be a list of numbers in [0, 1]")
    m = p.size
    order = np.argsort(p, kind="stable")
    adjusted = np.empty(m)
    running = 0.0
    for rank, index in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p[index]))
        adjusted[index] = running
    return [float(a) for a in adjusted]
