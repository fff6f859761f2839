"""Will the print hold? Interlayer and glue-joint stresses under the load the robot puts on the part.

The load case comes from the verification rollouts: the 95th percentile of the net force the fingers
put on the exported part per control step (its application point, the force-weighted mean of the
contact points), in the attachment frame. The simulated Panda is position controlled with its full
joint torques, so these forces (hundreds of newtons when it presses on a part) are an upper bound of
what a real arm with collision thresholds would apply. Each printed piece is checked in its print
orientation, where layers are the planes z = k x layer height and the bed face is the joint (glued
to the object face, or to the other half of a split sleeve):

- every layer section between the bed and the load point carries the load as a linear normal
  stress field (axial force plus bending, exact polygon section properties); its largest tension
  against PLA's interlayer strength times the print's solid fraction;
- the bed face against the adhesive's strength (screws and pins are not counted: conservative).

A check passes with a safety factor of at least `SAFETY_FACTOR`. Units: mm, N, MPa (N/mm^2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from manifold3d import Manifold

from . import solids
from .printability import Check

# Perez et al., "Investigation of interlayer interface strength and print morphology effects in
# fused deposition modeling 3D-printed PLA", 3D Printing and Additive Manufacturing 8(1), 23-32
# (2021), doi:10.1089/3dp.2020.0109: mean tensile strength of PLA specimens pulled across their layers.
PLA_INTERLAYER_TENSILE_MPA = 22.8
# An assumption, not a measurement: hand-applied cyanoacrylate or epoxy on PLA, taken low because
# the joint is made by hand on a smooth printed face.
GLUE_TENSILE_MPA = 1.0
SAFETY_FACTOR = 3.0
BED_JOINT_Z_MM = 0.05  # the bed face is sectioned just above z = 0
LOAD_PERCENTILE = 95.0


@dataclass(frozen=True)
class LoadCase:
    """The design load: a net finger force on the part (attachment frame, N) at a point (mm)."""

    force_n: tuple[float, float, float]
    point_mm: tuple[float, float, float]
    peak_contact_n: float  # largest single contact force seen (for the report)
    seed: int
    step: int

    def to_json(self) -> dict:
        return {"force_n": [round(v, 3) for v in self.force_n], "magnitude_n": round(float(np.linalg.norm(
            self.force_n)), 3), "point_mm": [round(v, 3) for v in self.point_mm],
            "peak_contact_n": round(self.peak_contact_n, 3), "seed": self.seed, "step": self.step,
            "frame": "attachment frame"}


@dataclass(frozen=True)
class SectionProperties:
    area_mm2: float
    centroid_mm: np.ndarray  # (2,)
    second_moments_mm4: np.ndarray  # (3,) about the centroid: int x^2, int y^2, int xy
    vertices_mm: np.ndarray  # (n, 2) every loop vertex: where a linear stress field peaks


def section_properties(loops: list[np.ndarray]) -> SectionProperties | None:
    """Exact area, centroid and second moments of polygon loops (outer loops counter-clockwise,
    holes clockwise, as manifold3d's cross-sections give them); None for an empty section."""
    area, first, second = 0.0, np.zeros(2), np.zeros(3)
    for loop in loops:
        x, y = np.asarray(loop, float).T
        xn, yn = np.roll(x, -1), np.roll(y, -1)
        cross = x * yn - xn * y
        area += cross.sum() / 2.0
        first += [((x + xn) * cross).sum() / 6.0, ((y + yn) * cross).sum() / 6.0]
        second += [((x * x + x * xn + xn * xn) * cross).sum() / 12.0,
                   ((y * y + y * yn + yn * yn) * cross).sum() / 12.0,
                   ((x * yn + 2 * x * y + 2 * xn * yn + xn * y) * cross).sum() / 24.0]
    if area <= 1e-9:
        return None
    c = first / area
    central = second - area * np.array([c[0] ** 2, c[1] ** 2, c[0] * c[1]])
    return SectionProperties(area, c, central, np.vstack([np.asarray(loop, float) for loop in loops]))


def peak_tension_mpa(section: SectionProperties, z_mm: float, force_n, point_mm) -> float:
    """Largest tensile normal stress on a layer section at height z carrying the load above it.

    Equilibrium of the part above the cut: int sigma dA = F_z, int y sigma dA = M_x, int x sigma dA
    = -M_y, with M = (P - C) x F about the section centroid C, for sigma = a + b x + c y."""
    force = np.asarray(force_n, float)
    arm = np.asarray(point_mm, float) - np.array([*section.centroid_mm, z_mm])
    moment = np.cross(arm, force)
    ixx, iyy, ixy = section.second_moments_mm4  # int x^2, int y^2, int xy (centroidal)
    a = force[2] / section.area_mm2
    b, c = np.linalg.solve(np.array([[ixx, ixy], [ixy, iyy]]), np.array([-moment[1], moment[0]]))
    local = section.vertices_mm - section.centroid_mm
    return float(max(0.0, np.max(a + b * local[:, 0] + c * local[:, 1])))


def check_piece_strength(name: str, mesh_print_mm: trimesh.Trimesh, part_to_print: np.ndarray, load: LoadCase,
                         layer_mm: float, solid_fraction: float) -> list[Check]:
    """The interlayer check and the bed-joint check of one piece (skipped if the load is not on it)."""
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
    return [
        _factor_check(f"strength_layers_{name}", PLA_INTERLAYER_TENSILE_MPA * solid_fraction, worst,
                      f"peak interlayer tension {worst:.2f} MPa at z = {worst_z} mm (print frame)"
                      if worst_z is not None else "no layer lies between the bed and the load"),
        _factor_check(f"strength_joint_{name}", GLUE_TENSILE_MPA, joint_stress,
                      f"peak tension {joint_stress:.2f} MPa on the glued bed face"),
    ]


def _factor_check(name: str, strength_mpa: float, stress_mpa: float, where: str) -> Check:
    factor = float("inf") if stress_mpa <= 1e-9 else strength_mpa / stress_mpa
    value = None if not np.isfinite(factor) else round(factor, 3)
    return Check(name, value, SAFETY_FACTOR, "safety factor (strength / stress)", ">=", factor >= SAFETY_FACTOR,
                 severity="warning", where=where)


def _loops(solid: Manifold, z_mm: float) -> list[np.ndarray]:
    return [np.asarray(loop, float) for loop in solid.slice(z_mm).to_polygons()]


def load_case(samples: list[tuple[int, int, np.ndarray, np.ndarray, float]]) -> LoadCase | None:
    """The design load among samples (seed, step, force N, point mm, largest contact N): the sample at
    the `LOAD_PERCENTILE`th percentile of net force, not the maximum, which is a single-step contact
    impulse of the simulator more often than a sustained load."""
    if not samples:
        return None
    ranked = sorted(samples, key=lambda s: float(np.linalg.norm(s[2])))
    seed, step, force, point, _ = ranked[min(len(ranked) - 1, int(LOAD_PERCENTILE / 100.0 * len(ranked)))]
    peak = max(float(s[4]) for s in samples)
    return LoadCase(tuple(map(float, force)), tuple(map(float, point)), peak, int(seed), int(step))


def weakest_factor(section: dict) -> tuple[float, str | None]:
    """The smallest safety factor of a report's strength section and its check's name; (inf, None)
    when nothing is loaded (the fingers never touched the part, or no layer carries the load)."""
    factors = [(c["value"], c["name"]) for c in section.get("checks", []) if c.get("value") is not None]
    return min(factors) if factors else (float("inf"), None)
