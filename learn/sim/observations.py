"""The observation vector's layout, defined once: which quantity sits where, and how long it is.

Order (float32): design-phase flag, time (control step / horizon), end-effector position (m) and
orientation (xyzw), gripper closed flag, one contact flag per finger, object base position (m) and
orientation (xyzw), object joint positions and velocities, the episode's design action.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

PHASE_INDEX = 0  # 1.0 in the design step's observation, 0.0 afterwards
TIME_INDEX = 1  # control step / horizon: the open-loop policies read their step from it


# What each field holds and in which unit (docs/reference.md's table is made from it: learn.sim.spec_tables).
FIELD_MEANINGS = {
    "phase": "1 in the design step's observation, 0 afterwards",
    "time": "control step / 40",
    "ee_position_m": "m, world",
    "ee_orientation_xyzw": "quaternion",
    "gripper_closed": "1 closed",
    "finger_contacts": "1 where a finger touches the link or its adaptation",
    "object_position_m": "m",
    "object_orientation_xyzw": "quaternion",
    "joint_positions": "the object's moving joints (rad or m)",
    "joint_velocities": "the object's moving joints (rad/s or m/s)",
    "design": "the design action used, normalised",
}


@dataclass(frozen=True)
class ObservationLayout:
    n_fingers: int
    n_object_joints: int
    design_dim: int

    @functools.cached_property
    def _slices(self) -> dict[str, slice]:
        out, start = {}, 0
        for name, size in self.sizes().items():
            out[name] = slice(start, start + size)
            start += size
        return out

    def sizes(self) -> dict[str, int]:
        return {"phase": 1, "time": 1, "ee_position_m": 3, "ee_orientation_xyzw": 4, "gripper_closed": 1,
                "finger_contacts": self.n_fingers, "object_position_m": 3, "object_orientation_xyzw": 4,
                "joint_positions": self.n_object_joints, "joint_velocities": self.n_object_joints,
                "design": self.design_dim}

    @property
    def dim(self) -> int:
        return sum(self.sizes().values())

    def slices(self) -> dict[str, slice]:
        return dict(self._slices)

    def pack(self, **values) -> np.ndarray:
        """The observation from every field of `sizes` (missing ones are zeros), checked for length."""
        unknown = set(values) - set(self.sizes())
        if unknown:
            raise KeyError(f"not observation fields: {sorted(unknown)}")
        obs = np.zeros(self.dim, dtype=np.float32)
        for name, where in self._slices.items():
            if name in values:
                obs[where] = values[name]  # numpy refuses a value of the wrong length
        return obs
