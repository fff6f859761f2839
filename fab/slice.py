"""`fab slice`: G-code for an exported folder with the real PrusaSlicer command line.

The printer profiles (Ender-3, Ender-5; PLA, 0.4 mm nozzle, 0.2 mm layers) live in `fab/profiles/`.
Every G-code's own settings block is read back and checked against its profile (bed, nozzle,
material, temperatures, layer height): a slicer that fell back to another printer is an error.
Each piece listed in `report.json` is sliced as exported (print orientation, mm); PrusaSlicer centres
it on the bed. Support is switched on for a piece whose report says it needs it. The slicer's
estimated print time and filament use are added to `report.json` (atomically). G-code is written
under temporary names and renamed when every piece has sliced.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

from learn.atomic_files import replacing_all, write_json_atomic
from learn.json_files import read_json

from .errors import SlicerError
from .export import export_report_path
from .options import get_printer

PROFILES_DIR = Path(__file__).resolve().parent / "profiles"
SLICER_NAMES = ("prusa-slicer", "prusa-slicer-console", "PrusaSlicer")
INSTALL_HINT = (
    "PrusaSlicer is not installed. On Debian/Ubuntu: `sudo apt-get install prusa-slicer`; "
    "elsewhere download it from https://www.prusa3d.com/prusaslicer/ and put `prusa-slicer` on PATH."
)
SLICE_TIMEOUT_S = 600
TIME_RE = re.compile(r"^; estimated printing time \(normal mode\) = (.+)$", re.M)
FILAMENT_RE = {
    key: re.compile(rf"^; filament used \[{unit}\] = ([0-9.]+)", re.M)
    for key, unit in (("filament_mm", "mm"), ("filament_cm3", "cm3"), ("filament_g", "g"))
}


# The settings a G-code must have been sliced with for the printer it was asked for: the bed, the
# nozzle, the material and its temperatures, the layer height. PrusaSlicer falls back to its defaults
# for a profile it cannot read, so these are read back from the G-code's own settings block.
CHECKED_SETTINGS = ("bed_shape", "max_print_height", "nozzle_diameter", "filament_type", "temperature",
                    "first_layer_temperature", "bed_temperature", "first_layer_bed_temperature", "layer_height")
SETTING_RE = re.compile(r"^; ([a-z_]+) = (.*)$", re.M)


def profile_settings(printer_name: str) -> dict[str, str]:
    """The CHECKED_SETTINGS of the printer's profile, as its .ini gives them."""
    values = {}
    for line in profile_path(printer_name).read_text().splitlines():
        key, sep, value = line.partition("=")
        if sep and key.strip() in CHECKED_SETTINGS:
            values[key.strip()] = value.strip()
    return values


def check_gcode_settings(gcode_text: str, printer_name: str) -> None:
    """SlicerError unless the G-code was sliced with the printer profile's bed, nozzle, material,
    temperatures and layer height (its settings block against `fab/profiles/<printer>.ini`)."""
    found = dict(SETTING_RE.findall(gcode_text))
    wanted = profile_settings(printer_name)
    wrong = [f"{key} {found.get(key, 'missing')!r} (the {printer_name} profile: {value!r})"
             for key, value in wanted.items() if found.get(key, "").strip() != value]
    if wrong:
        raise SlicerError(f"the G-code was not sliced with the {printer_name} profile: " + "; ".join(wrong))


@dataclass(frozen=True)
class SliceResult:
    piece: str
    gcode: str
    print_time_s: int
    print_time: str
    filament_mm: float
    filament_g: float


def find_slicer() -> str:
    for name in SLICER_NAMES:
        path = shutil.which(name)
        if path:
            return path
    raise SlicerError(INSTALL_HINT)


def profile_path(printer_name: str) -> Path:
    printer = get_printer(printer_name)
    path = PROFILES_DIR / f"{printer.name}.ini"
    if not path.is_file():
        raise SlicerError(f"printer profile {path} is missing")
    return path


