"""`fab slice`: G-code and a 3MF project for an export folder, with the real PrusaSlicer command line.

The printer profiles live in `fab/profiles/` (`fab.printer_profiles`); a user's own PrusaSlicer .ini
can stand in for them. Every piece listed in `report.json` goes onto one plate, one job, when
PrusaSlicer's arrangement of them fits the bed (a two-half sleeve prints in one go); otherwise each
piece is a job of its own. For each job, PrusaSlicer arranges the pieces (`--export-3mf --merge`, as
exported: print orientation, mm), the job's project is written with the profile's full config
(`fab.project_3mf`), and the G-code is sliced from that project, so that the project a person opens
and the G-code are the same print. Support is on for a job with a piece whose report says it needs it.

Each G-code's header is checked against the profile and its toolpath against the bed
(`fab.slice_checks`); the part's grams (support and skirt left out) are compared with the
simulation's mass model (a warning). G-code and projects are written under temporary names and
renamed when every job has sliced and passed; then the report's slice section is written atomically,
after the assembly page (`fab.assembly`) is drawn again with the slicer's figures.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from learn.common.atomic_files import replacing_all, write_json_atomic
from learn.common.json_files import read_json

from . import assembly, gcode_file, project_3mf, slice_checks
from .errors import SlicerError
from .export import REPORT_FILE, export_report_path, record_hashes
from .printer_profiles import PrinterProfile, load_profile

SLICER_NAMES = ("prusa-slicer", "prusa-slicer-console", "PrusaSlicer")
INSTALL_HINT = (
    "PrusaSlicer is not installed. On Debian/Ubuntu: `sudo apt-get install prusa-slicer`; "
    "elsewhere download it from https://www.prusa3d.com/prusaslicer/ and put `prusa-slicer` on PATH."
)
SLICE_TIMEOUT_S = 600
PROJECT_FILE = "part.3mf"


@dataclass(frozen=True)
class SliceJob:
    """One plate: its pieces, its files (names in the export folder) and PrusaSlicer's estimates."""

    pieces: tuple[str, ...]
    gcode: str
    project: str
    support: bool
    print_time: str
    print_time_s: int
    filament_mm: float
    filament_g: float
    part_g: float  # of filament_g, what stays on the part (no support, skirt or brim)
    footprint_mm: tuple[float, float]
    settings: dict  # the G-code's settings as `gcode_file.summarise_settings` gives them

    def to_json(self) -> dict:
        return {"pieces": list(self.pieces), "gcode": self.gcode, "project": self.project, "support": self.support,
                "print_time": self.print_time, "print_time_s": self.print_time_s,
                "filament_mm": self.filament_mm, "filament_g": self.filament_g, "part_g": round(self.part_g, 2),
                "support_and_skirt_g": round(self.filament_g - self.part_g, 2),
                "footprint_mm": [round(v, 1) for v in self.footprint_mm]}


@dataclass(frozen=True)
class Sliced:
    """What `slice_export` did: the jobs, the section it wrote into report.json, and what to tell."""

    key: str  # the section's name in report.json's "slicing"
    jobs: tuple[SliceJob, ...]
    section: dict
    notes: tuple[str, ...]  # how the pieces were laid out
    warnings: tuple[str, ...]


def find_slicer() -> str:
    for name in SLICER_NAMES:
        path = shutil.which(name)
        if path:
            return path
    raise SlicerError(INSTALL_HINT)


def section_key(profile: PrinterProfile) -> str:
    """A built-in profile's section is its printer's name; a user's file is kept apart from them."""
    return profile.name if profile.builtin else f"profile-{profile.name}"


def slice_export(folder: Path, printer: str = "ender3", profile_file: Path | None = None) -> Sliced:
    """Slice every piece of an export folder and write the slice section into its report.json."""
    folder = Path(folder)
    report_path = export_report_path(folder, SlicerError)
    report = read_json(report_path, SlicerError, "a readable report")
    sliced = slice_folder(folder, report, load_profile(printer, profile_file))
    assembly.write_assembly(folder, report)  # the page shows the slicer's time, grams and settings
    record_hashes(folder, report, (assembly.PDF_FILE, assembly.PNG_FILE))
    write_json_atomic(report_path, report)
    return sliced


