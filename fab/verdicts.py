"""The thresholds of `fab verify`'s verdict that the CLI offers as options (kept here, free of heavy
imports, so that `fab --help` does not load the simulator)."""

TRAJECTORY_FRACTION = 0.8
"""The least open-loop success of the Panda's timed trajectories (`fab.robot_trajectory`), as a
fraction of the exported part's closed-loop success, that passes. The robot plays the exported file
without feedback, so this is one more condition the part is used under: it gets the fraction under
which a closed-loop error condition names the design fragile (`VerifyOptions.robust_fraction`)."""
