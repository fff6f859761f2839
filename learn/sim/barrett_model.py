"""The three-finger hand's dimensions (metres), which its URDF is built from
(`learn.object_kit.build_barrett`, where the table of them is) and which `learn.sim.hands` drives by."""

from __future__ import annotations

import math

PALM_RADIUS_M = 0.045
PALM_HEIGHT_M = 0.08
PROXIMAL_M = 0.07
DISTAL_M = 0.056
# knuckle (x, y) on the palm top and the finger's yaw: two spread fingers, one fixed opposite
FINGERS = {"f1": (0.025, -0.04, math.pi), "f2": (-0.025, -0.04, math.pi), "f3": (0.0, 0.04, 0.0)}