def slice_folder(folder: Path, report: dict, profile: PrinterProfile) -> Sliced:
    """Slice the pieces `report` lists into `folder` and put the slice section into `report` (the caller
    writes it: `fab export --slice` does so in its staging folder, with the rest of the export)."""
    folder = Path(folder)
    if not isinstance(report, dict) or not isinstance(report.get("pieces"), list) or not report["pieces"] \
            or not all(isinstance(p, dict) for p in report["pieces"]):
        raise SlicerError(f"{folder / REPORT_FILE} lists no pieces: re-export the run")
    slicer = find_slicer()
    pieces = report["pieces"]
    stls = [folder / str(piece.get("file")) for piece in pieces]
    for piece, stl in zip(pieces, stls, strict=True):
        if not stl.is_file():
            raise SlicerError(f"{stl} (piece {piece.get('name')!r} in {REPORT_FILE}) is missing: re-export the run")
        _check_fits(piece, profile)
    key = section_key(profile)
    with tempfile.TemporaryDirectory(prefix=".slice-", dir=folder) as scratch:
        groups, notes = _plan_plates(slicer, profile, pieces, stls, Path(scratch))
        names = [_job_names(str(report.get("run")), key, [pieces[i] for i in group], len(groups)) for group in groups]
        gcodes = [folder / gcode for gcode, _ in names]
        projects = [folder / project for _, project in names]
        jobs = []
        # Nothing appears until every job has sliced and passed its checks (PrusaSlicer wants the extensions).
        with replacing_all(gcodes, suffix=".gcode") as gcode_tmps, \
                replacing_all(projects, suffix=".3mf") as project_tmps:
            for n, group in enumerate(groups):
                jobs.append(_slice_job(slicer, profile, [pieces[i] for i in group], [stls[i] for i in group],
                                       gcode_tmps[n], project_tmps[n], names[n], Path(scratch) / f"job{n}"))
    section = _section(profile, jobs, report, notes)
    _forget_stale(folder, report, key, {n for pair in names for n in pair})
    report.setdefault("slicing", {})[key] = section
    return Sliced(key=key, jobs=tuple(jobs), section=section, notes=tuple(notes), warnings=tuple(section["warnings"]))


def _check_fits(piece: dict, profile: PrinterProfile) -> None:
    size = piece.get("size_mm")
    if not (isinstance(size, list) and len(size) == 3):
        return  # PrusaSlicer's toolpath is checked against the bed after slicing all the same
    volume = profile.build_volume_mm
    if any(s > v for s, v in zip(size, volume, strict=True)):
        raise SlicerError(f"piece {piece.get('name')!r} ({' x '.join(f'{s:.0f}' for s in size)} mm) does not fit the "
                          f"{profile.name} build volume ({' x '.join(f'{v:g}' for v in volume)} mm)")


def _plan_plates(slicer: str, profile: PrinterProfile, pieces: list, stls: list[Path],
                 scratch: Path) -> tuple[list[list[int]], list[str]]:
    """All pieces on one plate when PrusaSlicer's arrangement of them fits the bed, else one per piece."""
    if len(pieces) == 1:
        return [[0]], []
    arranged = scratch / "plate.3mf"
    _run([slicer, "--export-3mf", "--merge", "--load", str(profile.path), "--output", str(arranged), *map(str, stls)],
         arranged, "arranging the pieces")
    lo, hi = project_3mf.read_arrangement(arranged)
    size = hi - lo + 2.0 * _skirt_margin_mm(profile)
    bed = np.asarray(profile.bed_size_mm)
    if np.all(size <= bed):
        return [list(range(len(pieces)))], [f"{len(pieces)} pieces on one plate ({size[0]:.0f} x {size[1]:.0f} mm "
                                            f"with the skirt on the {bed[0]:g} x {bed[1]:g} mm bed), one job"]
    return [[i] for i in range(len(pieces))], [
        f"the {len(pieces)} pieces do not fit the {bed[0]:g} x {bed[1]:g} mm bed together (arranged "
        f"{size[0]:.0f} x {size[1]:.0f} mm with the skirt): one job per piece"]


def _skirt_margin_mm(profile: PrinterProfile) -> float:
    """How far the skirt reaches beyond the pieces (its distance plus its loops), mm."""
    try:
        loops = int(float(profile.settings.get("skirts", "1")))
        distance = float(profile.settings.get("skirt_distance", "6"))
        width = float(profile.settings.get("nozzle_diameter", "0.4").split(",")[0]) * 1.2
    except ValueError:
        return 10.0
    return distance + loops * width if loops > 0 else 0.0


def _job_names(run: str, key: str, pieces: list[dict], n_jobs: int) -> tuple[str, str]:
    """(G-code, project) names: a job of one piece is named after its STL, a plate after the run."""
    stem = Path(pieces[0]["file"]).stem if len(pieces) == 1 else run
    project = PROJECT_FILE if n_jobs == 1 else f"part_{pieces[0]['name']}.3mf"
    return f"{stem}_{key}.gcode", project