def parse_duration_s(text: str) -> int:
    """'1d 2h 3m 4s' (any subset) -> seconds."""
    units = {"d": 86400, "h": 3600, "m": 60, "s": 1}
    parts = re.findall(r"(\d+)([dhms])", text)
    if not parts:
        raise SlicerError(f"cannot read the print time {text!r}")
    return sum(int(n) * units[u] for n, u in parts)


def read_estimates(gcode_text: str) -> dict:
    time_match = TIME_RE.search(gcode_text)
    if time_match is None:
        raise SlicerError("the G-code has no '; estimated printing time' line")
    values = {
        "print_time": time_match.group(1).strip(),
        "print_time_s": parse_duration_s(time_match.group(1)),
    }
    for key, pattern in FILAMENT_RE.items():
        match = pattern.search(gcode_text)
        if match is None:
            raise SlicerError(f"the G-code has no '; filament used' line for {key}")
        values[key] = float(match.group(1))
    return values


def slice_stl(stl_path: Path, gcode_path: Path, printer_name: str, support: bool) -> dict:
    """Slice one STL with PrusaSlicer; returns the estimates read from the G-code."""
    command = [find_slicer(), "--export-gcode", "--load", str(profile_path(printer_name))]
    if support:
        command.append("--support-material")
    command += ["--output", str(gcode_path), str(stl_path)]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=SLICE_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        raise SlicerError(f"PrusaSlicer took longer than {SLICE_TIMEOUT_S} s on {stl_path.name}") from None
    if done.returncode != 0 or not gcode_path.is_file():
        lines = [ln for ln in (done.stderr + done.stdout).splitlines() if "[trace]" not in ln][-5:]
        raise SlicerError(
            f"PrusaSlicer failed on {stl_path.name} (exit {done.returncode}): " + " | ".join(lines)
        )
    text = gcode_path.read_text(errors="replace")
    check_gcode_settings(text, printer_name)
    return read_estimates(text)


def slice_export(folder: Path, printer_name: str) -> list[SliceResult]:
    """Slice every piece of an export folder and add the estimates to its report.json."""
    folder = Path(folder)
    report_path = export_report_path(folder, SlicerError)
    report = read_json(report_path, SlicerError, "a readable report")
    if not isinstance(report, dict) or not isinstance(report.get("pieces"), list):
        raise SlicerError(f"{report_path} lists no pieces: re-export the run")
    find_slicer()
    printer = get_printer(printer_name)
    pieces = report["pieces"]
    stls = [folder / piece["file"] for piece in pieces]
    gcodes = [stl.with_name(f"{stl.stem}_{printer.name}.gcode") for stl in stls]
    results = []
    # Every piece's G-code appears only once all have sliced; PrusaSlicer wants the extension.
    with replacing_all(gcodes, suffix=".gcode") as staged:
        for piece, stl, gcode, tmp in zip(pieces, stls, gcodes, staged, strict=True):
            est = slice_stl(stl, tmp, printer.name, support=bool(piece.get("needs_support")))
            results.append(
                SliceResult(
                    piece=piece["name"],
                    gcode=gcode.name,
                    print_time_s=est["print_time_s"],
                    print_time=est["print_time"],
                    filament_mm=est["filament_mm"],
                    filament_g=est["filament_g"],
                )
            )
            piece.setdefault("slices", {})[printer.name] = {
                "gcode": gcode.name,
                "support": bool(piece.get("needs_support")),
                **est,
            }
    report.setdefault("slicing", {})[printer.name] = {
        "slicer": _slicer_version(),
        "profile": f"fab/profiles/{printer.name}.ini",
        "print_time_s": sum(r.print_time_s for r in results),
        "filament_g": round(sum(r.filament_g for r in results), 2),
        "filament_mm": round(sum(r.filament_mm for r in results), 2),
    }
    write_json_atomic(report_path, report)
    return results


def _slicer_version() -> str:
    try:
        done = subprocess.run([find_slicer(), "--help"], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return "unknown"
    match = re.search(r"PrusaSlicer-[^\s]+", done.stdout)
    return match.group(0) if match else "unknown"
