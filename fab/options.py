"""Options of the fabrication stage: printer, fit clearance, nozzle, and the mount dimensions (mm).

Frozen dataclasses; `FabOptions.validate` rejects values a real print cannot use.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from learn.design.mountability import FACE_MOUNT, FaceMountDims
from learn.sim.adapted_urdf import PrintedMass

from .errors import FabError
from .printer_profiles import builtin_names, builtin_profile
from .units import m_to_mm, mm_to_m


@dataclass(frozen=True)
class Printer:
    """An FDM printer's build volume (mm) and the profile file (fab/profiles/<name>.ini)."""

    name: str
    build_volume_mm: tuple[float, float, float]


# One per built-in profile (fab/profiles/*.ini), whose bed_shape and max_print_height are the truth.
PRINTERS: dict[str, Printer] = {
    name: Printer(name, builtin_profile(name).build_volume_mm) for name in builtin_names()
}


@dataclass(frozen=True)
class MountDims:
    """Dimensions of the mounts, chosen for M3 hardware, PLA and a 0.4 mm nozzle.

    The flange's layout and the neck are `learn.design.mountability`'s (the rule the design step applies):
    their defaults are its `FACE_MOUNT`, and `face_mount` hands them back to it in metres.
    """

    flange_thickness_mm: float = m_to_mm(FACE_MOUNT.flange_thickness_m)  # 3 mm: 7.5 walls at 0.4 mm
    flange_margin_mm: float = m_to_mm(FACE_MOUNT.flange_margin_m)  # pad beyond the footprint without holes
    flange_corner_radius_mm: float = 2.0  # rounded corners lift less from the bed
    screw_hole_mm: float = 3.4  # M3 clearance hole
    countersink_mm: float = m_to_mm(FACE_MOUNT.countersink_m)  # M3 countersunk head, 90 degree cone
    hole_gap_mm: float = m_to_mm(FACE_MOUNT.hole_gap_m)  # body's shadow to countersink rim
    hole_edge_mm: float = m_to_mm(FACE_MOUNT.hole_edge_m)  # countersink rim to flange edge
    neck_height_fraction: float = FACE_MOUNT.neck_height_fraction  # mesh designs: the body slab in the neck
    neck_min_height_mm: float = m_to_mm(FACE_MOUNT.neck_min_height_m)
    sleeve_wall_mm: float = 6.0  # rod sites: sleeve radius beyond the rod channel (room for a pin)
    sleeve_overhang_mm: float = 5.0  # rod sites: sleeve length beyond a handle's foot on each side
    pin_diameter_mm: float = 1.75  # alignment pins are cut from 1.75 mm filament
    pin_depth_mm: float = 3.0  # blind depth into each half (pin length 2 x depth - 0.5)
    pin_wall_mm: float = 1.2  # 3 lines between the pin hole and the rod channel
    max_pins: int = 4
    circular_segments: int = 64

    def face_mount(self) -> FaceMountDims:
        """The flange's and the neck's dimensions in metres, as `learn.design.mountability` takes them."""
        return FaceMountDims(
            flange_thickness_m=mm_to_m(self.flange_thickness_mm), flange_margin_m=mm_to_m(self.flange_margin_mm),
            countersink_m=mm_to_m(self.countersink_mm), hole_gap_m=mm_to_m(self.hole_gap_mm),
            hole_edge_m=mm_to_m(self.hole_edge_mm), neck_height_fraction=self.neck_height_fraction,
            neck_min_height_m=mm_to_m(self.neck_min_height_mm),
        )


@dataclass(frozen=True)
class FabOptions:
    """What a person chooses at export: printer, fit clearance per side, nozzle diameter."""

    printer: Printer = PRINTERS["ender3"]
    clearance_mm: float = 0.3  # sliding fit on the rod; 0.1 press fit .. 0.5 loose
    nozzle_mm: float = 0.4
    layer_height_mm: float = 0.2
    infill_fraction: float = PrintedMass().infill_fraction  # the profiles' fill_density
    mount: MountDims = field(default_factory=MountDims)

    CLEARANCE_RANGE_MM = (0.05, 0.6)
    NOZZLE_RANGE_MM = (0.2, 1.2)

    @property
    def min_wall_mm(self) -> float:
        """Two perimeters."""
        return 2.0 * self.nozzle_mm

    @property
    def printed_mass(self) -> PrintedMass:
        """The shell and infill the slicer profile prints, as training simulates them."""
        return PrintedMass(shell_mm=self.min_wall_mm, infill_fraction=self.infill_fraction)

    @property
    def min_feature_mm(self) -> float:
        """One extrusion line."""
        return self.nozzle_mm

    def validate(self) -> None:
        for name, value, (low, high) in (
            ("clearance_mm", self.clearance_mm, self.CLEARANCE_RANGE_MM),
            ("nozzle_mm", self.nozzle_mm, self.NOZZLE_RANGE_MM),
        ):
            if not isinstance(value, (int, float)) or not math.isfinite(value) or not low <= value <= high:
                raise FabError(f"{name} = {value!r} is outside [{low}, {high}]")


def get_printer(name: str) -> Printer:
    try:
        return PRINTERS[name]
    except KeyError:
        raise FabError(f"unknown printer {name!r}; choose one of {sorted(PRINTERS)}") from None
