"""Shared helpers for the fab tests: designs at named points of each design space."""

from __future__ import annotations

import shutil

import numpy as np

from learn.design.spaces import get_design_space

TASKS = ("box", "drawer", "bucket")
SPACES = ("primitive", "handle", "mesh", "mesh_axes", "chain")
HAS_ADMESH = shutil.which("admesh") is not None
HAS_PRUSA = shutil.which("prusa-slicer") is not None


def action(space: str, point: str) -> np.ndarray:
    """The design action at "default" (0), "start" (where training starts: `initial_action`), "min" (-1)
    or "max" (+1)."""
    dim = get_design_space(space).dim
    if point == "default":
        return np.zeros(dim)
    if point == "start":
        return get_design_space(space).initial_action()
    if point == "min":
        return -np.ones(dim)
    if point == "max":
        return np.ones(dim)
    raise ValueError(point)


def params(space: str, point: str):
    return get_design_space(space).decode(action(space, point)).params
