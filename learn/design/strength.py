"""Will a printed part hold the robot? Strength figures, the design load a real robot can apply, and a
cheap estimate of a design's safety factor for the design step.

The design load is bounded by what the real robot can put on a part, not by what the simulator's stiff
position-controlled arm does (hundreds of newtons when it presses on a stop):

- Franka Panda with the Franka Hand: 70 N, the hand's continuous grasp force (Franka Emika's datasheet:
  70 N continuous, 140 N maximum). A part held between the fingers and pulled feels no more than the
  grip passes on, and a real arm pushing harder stops on its collision reflex (libfranka's force
  thresholds, tens of newtons as users set them).
- Barrett BH8 hand: 58.8 N, three fingers at Barrett's load limit of 2 kg per finger (BarrettHand
  BH-262 "Safety and Cautions", support.barrett.com).

`fab.strength` checks the exported part under the verification rollouts' load capped at this bound;
`estimate_safety_factor` checks a design before any CAD, under the bound applied at the body's tip
along the pull that operates the object, in the worst direction of a 30 degree cone around it (the
more conservative of the two), against the same strengths:

- layers: PLA's interlayer tensile strength times the print's solid fraction (Perez et al., 3D
  Printing and Additive Manufacturing 8(1):23-32 (2021), doi:10.1089/3dp.2020.0109: 22.8 MPa);
- the mount: a face flange is glued (1 MPa, an assumption: hand-applied glue on a smooth printed face)
  and held by two M3 screws into the object (`M3_PULLOUT_N` each, an assumption for a screw in wood
  or thick plastic); the joint holds as long as the stronger of the two does, since the glue lets go
  at a strain the screws have barely taken up. A rod sleeve's halves are glued along the split (pins
  not counted).

Units: mm, N, MPa (N/mm^2); the design's meshes are in metres and converted here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from manifold3d import Manifold, Mesh

from learn.design.geometry import build_mesh
from learn.design.mountability import FACE_MOUNT, FaceMountDims, face_footprint, layout_flange
from learn.design.params import Params
from learn.objects.catalogue import Site

PLA_INTERLAYER_TENSILE_MPA = 22.8
GLUE_TENSILE_MPA = 1.0
M3_PULLOUT_N = 300.0
SAFETY_FACTOR = 3.0
HAND_LOAD_LIMIT_N = {"panda": 70.0, "barrett": 3 * 2.0 * 9.81}
HAND_LOAD_SOURCES = {
    "panda": "Franka Hand continuous grasp force 70 N (Franka Emika datasheet; 140 N maximum)",
    "barrett": "BarrettHand load limit 2 kg per finger, 3 fingers (support.barrett.com, BH-262 safety)",
}
LAYER_STEP_MM = 1.0  # the estimate sections the body every millimetre (fab: every layer)
# The load spreads over a finger pad (the Franka Hand's pads are about 20 mm across): the slivers of a
# body within this distance of its tip do not carry the whole load at its very tip.
FINGER_PAD_MM = 8.0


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
    """Largest tensile normal stress on a layer section at height z carrying the load above it (the
    largest over the rows of `force_n` when it holds several loads, (k, 3)).

    Equilibrium of the part above the cut: int sigma dA = F_z, int y sigma dA = M_x, int x sigma dA
    = -M_y, with M = (P - C) x F about the section centroid C, for sigma = a + b x + c y."""
    forces = np.asarray(force_n, float).reshape(-1, 3)
    arm = np.asarray(point_mm, float) - np.array([*section.centroid_mm, z_mm])
    moments = np.cross(arm, forces)
    ixx, iyy, ixy = section.second_moments_mm4  # int x^2, int y^2, int xy (centroidal)
    a = forces[:, 2] / section.area_mm2
    bc = np.linalg.solve(np.array([[ixx, ixy], [ixy, iyy]]), np.stack([-moments[:, 1], moments[:, 0]]))
    local = section.vertices_mm - section.centroid_mm
    return float(max(0.0, np.max(a[:, None] + bc[0][:, None] * local[:, 0] + bc[1][:, None] * local[:, 1])))


def screw_tension_n(holes_mm: np.ndarray, force_n, point_mm) -> float:
    """The largest pull on one screw of a flange on the face z = 0 under a load at `point_mm`: the
    axial force shared equally, the moment about the screws' centroid shared in proportion to each
    screw's distance from it (a rigid flange; the face's own push-back on the flange not counted)."""
    holes = np.asarray(holes_mm, float).reshape(-1, 2)
    force = np.asarray(force_n, float)
    centre = holes.mean(axis=0)
    moment = np.cross(np.asarray(point_mm, float) - np.array([*centre, 0.0]), force)
    local = holes - centre
    spread = float((local ** 2).sum())
    # sigma-like pull per screw: F_z / n + (M_x y - M_y x) / sum(d^2), the same sign convention as above
    pulls = force[2] / len(holes) + ((moment[0] * local[:, 1] - moment[1] * local[:, 0]) / spread
                                     if spread > 1e-9 else 0.0)
    return float(max(0.0, np.max(pulls)))


def hand_load_limit_n(hand: str) -> float:
    if hand not in HAND_LOAD_LIMIT_N:
        raise ValueError(f"no documented load limit for the hand {hand!r}; known: {sorted(HAND_LOAD_LIMIT_N)}")
    return HAND_LOAD_LIMIT_N[hand]


def capped_force(force_n, hand: str) -> np.ndarray:
    """`force_n` scaled down to the hand's documented limit if it is larger (its direction kept)."""
    force = np.asarray(force_n, float)
    magnitude, limit = float(np.linalg.norm(force)), hand_load_limit_n(hand)
    return force * (limit / magnitude) if magnitude > limit else force


