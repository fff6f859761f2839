"""`fab verify`'s options and the thresholds of its verdict, which the CLI offers as options (kept here,
free of heavy imports, so that `fab --help` does not load the simulator)."""

from __future__ import annotations

from dataclasses import dataclass

from .errors import FabError

TRAJECTORY_FRACTION = 0.8
"""The least open-loop success of the Panda's timed trajectories (`fab.robot_trajectory`), as a
fraction of the exported part's closed-loop success, that passes. The robot plays the exported file
without feedback, so this is one more condition the part is used under: it gets the fraction under
which a closed-loop error condition names the design fragile (`VerifyOptions.robust_fraction`)."""


class VerifyError(FabError):
    """The export folder or the run cannot be verified (missing, mismatched, unloadable)."""


@dataclass(frozen=True)
class VerifyOptions:
    episodes: int = 20
    threshold: float = 0.9
    """the least parity ratio that passes"""
    workers: int = 2
    """worker processes (0: run in this process)"""
    offset_mm: float = 0.2
    """FDM dimensional error of the body, per surface"""
    friction_factors: tuple[float, ...] = (0.7, 1.3)
    shift_mm: float = 2.0
    """mount placement error along each axis of the face (along the rod)"""
    turn_deg: float = 3.0
    """mount rotation error about the face normal (about the rod)"""
    robust_fraction: float = 0.8
    """a condition below this fraction of the ideal success names the design fragile"""
    trajectory_fraction: float = TRAJECTORY_FRACTION
    """the least open-loop success of the timed trajectories, as a fraction of closed-loop, that passes"""

    def validate(self) -> None:
        if not isinstance(self.episodes, int) or self.episodes < 1:
            raise VerifyError(f"episodes must be a positive integer, got {self.episodes!r}")
        if not all(0.0 < v <= 1.0 for v in (self.threshold, self.robust_fraction, self.trajectory_fraction)):
            raise VerifyError("threshold, robust_fraction and trajectory_fraction must be in (0, 1]")
        if self.workers < 0:
            raise VerifyError("workers must be >= 0")
