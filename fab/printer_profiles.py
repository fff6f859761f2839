"""Printer profiles: the flat PrusaSlicer configs `fab slice` loads, built in (`fab/profiles/<name>.ini`)
or a user's own file.

A profile is a flat `key = value` file, as PrusaSlicer's File > Export > Export Config writes it
(`#` comments; no `[section]` headers: those are config bundles). Bed and build height are in mm,
read from `bed_shape` (the bed's corner points, "0x0,220x0,220x220,0x220") and `max_print_height`.
The built-in profiles name the printers they are for in `printer_notes`, which `fab slice --help` shows.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from .errors import SlicerError

PROFILES_DIR = Path(__file__).resolve().parent / "profiles"
REQUIRED_KEYS = ("bed_shape", "nozzle_diameter")
MAX_PROFILE_BYTES = 1_000_000  # PrusaSlicer's full exported config is about 15 kB


class ProfileError(SlicerError):
    """A printer profile that is missing, not text, a bundle, or without the bed or nozzle."""


@dataclass(frozen=True)
class PrinterProfile:
    """A PrusaSlicer config file and the settings it gives (values as the file writes them)."""

    name: str  # the built-in profile's name, or the user's file name without .ini
    path: Path
    settings: dict[str, str]
    builtin: bool

    @property
    def bed_mm(self) -> tuple[float, float, float, float]:
        """(x_min, y_min, x_max, y_max) of the bed polygon, mm."""
        points = _bed_points(self.settings["bed_shape"], self.path)
        xs, ys = [p[0] for p in points], [p[1] for p in points]
        return min(xs), min(ys), max(xs), max(ys)

    @property
    def bed_size_mm(self) -> tuple[float, float]:
        x0, y0, x1, y1 = self.bed_mm
        return x1 - x0, y1 - y0

    @property
    def bed_centre_mm(self) -> tuple[float, float]:
        x0, y0, x1, y1 = self.bed_mm
        return (x0 + x1) / 2.0, (y0 + y1) / 2.0

    @property
    def max_print_height_mm(self) -> float:
        # PrusaSlicer's own default when a user's profile leaves the height out.
        return _number(self.settings.get("max_print_height", "200"), "max_print_height", self.path)

    @property
    def build_volume_mm(self) -> tuple[float, float, float]:
        return (*self.bed_size_mm, self.max_print_height_mm)

    @property
    def description(self) -> str:
        return self.settings.get("printer_notes", "").strip() or str(self.path)

    @property
    def label(self) -> str:
        """How report.json names the profile: a built-in one by its path in the repository."""
        return f"fab/profiles/{self.path.name}" if self.builtin else str(self.path)


def builtin_names() -> list[str]:
    return sorted(p.stem for p in PROFILES_DIR.glob("*.ini"))


def builtin_profile(name: str) -> PrinterProfile:
    path = PROFILES_DIR / f"{name}.ini"
    if not path.is_file():
        raise ProfileError(f"unknown printer {name!r}; choose one of {builtin_names()} or give --profile FILE")
    return read_profile(path, builtin=True)


def read_profile(path: Path, builtin: bool = False) -> PrinterProfile:
    """The profile in `path`; ProfileError naming the problem when it is not a usable PrusaSlicer config."""
    path = Path(path)
    if not path.is_file():
        raise ProfileError(f"printer profile {path} does not exist")
    if path.stat().st_size > MAX_PROFILE_BYTES:
        raise ProfileError(f"printer profile {path} is over {MAX_PROFILE_BYTES // 1000} kB: not a PrusaSlicer config")
    data = path.read_bytes()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = None
    if text is None or "\x00" in text:
        raise ProfileError(f"printer profile {path} is not a text file (a PrusaSlicer .ini is)")
    settings = {}
    for number, line in enumerate(text.splitlines(), start=1):
        line = line.strip()
        if not line or line.startswith(("#", ";")):
            continue
        if line.startswith("["):
            raise ProfileError(f"printer profile {path} line {number} starts a section {line!r}: a config bundle, "
                               "not one printer's config (in PrusaSlicer: File > Export > Export Config)")
        key, sep, value = line.partition("=")
        if not sep:
            raise ProfileError(f"printer profile {path} line {number} is not 'key = value': {line[:60]!r}")
        settings[key.strip()] = value.strip()
    missing = [key for key in REQUIRED_KEYS if not settings.get(key)]
    if missing:
        raise ProfileError(f"printer profile {path} has no {' or '.join(missing)}: not a PrusaSlicer printer config")
    profile = PrinterProfile(name=path.stem, path=path.resolve(), settings=settings, builtin=builtin)
    _number(settings["nozzle_diameter"].split(",")[0], "nozzle_diameter", path)
    _bed_points(settings["bed_shape"], path)  # a bed that cannot be read is refused here, not mid-slice
    return profile


def load_profile(printer: str | None = None, profile_file: Path | None = None) -> PrinterProfile:
    """The profile `fab slice` uses: the user's file when given, else the built-in printer's."""
    if profile_file is not None:
        return read_profile(profile_file)
    return builtin_profile(printer or "ender3")


def _bed_points(text: str, path: Path) -> list[tuple[float, float]]:
    points = []
    for corner in text.split(","):
        x, sep, y = corner.strip().partition("x")
        if not sep:
            raise ProfileError(f"printer profile {path}: bed_shape {text!r} is not 'XxY,XxY,...' corner points")
        points.append((_number(x, "bed_shape", path), _number(y, "bed_shape", path)))
    if len(points) < 3:
        raise ProfileError(f"printer profile {path}: bed_shape {text!r} has fewer than 3 corners")
    return points


def _number(text: str, key: str, path: Path) -> float:
    try:
        value = float(text)
    except ValueError:
        raise ProfileError(f"printer profile {path}: {key} {text!r} is not a number") from None
    if not math.isfinite(value) or value < 0:
        raise ProfileError(f"printer profile {path}: {key} {text!r} is not a size")
    return value