# Every task here is operated by pulling the part away from its site (a drawer out, a lid up, a bucket
# up by its bail): +z of the attachment frame. The design load is the hand's limit along that pull,
# give or take CONE_DEG of misalignment (a robot pushing the part hard sideways is not operating it).
CONE_DEG = 30.0


def _cone_directions(n_around: int = 8) -> np.ndarray:
    """Unit vectors (attachment frame): the pull (+z) and `n_around` directions CONE_DEG from it."""
    tilt = np.radians(CONE_DEG)
    around = np.linspace(0.0, 2.0 * np.pi, n_around, endpoint=False)
    ring = np.column_stack([np.sin(tilt) * np.cos(around), np.sin(tilt) * np.sin(around),
                            np.full(n_around, np.cos(tilt))])
    return np.vstack([[0.0, 0.0, 1.0], ring])


_DIRECTIONS = _cone_directions()
# A rod sleeve is printed as two halves split on the plane y = 0 of the attachment frame, the split
# face on the bed: its print frame's axes are the attachment frame's (z, x, y).
_ROD_TO_PRINT = [2, 0, 1]


@dataclass(frozen=True)
class StrengthEstimate:
    safety_factor: float  # the weakest of layers and mount (inf if nothing carries a load)
    weakest: str  # "layers" | "mount" | "none"
    load_n: float


def estimate_safety_factor(params: Params, site: Site, hand: str, solid_fraction: float,
                           dims: FaceMountDims = FACE_MOUNT, mesh=None) -> StrengthEstimate:
    """The design's weakest safety factor under the hand's load limit at its tip (`CONE_DEG` cone)
    (`mesh`: the body, `build_mesh(params, site.kind)`, when the caller has built it)."""
    load = hand_load_limit_n(hand)
    if mesh is None:
        mesh = build_mesh(params, site.kind)  # None without an adaptation
    if mesh is None:
        return StrengthEstimate(float("inf"), "none", load)
    vertices_mm = np.asarray(mesh.vertices, float) * 1e3
    forces = load * _DIRECTIONS
    if site.kind == "rod":  # one half of the split sleeve, its split face (y = 0) on the bed
        vertices_mm, forces = vertices_mm[:, _ROD_TO_PRINT], forces[:, _ROD_TO_PRINT]
    solid = Manifold(Mesh(vert_properties=vertices_mm.astype(np.float32), tri_verts=np.asarray(mesh.faces, np.uint32)))
    if site.kind == "rod":
        solid = solid.trim_by_plane([0.0, 0.0, 1.0], 0.0)
    top_z = float(vertices_mm[:, 2].max())
    tip = vertices_mm[vertices_mm[:, 2] >= top_z - 1e-6].mean(axis=0)
    strength = PLA_INTERLAYER_TENSILE_MPA * solid_fraction
    layer_factor = float("inf")
    base = dims.flange_thickness_m * 1e3 if site.kind == "face" else 0.0
    for z in np.arange(base + LAYER_STEP_MM, top_z - FINGER_PAD_MM, LAYER_STEP_MM):
        section = section_properties([np.asarray(p, float) for p in solid.slice(float(z)).to_polygons()])
        if section is not None:
            stress = peak_tension_mpa(section, float(z), forces, tip)
            layer_factor = min(layer_factor, strength / stress if stress > 1e-9 else float("inf"))
    mount_factor = _mount_factor(params, site, solid, forces, tip, dims)
    if mount_factor < layer_factor:
        return StrengthEstimate(mount_factor, "mount", load)
    return StrengthEstimate(layer_factor, "layers" if np.isfinite(layer_factor) else "none", load)


def _mount_factor(params, site: Site, solid: Manifold, forces: np.ndarray, tip: np.ndarray,
                  dims: FaceMountDims) -> float:
    if site.kind == "rod":  # the halves glued along the split
        joint = section_properties([np.asarray(p, float) for p in solid.slice(0.05).to_polygons()])
        glue = peak_tension_mpa(joint, 0.05, forces, tip) if joint is not None else 0.0
        return GLUE_TENSILE_MPA / glue if glue > 1e-9 else float("inf")
    layout = layout_flange(face_footprint(params, dims), site.face_size_m, dims)
    lo, hi = layout.pad_lo_m * 1e3, layout.pad_hi_m * 1e3
    pad = section_properties([np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])])
    glue = peak_tension_mpa(pad, 0.0, forces, tip)
    holes = np.asarray(layout.holes_m, float) * 1e3
    pull = max(screw_tension_n(holes, f, tip) for f in forces)
    glue_factor = GLUE_TENSILE_MPA / glue if glue > 1e-9 else float("inf")
    screw_factor = M3_PULLOUT_N / pull if pull > 1e-9 else float("inf")
    return max(glue_factor, screw_factor)
