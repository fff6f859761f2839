"""Will the print hold? Interlayer and mount stresses under the load the robot puts on the part.

The load case comes from the verification rollouts: the 95th percentile of the net force the fingers
put on the exported part per control step (its application point, the force-weighted mean of the
contact points), in the attachment frame, capped at what the real hand can apply
(`learn.design.strength.HAND_LOAD_LIMIT_N`: the simulated arm is position controlled with its full
joint torques and presses with hundreds of newtons, which a real Panda's collision reflex stops long
before). Each printed piece is checked in its print orientation, where layers are the planes z = k x
layer height and the bed face is the joint (glued to the object face, or to the other half of a split
sleeve):

- every layer section between the bed and the load point carries the load as a linear normal
  stress field (axial force plus bending, exact polygon section properties); its largest tension
  against PLA's interlayer strength times the print's solid fraction;
- the mount: a face flange holds by its glue (the bed face against the adhesive's strength) or by its
  two M3 screws (the most loaded screw against its pull-out strength), whichever is stronger; a
  sleeve's halves by the glue on their split face (pins not counted).

The strengths and the robot's limits are `learn.design.strength`'s, which the design step's estimate
uses too. A check passes with a safety factor of at least `SAFETY_FACTOR`. Units: mm, N, MPa.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from manifold3d import Manifold

from learn.design.strength import (
    GLUE_TENSILE_MPA,
    M3_PULLOUT_N,
    PLA_INTERLAYER_TENSILE_MPA,
    SAFETY_FACTOR,
    capped_force,
    peak_tension_mpa,
    screw_tension_n,
    section_properties,
)

from . import solids
from .printability import Check

BED_JOINT_Z_MM = 0.05  # the bed face is sectioned just above z = 0
LOAD_PERCENTILE = 95.0


@dataclass(frozen=True)
class LoadCase:
    """The design load: a net finger force on the part (attachment frame, N) at a point (mm)."""

    force_n: tuple[float, float, float]  # capped at the hand's limit
    point_mm: tuple[float, float, float]
    peak_contact_n: float  # largest single contact force seen (for the report)
    simulated_n: float  # the magnitude the simulator measured, before the cap
    seed: int
    step: int

    def to_json(self) -> dict:
        return {"force_n": [round(v, 3) for v in self.force_n], "magnitude_n": round(float(np.linalg.norm(
            self.force_n)), 3), "point_mm": [round(v, 3) for v in self.point_mm],
            "peak_contact_n": round(self.peak_contact_n, 3), "simulated_n": round(self.simulated_n, 3),
            "seed": self.seed, "step": self.step, "frame": "attachment frame"}


def check_piece_strength(name: str, mesh_print_mm: trimesh.Trimesh, part_to_print: np.ndarray, load: LoadCase,
                         layer_mm: float, solid_fraction: float, screw_holes_mm=()) -> list[Check]:
    """The interlayer check and the mount check of one piece (skipped if the load is not on it);
    `screw_holes_mm`: the flange's screw centres on the face (part frame, z = 0), none for a sleeve."""
    rotation, transform = np.asarray(part_to_print)[:3, :3], np.asarray(part_to_print)
    point = trimesh.transform_points(np.asarray([load.point_mm]), transform)[0]
    force = rotation @ np.asarray(load.force_n)
    height = float(mesh_print_mm.bounds[1][2])
    if point[2] < -BED_JOINT_Z_MM:  # the load acts on another piece (the other half of a sleeve)
        return []
    solid = solids.from_trimesh(mesh_print_mm)
    worst, worst_z = 0.0, None
    for z in np.arange(layer_mm, min(point[2], height - 1e-6), layer_mm):
        section = section_properties(_loops(solid, float(z)))
        if section is not None:
            stress = peak_tension_mpa(section, float(z), force, point)
            if stress > worst:
                worst, worst_z = stress, float(z)
    joint = section_properties(_loops(solid, BED_JOINT_Z_MM))
    joint_stress = 0.0 if joint is None else peak_tension_mpa(joint, BED_JOINT_Z_MM, force, point)
    glue = _factor(GLUE_TENSILE_MPA, joint_stress)
    where = f"peak tension {joint_stress:.2f} MPa on the glued bed face"
    mount = glue
    if len(screw_holes_mm):
        on_face = np.column_stack([np.asarray(screw_holes_mm, float), np.zeros(len(screw_holes_mm))])
        holes = trimesh.transform_points(on_face, transform)[:, :2]
        pull = screw_tension_n(holes, force, point)
        screws = _factor(M3_PULLOUT_N, pull)
        where += f" (glue {_shown(glue)}); the most loaded M3 screw pulls {pull:.0f} N (screws {_shown(screws)})"
        mount = max(glue, screws)
    return [
        _factor_check(f"strength_layers_{name}", _factor(PLA_INTERLAYER_TENSILE_MPA * solid_fraction, worst),
                      f"peak interlayer tension {worst:.2f} MPa at z = {worst_z:.1f} mm (print frame)"
                      if worst_z is not None else "no layer lies between the bed and the load"),
        _factor_check(f"strength_joint_{name}", mount, where),
    ]


def _factor(strength: float, stress: float) -> float:
    return float("inf") if stress <= 1e-9 else strength / stress


def _shown(factor: float) -> str:
    return "unloaded" if not np.isfinite(factor) else f"{factor:.2f}"


def _factor_check(name: str, factor: float, where: str) -> Check:
    value = None if not np.isfinite(factor) else round(factor, 3)
    return Check(name, value, SAFETY_FACTOR, "safety factor (strength / stress)", ">=", factor >= SAFETY_FACTOR,
                 severity="warning", where=where)


def _loops(solid: Manifold, z_mm: float) -> list[np.ndarray]:
    return [np.asarray(loop, float) for loop in solid.slice(z_mm).to_polygons()]


def load_case(samples: list[tuple[int, int, np.ndarray, np.ndarray, float]], hand: str) -> LoadCase | None:
    """The design load among samples (seed, step, force N, point mm, largest contact N): the sample at
    the `LOAD_PERCENTILE`th percentile of net force, not the maximum, which is a single-step contact
    impulse of the simulator more often than a sustained load; capped at `hand`'s load limit."""
    if not samples:
        return None
    ranked = sorted(samples, key=lambda s: float(np.linalg.norm(s[2])))
    seed, step, force, point, _ = ranked[min(len(ranked) - 1, int(LOAD_PERCENTILE / 100.0 * len(ranked)))]
    peak = max(float(s[4]) for s in samples)
    return LoadCase(tuple(map(float, capped_force(force, hand))), tuple(map(float, point)), peak,
                    float(np.linalg.norm(force)), int(seed), int(step))


def weakest_factor(section: dict) -> tuple[float, str | None]:
    """The smallest safety factor of a report's strength section and its check's name; (inf, None)
    when nothing is loaded (the fingers never touched the part, or no layer carries the load)."""
    factors = [(c["value"], c["name"]) for c in section.get("checks", []) if c.get("value") is not None]
    return min(factors) if factors else (float("inf"), None)
