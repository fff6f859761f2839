"""Measures of a training curve: one training success rate per iteration (`charts/success_rate` of
`metrics.csv`, a fraction in [0, 1]; for PPO 16 episodes an iteration under both presets) against
the environment steps at the end of each iteration.

A single iteration's rate is noisy (16 episodes: a policy at 0.65 scores >= 0.8 in about one iteration
in seven), so besides the first iteration at the mark there are two measures of a curve that stays there:
- sustained: the first window of `SUSTAINED_ITERATIONS` consecutive iterations whose mean is at the mark;
- the mean over the last `FINAL_ITERATIONS` iterations, where the last one alone is one draw.
"""

from __future__ import annotations

import numpy as np

SUCCESS_MARK = 0.8
SUSTAINED_ITERATIONS = 5
FINAL_ITERATIONS = 10
# A window's mean is compared as its sum against mark x window: exact for rates in sixteenths, and
# this tolerance keeps a window of rates like 0.7, 0.9 (not exact in binary) from missing the mark.
_SUM_TOLERANCE = 1e-9


class CurveError(ValueError):
    """A training curve that cannot be measured: no iterations, or steps and rates of different lengths."""


def _checked(steps, success) -> tuple[np.ndarray, np.ndarray]:
    steps, success = np.asarray(steps, dtype=float), np.asarray(success, dtype=float)
    if steps.ndim != 1 or steps.shape != success.shape:
        raise CurveError(f"steps {steps.shape} and success {success.shape} must be one value per iteration each")
    if steps.size == 0:
        raise CurveError("the curve has no iterations")
    return steps, success


def steps_to_mark(steps, success, mark: float = SUCCESS_MARK) -> int | None:
    """Environment steps at the end of the first iteration whose success is >= `mark`; None if none is.

    `steps`, `success`: (n,) one value per iteration."""
    steps, success = _checked(steps, success)
    reached = np.flatnonzero(success >= mark)
    return int(steps[reached[0]]) if reached.size else None


def steps_to_sustained_mark(steps, success, mark: float = SUCCESS_MARK,
                            window: int = SUSTAINED_ITERATIONS) -> int | None:
    """Environment steps at the end of the first window of `window` consecutive iterations whose mean
    success is >= `mark`; None if no window is (a curve shorter than `window` has none)."""
    steps, success = _checked(steps, success)
    if window < 1:
        raise CurveError(f"window must be >= 1 iteration, got {window}")
    if success.size < window:
        return None
    sums = np.convolve(success, np.ones(window), mode="valid")  # sums[i]: iterations i .. i + window - 1
    reached = np.flatnonzero(sums >= mark * window - _SUM_TOLERANCE)
    return int(steps[reached[0] + window - 1]) if reached.size else None


def final_mean(success, iterations: int = FINAL_ITERATIONS) -> float:
    """Mean success over the last `iterations` iterations (all of them if the curve is shorter)."""
    success = np.asarray(success, dtype=float)
    if success.ndim != 1 or success.size == 0:
        raise CurveError("the curve has no iterations")
    if iterations < 1:
        raise CurveError(f"iterations must be >= 1, got {iterations}")
    return float(success[-iterations:].mean())