def _slice_job(slicer: str, profile: PrinterProfile, pieces: list[dict], stls: list[Path], gcode_tmp: Path,
               project_tmp: Path, names: tuple[str, str], scratch: Path) -> SliceJob:
    scratch.mkdir(parents=True, exist_ok=True)
    support = any(bool(p.get("needs_support")) for p in pieces)
    label = ", ".join(str(p.get("name")) for p in pieces)
    arranged, saved = scratch / "arranged.3mf", scratch / "config.ini"
    _run([slicer, "--export-3mf", "--merge", "--load", str(profile.path), "--output", str(arranged),
          *map(str, stls)], arranged, f"arranging {label}")
    _run([slicer, "--load", str(profile.path), *(["--support-material"] if support else []), "--save", str(saved)],
         saved, "writing the print settings")
    project_3mf.write_project(arranged, saved.read_text(), profile.bed_centre_mm, project_tmp)
    # The G-code is sliced from the project alone: what a person opening part.3mf gets is what was checked.
    _run([slicer, "--export-gcode", "--output", str(gcode_tmp), str(project_tmp)], gcode_tmp, f"slicing {label}")
    text = gcode_tmp.read_text(errors="replace")
    settings = gcode_file.read_settings(text)
    slice_checks.check_gcode_settings(settings, profile, support)
    toolpath = gcode_file.read_toolpath(text)
    slice_checks.check_on_bed(toolpath, profile, label)
    est = gcode_file.read_estimates(text)
    lo, hi = project_3mf.read_arrangement(arranged)
    return SliceJob(pieces=tuple(str(p.get("name")) for p in pieces), gcode=names[0], project=names[1],
                    support=support, print_time=est["print_time"], print_time_s=est["print_time_s"],
                    filament_mm=est["filament_mm"], filament_g=est["filament_g"],
                    part_g=est["filament_g"] * toolpath.part_fraction(),
                    footprint_mm=(float(hi[0] - lo[0]), float(hi[1] - lo[1])),
                    settings=gcode_file.summarise_settings(settings))


def _run(command: list[str], output: Path, what: str) -> None:
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=SLICE_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        raise SlicerError(f"PrusaSlicer took longer than {SLICE_TIMEOUT_S} s {what}") from None
    except OSError as exc:
        raise SlicerError(f"cannot run PrusaSlicer ({command[0]}): {exc.strerror or exc}") from None
    if done.returncode != 0 or not output.is_file():
        lines = [ln for ln in (done.stderr + done.stdout).splitlines() if ln.strip() and "[trace]" not in ln][-3:]
        raise SlicerError(f"PrusaSlicer failed {what} (exit {done.returncode}): " + " | ".join(lines))


def _section(profile: PrinterProfile, jobs: list[SliceJob], report: dict, notes: list[str]) -> dict:
    """report.json's slice section for this profile (the schema docs/reference.md describes)."""
    summary = dict(jobs[0].settings)
    summary["support"] = any(job.support for job in jobs)  # jobs differ only there
    model_kg = (report.get("simulation") or {}).get("mass_kg")
    mass = slice_checks.compare_mass(sum(j.part_g for j in jobs), 1000.0 * float(model_kg or 0.0))
    warning = slice_checks.mass_warning(mass)
    return {
        "slicer": _slicer_version(),
        "profile": profile.label,
        "printer": profile.description,
        "settings": summary,
        "plate": "one job" if len(jobs) == 1 else "one job per piece",
        "notes": notes,
        "jobs": [job.to_json() for job in jobs],
        "print_time_s": sum(j.print_time_s for j in jobs),
        "filament_g": round(sum(j.filament_g for j in jobs), 2),
        "filament_mm": round(sum(j.filament_mm for j in jobs), 2),
        "mass": mass,
        "warnings": [warning] if warning else [],
    }


def _forget_stale(folder: Path, report: dict, key: str, written: set[str]) -> None:
    """Remove the files an earlier slicing for `key` wrote that this one did not replace (a G-code per
    piece before the pieces shared a plate) and the per-piece entries older versions recorded. Projects
    are one per part, not per printer: another printer's section no longer names one replaced here."""
    slicing = report.get("slicing") or {}
    old = slicing.get(key) or {}
    names = {n for job in old.get("jobs", []) for n in (job.get("gcode"), job.get("project")) if n}
    for piece in report["pieces"]:
        entry = (piece.get("slices") or {}).pop(key, None)
        if entry and entry.get("gcode"):
            names.add(entry["gcode"])
        if piece.get("slices") == {}:
            del piece["slices"]
    for name in names - written:
        path = folder / name
        if path.parent == folder and path.is_file():
            path.unlink()
    for other, section in slicing.items():
        for job in section.get("jobs", []) if other != key and isinstance(section, dict) else []:
            if job.get("project") in names | written:
                job["project"] = None


def _slicer_version() -> str:
    try:
        done = subprocess.run([find_slicer(), "--help"], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired, SlicerError):
        return "unknown"
    match = re.search(r"PrusaSlicer-[^\s]+", done.stdout)
    return match.group(0) if match else "unknown"


__all__ = ["slice_export", "slice_folder", "find_slicer", "section_key", "Sliced", "SliceJob"]
