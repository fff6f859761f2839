"""What a PrusaSlicer G-code says about itself: its settings block, its estimates, and its toolpath.

PrusaSlicer ends every G-code with the full config it sliced with (`; key = value` lines), writes
`; estimated printing time` and `; filament used` lines, and tags each stretch of moves with its
feature (`;TYPE:Perimeter`, `;TYPE:Support material`, ...). Lengths are mm of filament, positions mm
on the bed. `; filament used` does not count the start G-code's priming line (`;TYPE:Custom`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from .errors import SlicerError

TIME_RE = re.compile(r"^; estimated printing time \(normal mode\) = (.+)$", re.M)
FILAMENT_RE = {
    key: re.compile(rf"^; filament used \[{unit}\] = ([0-9.]+)", re.M)
    for key, unit in (("filament_mm", "mm"), ("filament_cm3", "cm3"), ("filament_g", "g"))
}
SETTING_RE = re.compile(r"^; ([a-z_0-9]+) = (.*)$", re.M)
CONFIG_BEGIN = "; prusaslicer_config = begin"

# Features whose plastic does not stay on the part: support is broken off, the skirt and brim are
# peeled away, the priming line is the start G-code's (not counted in `; filament used`).
NOT_PART_FEATURES = ("Support material", "Support material interface", "Skirt/Brim", "Wipe tower", "Custom")
MOVE_RE = re.compile(r"^G[01] ")
AXIS_RE = re.compile(r" ([XYE])(-?[0-9.]+)")


def read_settings(gcode_text: str) -> dict[str, str]:
    """The settings block's `key: value` (from its `prusaslicer_config = begin` line on, if it has one)."""
    start = gcode_text.rfind(CONFIG_BEGIN)
    return dict(SETTING_RE.findall(gcode_text[start:] if start >= 0 else gcode_text))


def parse_duration_s(text: str) -> int:
    """'1d 2h 3m 4s' (any subset) -> seconds."""
    units = {"d": 86400, "h": 3600, "m": 60, "s": 1}
    parts = re.findall(r"(\d+)([dhms])", text)
    if not parts:
        raise SlicerError(f"cannot read the print time {text!r}")
    return sum(int(n) * units[u] for n, u in parts)


def read_estimates(gcode_text: str) -> dict:
    """print_time (as PrusaSlicer writes it), print_time_s, filament_mm, filament_cm3, filament_g."""
    time_match = TIME_RE.search(gcode_text)
    if time_match is None:
        raise SlicerError("the G-code has no '; estimated printing time' line")
    values = {"print_time": time_match.group(1).strip(), "print_time_s": parse_duration_s(time_match.group(1))}
    for key, pattern in FILAMENT_RE.items():
        match = pattern.search(gcode_text)
        if match is None:
            raise SlicerError(f"the G-code has no '; filament used' line for {key}")
        values[key] = float(match.group(1))
    return values


@dataclass(frozen=True)
class Toolpath:
    """Filament (mm) laid down per feature, and the XY box (mm) of the extrusions outside the start G-code."""

    feature_mm: dict[str, float]
    xy_min_mm: tuple[float, float] | None
    xy_max_mm: tuple[float, float] | None

    def part_fraction(self) -> float:
        """The share of the counted filament (`; filament used`) that stays on the part."""
        counted = {k: v for k, v in self.feature_mm.items() if k != "Custom"}
        total = sum(counted.values())
        part = sum(v for k, v in counted.items() if k not in NOT_PART_FEATURES)
        return part / total if total > 0 else 0.0


def read_toolpath(gcode_text: str) -> Toolpath:
    """Filament per feature from the extruding moves (relative or absolute E, `G92 E` resets)."""
    feature, relative, e_now = "Custom", False, 0.0
    feature_mm: dict[str, float] = {}
    lo, hi = [float("inf")] * 2, [float("-inf")] * 2
    for line in gcode_text.splitlines():
        if line.startswith(";TYPE:"):
            feature = line[6:].strip()
        elif MOVE_RE.match(line):
            axes = dict(AXIS_RE.findall(line.split(";", 1)[0]))
            if "E" not in axes:
                continue
            e = float(axes["E"])
            step = e if relative else e - e_now
            e_now = e_now + e if relative else e
            if step > 0 and ("X" in axes or "Y" in axes):
                feature_mm[feature] = feature_mm.get(feature, 0.0) + step
                if feature != "Custom":
                    for i, axis in enumerate("XY"):
                        if axis in axes:
                            lo[i], hi[i] = min(lo[i], float(axes[axis])), max(hi[i], float(axes[axis]))
        elif line.startswith("M83"):
            relative = True
        elif line.startswith("M82"):
            relative = False
        elif line.startswith("G92"):
            match = re.search(r" E(-?[0-9.]+)", line)
            if match:
                e_now = float(match.group(1))
    seen = lo[0] <= hi[0] and lo[1] <= hi[1]
    return Toolpath(feature_mm, (lo[0], lo[1]) if seen else None, (hi[0], hi[1]) if seen else None)


def is_same_setting(found: str, wanted: str) -> bool:
    """Equal as PrusaSlicer means them: numbers (and lists and points of numbers) by value, so that a
    user's `0.40` is the G-code's `0.4`; anything else as text."""
    found, wanted = found.strip(), wanted.strip()
    if found == wanted:
        return True
    tokens = [re.split(r"[,;x]", s.replace("%", "")) for s in (found, wanted)]
    try:
        numbers = [[float(t) for t in ts] for ts in tokens]
    except ValueError:
        return False
    return len(numbers[0]) == len(numbers[1]) and all(abs(a - b) <= 1e-6 for a, b in zip(*numbers, strict=True))


# The settings a person printing the part, or judging its strength, wants to see: report.json's names
# (with units) for the G-code's keys.
SUMMARY_SETTINGS = (
    ("printer_model", "printer_model", str),
    ("nozzle_diameter", "nozzle_diameter_mm", float),
    ("layer_height", "layer_height_mm", float),
    ("first_layer_height", "first_layer_height_mm", float),
    ("perimeters", "perimeters", int),
    ("extrusion_width", "extrusion_width_mm", float),
    ("top_solid_layers", "top_solid_layers", int),
    ("bottom_solid_layers", "bottom_solid_layers", int),
    ("fill_density", "infill_percent", float),
    ("fill_pattern", "infill_pattern", str),
    ("support_material", "support", bool),
    ("support_material_threshold", "support_threshold_deg", float),
    ("filament_type", "filament_type", str),
    ("filament_diameter", "filament_diameter_mm", float),
    ("filament_density", "filament_density_g_cm3", float),
    ("temperature", "nozzle_temperature_c", float),
    ("first_layer_temperature", "first_layer_nozzle_temperature_c", float),
    ("bed_temperature", "bed_temperature_c", float),
    ("first_layer_bed_temperature", "first_layer_bed_temperature_c", float),
)


def summarise_settings(settings: dict[str, str]) -> dict:
    """SUMMARY_SETTINGS from a G-code's settings, typed; a value that does not read as its type (a
    width given as a percentage) is kept as the G-code writes it."""
    summary = {}
    for key, name, kind in SUMMARY_SETTINGS:
        if key not in settings:
            continue
        text = settings[key].split(",")[0].strip()  # one extruder
        try:
            if kind is bool:
                summary[name] = text == "1"
            elif kind is str:
                summary[name] = text
            else:
                summary[name] = kind(float(text.rstrip("%")))
        except ValueError:
            summary[name] = text
    return summary
