"""Checks of a sliced job against what was asked: the profile's settings in the G-code's own header,
the toolpath on the bed, and the plastic against the simulation's mass model.

PrusaSlicer falls back to a generic printer for a profile it cannot apply and still writes G-code,
so the header is read back: a G-code sliced for another printer, nozzle, bed or material is refused.
The mass is a warning only: the model (`learn.sim.adapted_urdf.PrintedMass`: a 0.8 mm shell around 40 %
infill) is what the robot learned with, and a gap says how far the printed part's weight is off it.
"""

from __future__ import annotations

from .errors import SlicerError
from .gcode_file import Toolpath, is_same_setting
from .printer_profiles import PrinterProfile

# What a G-code must have been sliced with for the printer asked for: the printer, its bed and nozzle,
# the material and its temperatures, the layer height.
CHECKED_SETTINGS = ("printer_model", "bed_shape", "max_print_height", "nozzle_diameter", "filament_type",
                    "temperature", "first_layer_temperature", "bed_temperature", "first_layer_bed_temperature",
                    "layer_height")
MASS_TOLERANCE = 0.10  # of the model's grams
BED_EDGE_MM = 0.5  # a skirt line may touch the bed's edge by its half width


def wanted_settings(profile: PrinterProfile, support: bool | None = None) -> dict[str, str]:
    """The CHECKED_SETTINGS the profile gives (a user's profile may leave some to PrusaSlicer's defaults,
    which are then not checked), and support_material when the job asked for support."""
    wanted = {key: profile.settings[key] for key in CHECKED_SETTINGS if key in profile.settings}
    if support:
        wanted["support_material"] = "1"
    return wanted


def check_gcode_settings(settings: dict[str, str], profile: PrinterProfile, support: bool | None = None) -> None:
    """SlicerError, one line naming each field with the G-code's and the profile's values, unless the
    G-code's settings (`gcode_file.read_settings`) are the profile's."""
    wrong = [f"{key} {settings.get(key, 'missing')!r} (the {profile.name} profile: {value!r})"
             for key, value in wanted_settings(profile, support).items()
             if key not in settings or not is_same_setting(settings[key], value)]
    if wrong:
        raise SlicerError(f"the G-code was not sliced with the {profile.name} profile ({profile.label}): "
                          + "; ".join(wrong))


def check_on_bed(toolpath: Toolpath, profile: PrinterProfile, job: str) -> None:
    """SlicerError unless every extrusion of the job lies on the profile's bed."""
    if toolpath.xy_min_mm is None:
        raise SlicerError(f"the G-code of {job} extrudes nothing")
    x0, y0, x1, y1 = profile.bed_mm
    (lx, ly), (hx, hy) = toolpath.xy_min_mm, toolpath.xy_max_mm
    if lx < x0 - BED_EDGE_MM or ly < y0 - BED_EDGE_MM or hx > x1 + BED_EDGE_MM or hy > y1 + BED_EDGE_MM:
        raise SlicerError(f"the G-code of {job} prints off the {profile.name} bed: extrusions span "
                          f"x {lx:.1f}..{hx:.1f}, y {ly:.1f}..{hy:.1f} mm, the bed "
                          f"x {x0:g}..{x1:g}, y {y0:g}..{y1:g} mm")


def compare_mass(part_g: float, model_g: float) -> dict:
    """The sliced part's grams (support and skirt left out) against the simulation's mass model."""
    difference = (part_g - model_g) / model_g if model_g > 0 else None
    return {
        "sliced_part_g": round(part_g, 2),
        "model_g": round(model_g, 2),
        "difference": None if difference is None else round(difference, 4),
        "tolerance": MASS_TOLERANCE,
        "within_tolerance": difference is not None and abs(difference) <= MASS_TOLERANCE,
        "model": "report.json simulation.mass_kg: the part's volume at PLA density x its solid fraction "
                 "(a 0.8 mm shell around 40 % infill, learn.sim.adapted_urdf.PrintedMass)",
    }


def mass_warning(mass: dict) -> str | None:
    if mass["within_tolerance"]:
        return None
    if mass["difference"] is None:
        return f"the simulation's mass model gives no weight to compare the sliced {mass['sliced_part_g']:.1f} g with"
    return (f"the sliced part takes {mass['sliced_part_g']:.1f} g of PLA (support and skirt left out), the "
            f"simulation's mass model {mass['model_g']:.1f} g: {mass['difference']:+.0%}, beyond "
            f"{mass['tolerance']:.0%}; the robot learned with a part of the model's weight")
