"""`fab export`: a run's design -> printed pieces (mm), the simulation mesh (m), URDF and report.

Everything is built and checked in memory first; a design that fails a check raises before any file
exists. Files are then written into a temporary sibling folder that is renamed onto
`<out>/<run name>/` in one step, so a failed export leaves nothing behind and a reader never sees a
half-written folder. Layout of the folder:

    <run>_<piece>.stl            binary STL, mm, print orientation, on z = 0 and centred (one per piece):
                                 every STL at the top of the folder is print-ready
    part.png                     the printed pieces in print orientation
    template.pdf, template.png   a face mount's 1:1 drilling and placement template (A4, `fab.template`)
    assembly.pdf, assembly.png   the one page to print the part, mount it and place the robot by (A4,
                                 `fab.assembly`), drawn last, from the finished report
    report.json                  parameters, units, every check, orientations, hashes, versions
    sim/object_adapted.urdf      the object with the part on a fixed joint; sim/meshes/ holds its OBJs
    sim/adaptation_attach_frame_m.stl  the assembled part in the attachment frame, metres (simulation)

`finish`, when given, runs on the complete temporary folder before it is moved into place: the
CLI passes the sim-print verification (`fab.verify`), so a verification that cannot run leaves
nothing behind either.
"""

from __future__ import annotations

import hashlib
import os
import platform
import shutil
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

import trimesh

from learn.common.atomic_files import write_bytes_atomic, write_json_atomic
from learn.common.machine_seal import seal
from learn.design.design_file import Design, load_design
from learn.design.params import params_to_json
from learn.design.spaces import get_design_space
from learn.objects.catalogue import ObjectSpec
from learn.sim.adapted_urdf import PLA_DENSITY_KG_M3

from . import assembly, orient, pictures, printability, solids, template, urdf
from .cad import Part, build_part
from .errors import CadError, ExportError, FabError, PrintabilityError
from .options import FabOptions
from .printability import Check, PrintReport
from .stl_file import stl_problem
from .units import mm_to_m, site_to_mm

REPORT_FORMAT = "robot-adaptations/fab-report@1"
REPORT_FILE = "report.json"
SIM_DIR = "sim"
URDF_FILE = f"{SIM_DIR}/object_adapted.urdf"
SIM_MESH_FILE = f"{SIM_DIR}/adaptation_attach_frame_m.stl"
PART_PICTURE_FILE = "part.png"
VERSIONED_PACKAGES = ("numpy", "trimesh", "manifold3d", "coacd", "yourdfpy", "robot-adaptations")


@dataclass(frozen=True)
class CheckedPiece:
    name: str
    stl: bytes  # the binary STL that is written (mm, print frame)
    mesh_mm: trimesh.Trimesh  # the same STL read back, as it was checked
    orientation: orient.Orientation
    report: PrintReport


@dataclass(frozen=True)
class CheckedPart:
    """A built part with every piece oriented and checked, and the checks of the whole assembly."""

    part: Part
    pieces: tuple[CheckedPiece, ...]
    assembly_checks: tuple[Check, ...]

    @property
    def passed(self) -> bool:
        return all(p.report.passed for p in self.pieces) and all(c.passed for c in self.assembly_checks)

    def failures(self) -> list[tuple[str, Check]]:
        found = [("assembly", c) for c in self.assembly_checks if not c.passed]
        return found + [(p.name, c) for p in self.pieces for c in p.report.failures()]


@dataclass(frozen=True)
class SimFiles:
    """The simulation side of an export: the adapted URDF (with its meshes) and the part in metres."""

    urdf_path: Path
    mesh_m: trimesh.Trimesh
    collision: str
    collision_parts: int
    solid_fraction: float


@dataclass
class ExportResult:
    out_dir: Path
    report: dict
    timings_s: dict = field(default_factory=dict)


def build_and_check(design: Design, options: FabOptions) -> tuple[CheckedPart, dict]:
    """CAD stage and validation, in memory; returns the checked part and the timings (s)."""
    options.validate()
    timings = {}
    t0 = time.perf_counter()
    site = site_to_mm(design.spec.site)
    part = build_part(design.params, site, options.clearance_mm, options.min_wall_mm, options.mount)
    timings["cad_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    checked = check_part(part, options)
    timings["validation_s"] = time.perf_counter() - t0
    return checked, timings


def check_part(part: Part, options: FabOptions) -> CheckedPart:
    pieces = []
    for piece in part.pieces:
        mesh = solids.to_trimesh(piece.solid)
        orientation = orient.choose_orientation(
            mesh, printability.MAX_OVERHANG_DEG, bed_normal=piece.bed_normal
        )
        # Check the STL exactly as it will be written: float32 vertices, coincident ones merged.
        stl = trimesh.exchange.stl.export_stl(orient.apply_orientation(mesh, orientation))
        printed = load_stl_bytes(stl)
        report = printability.check_piece(piece.name, printed, options)
        pieces.append(CheckedPiece(piece.name, stl, printed, orientation, report))
    assembly = []
    if part.site_kind == "face":
        info = part.mount_info
        assembly.append(
            Check(
                "fits_site",
                [round(v, 2) for v in info["flange_mm"][:2]],
                info["site_face_size_mm"],
                "mm flange vs face",
                "<=",
                bool(info["fits_site"]),
                where="" if info["fits_site"] else "the flange overhangs the face the part is fixed to",
            )
        )
    return CheckedPart(part=part, pieces=tuple(pieces), assembly_checks=tuple(assembly))


def export_run(
    run_dir: Path,
    out_root: Path,
    options: FabOptions | None = None,
    use_coacd: bool = False,
    finish: Callable[[Path, dict], None] | None = None,
) -> ExportResult:
    """Export `run_dir`'s design into `out_root/<run name>/`; raises FabError, writing nothing, on failure.

    `finish(folder, report)` may add files and report sections to the complete folder before it
    is moved into place; the report is written after it returns.
    """
    options = FabOptions() if options is None else options
    run_dir, out_root = Path(run_dir), Path(out_root)
    design = load_design(run_dir)
    estimator = _print_estimator(run_dir)
    if not get_design_space(design.design_space).has_body:
        raise CadError(f"{run_dir} was trained without an adaptation (design space {design.design_space!r}): "
                       "nothing to print")
    if out_root.exists() and not out_root.is_dir():
        raise ExportError(f"--out {out_root} is a file; give a folder to write <run name>/ into")
    t_start = time.perf_counter()
    checked, timings = build_and_check(design, options)
    if not checked.passed:
        lines = [
            f"{where}: {c.name} = {c.value} (limit {c.comparison} {c.limit} {c.unit}) {c.where}".rstrip()
            for where, c in checked.failures()
        ]
        raise PrintabilityError("the part cannot be printed:\n  " + "\n  ".join(lines), report=checked)
    name = run_dir.resolve().name
    final = out_root / name
    created_root = not out_root.exists()
    try:
        out_root.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{name}.tmp-", dir=out_root))
    except OSError as exc:
        raise ExportError(f"cannot write into {out_root}: {exc}") from None
    os.chmod(tmp, 0o777 & ~_umask())  # mkdtemp makes it private; the export is an ordinary folder
    try:
        t0 = time.perf_counter()
        sim = write_simulation(tmp, design.spec, checked.part, options, use_coacd)
        timings["decomposition_s"] = time.perf_counter() - t0
        pictures.render_pieces(
            [(p.name, p.mesh_mm) for p in checked.pieces], tmp / PART_PICTURE_FILE, title=f"{name}: print orientation"
        )
        mount = _mount_section(tmp, name, design, checked, options)
        report = _report(tmp, name, run_dir, design, checked, sim, options)
        report["print_estimator"] = estimator  # the design step's: the page's estimate before a slice
        report["mount"] = mount
        timings["total_s"] = time.perf_counter() - t_start
        report["timings_s"] = {k: round(v, 4) for k, v in timings.items()}
        if finish is not None:
            finish(tmp, report)
        assembly.write_assembly(tmp, report)  # last: the page shows the verdict and slicer figures finish added
        report["files_sha256"] = file_hashes(tmp)
        write_json_atomic(tmp / REPORT_FILE, report)
        replace_dir(tmp, final)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        if created_root and not any(out_root.iterdir()):
            out_root.rmdir()  # a failed export leaves no trace, not even the --out folder it made
        raise
    return ExportResult(out_dir=final, report=report, timings_s=timings)


def _print_estimator(run_dir: Path) -> int:
    """The print-cost estimator the run priced its designs with (`learn.runs.records.print_estimator`),
    or ExportError when its config cannot be read."""
    from learn.runs.folder import RunError  # the run-folder stack: only for an export, not for `import fab`
    from learn.runs.records import print_estimator

    try:
        return print_estimator(run_dir)
    except RunError as exc:
        raise ExportError(f"the run's config: {exc}") from None


def _mount_section(folder: Path, name: str, design: Design, checked: CheckedPart, options: FabOptions) -> dict:
    """report.json's `mount`: a face mount writes its drilling template (`fab.template`) into
    `folder` and records it; a split sleeve records its assembly steps instead."""
    mount = dict(checked.part.mount_info)
    if checked.part.site_kind == "face":
        page = {"mount": mount, "attach_frame": {"rpy_rad": list(design.spec.attach_rpy_rad)}, "run": name}
        try:
            mount["template"] = template.write_template(
                folder, page, options.mount.screw_hole_mm, options.mount.flange_corner_radius_mm
            )
        except template.TemplateError as exc:  # a flange larger than A4: the part is still printable
            mount["template"] = {"skipped": str(exc)}
    else:
        mount["assembly_steps"] = template.rod_assembly_steps(mount)
    return mount


def recorded_run_dir(run_dir: Path, folder: Path) -> str:
    """`run_dir` as report.json records it: relative to the export folder, so that an export and its
    run that move together (a clone, a copied project) still find each other; an absolute path would
    name the machine the export was made on. The staging folder is the final folder's sibling, so a
    path recorded from it holds after the move into place."""
    return Path(os.path.relpath(Path(run_dir).resolve(), Path(folder).resolve())).as_posix()


def write_simulation(
    folder: Path, spec: ObjectSpec, part: Part, options: FabOptions, use_coacd: bool
) -> SimFiles:
    """`folder/sim/`: the adapted URDF with the part's collision pieces, mass and inertia, its meshes,
    and the part in metres. Verification writes perturbed parts the same way into scratch folders."""
    mesh_m = sim_mesh(part)
    parts = urdf.coacd_parts(mesh_m) if use_coacd else part.collision_parts_m
    (folder / SIM_DIR).mkdir(parents=True, exist_ok=True)
    write_bytes_atomic(folder / SIM_MESH_FILE, trimesh.exchange.stl.export_stl(mesh_m))
    fraction = options.printed_mass.solid_fraction(mesh_m)
    urdf_path = urdf.write_part_urdf(spec, mesh_m, parts, folder / URDF_FILE, folder / SIM_DIR / "meshes", fraction)
    return SimFiles(urdf_path, mesh_m, "coacd" if use_coacd else "exact convex pieces", len(parts), fraction)


def sim_mesh(part: Part) -> trimesh.Trimesh:
    """The assembled part in the attachment frame, metres."""
    mesh = solids.to_trimesh(part.solid)
    return trimesh.Trimesh(vertices=mm_to_m(mesh.vertices), faces=mesh.faces, process=False)


def _report(
    folder: Path, name: str, run_dir: Path, design: Design, checked: CheckedPart, sim: SimFiles, options: FabOptions
) -> dict:
    """Write the printable STLs and return the report (the schema of report.json)."""
    pieces = []
    for piece in checked.pieces:
        filename = f"{name}_{piece.name}.stl"
        write_bytes_atomic(folder / filename, piece.stl)
        pieces.append(
            {
                "name": piece.name,
                "file": filename,
                "units": "mm",
                "frame": "print (bed z = 0, centred)",
                "orientation": piece.orientation.to_json(),
                **piece.report.to_json(),
            }
        )
    return {
        "format": REPORT_FORMAT,
        "run": name,
        "run_dir": recorded_run_dir(run_dir, folder),
        "run_dir_seal": seal(recorded_run_dir(run_dir, folder).encode()),
        "task": design.task,
        "hand": design.hand,
        "design_space": design.design_space,
        "action": list(design.action),
        "params": params_to_json(design.params),
        "params_units": "m",
        "attach_link": design.spec.attach_link,
        "attach_frame": {
            "xyz_m": list(design.spec.attach_xyz_m),
            "rpy_rad": list(design.spec.attach_rpy_rad),
        },
        "options": {
            "printer": options.printer.name,
            "build_volume_mm": list(options.printer.build_volume_mm),
            "clearance_mm": options.clearance_mm,
            "nozzle_mm": options.nozzle_mm,
            "min_wall_mm": options.min_wall_mm,
            "min_feature_mm": options.min_feature_mm,
            "layer_height_mm": options.layer_height_mm,
            "infill_fraction": options.infill_fraction,
        },
        "mount": checked.part.mount_info,
        "passed": checked.passed,
        "needs_support": any(p.report.needs_support for p in checked.pieces),
        "assembly_checks": [c.to_json() for c in checked.assembly_checks],
        "pieces": pieces,
        "picture": PART_PICTURE_FILE,
        "simulation": {
            "mesh": SIM_MESH_FILE,
            "units": "m",
            "frame": "attachment frame of " + design.spec.attach_link,
            "urdf": URDF_FILE,
            "collision": sim.collision,
            "collision_parts": sim.collision_parts,
            "solid_fraction": round(sim.solid_fraction, 4),
            "mass_kg": round(float(sim.mesh_m.volume) * PLA_DENSITY_KG_M3 * sim.solid_fraction, 6),
        },
        "files_sha256": file_hashes(folder),
        "versions": _versions(),
    }


def record_hashes(folder: Path, report: dict, names) -> None:
    """Put the sha256 of the files `names` (in `folder`) into `report`'s files_sha256, when it keeps one."""
    if isinstance(report.get("files_sha256"), dict):
        for name in names:
            report["files_sha256"][name] = sha256_of(Path(folder) / name)


def file_hashes(folder: Path) -> dict:
    """sha256 of every file in the folder but the report itself, by relative path."""
    return {
        str(path.relative_to(folder)): sha256_of(path)
        for path in sorted(folder.rglob("*"))
        if path.is_file() and path.name != REPORT_FILE
    }


def export_report_path(folder: Path, error: type[Exception]) -> Path:
    """`folder`'s report.json, or `error` saying what `folder` is instead: missing, or the parent of
    export folders (`fab export --out DIR` writes DIR/<run name>/), which it then names."""
    folder = Path(folder)
    if not folder.is_dir():
        raise error(f"export folder {folder} does not exist")
    path = folder / REPORT_FILE
    if path.is_file():
        return path
    inside = sorted(p.name for p in folder.iterdir() if (p / REPORT_FILE).is_file())
    if inside:
        raise error(f"{folder} holds export folders, not a part: give one of them, e.g. {folder / inside[0]}"
                    + (f" ({len(inside)} in all)" if len(inside) > 1 else ""))
    raise error(f"{folder} has no {REPORT_FILE}: it is not an export folder (run `fab export` first)")


def load_stl_bytes(data: bytes) -> trimesh.Trimesh:
    """An STL (triangle soup) as an indexed mesh: only exactly coincident vertices are merged."""
    import io

    kwargs = trimesh.exchange.stl.load_stl(io.BytesIO(data))
    mesh = trimesh.Trimesh(vertices=kwargs["vertices"], faces=kwargs["faces"], process=False)
    mesh.merge_vertices(merge_tex=True, merge_norm=True)
    return mesh


def read_stl(path: Path, error: type[Exception]) -> trimesh.Trimesh:
    """The mesh of an STL file (`load_stl_bytes`), or `error` saying why the file is not one."""
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise error(f"cannot read {path}: {exc.strerror or exc}") from None
    try:
        return load_stl_bytes(data)
    except Exception as exc:  # trimesh raises assorted errors on corrupt files ('vertices' for any of them)
        raise error(f"{path} is not a readable STL: {stl_problem(data) or exc}") from None


def replace_dir(tmp: Path, final: Path) -> None:
    """Rename `tmp` onto `final`; an existing `final` is moved aside first and removed after."""
    old = None
    if final.exists():
        old = final.with_name(f".{final.name}.old-{os.getpid()}")
        os.replace(final, old)
    try:
        os.replace(tmp, final)
    except OSError as exc:
        if old is not None:
            os.replace(old, final)
        raise ExportError(f"cannot move the export into {final}: {exc}") from None
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def sha256_of(path: Path) -> str:
    """The hex sha256 of a file's bytes, as report.json records it."""
    return _sha256(Path(path).read_bytes())


def _versions() -> dict:
    versions = {"python": platform.python_version()}
    for package in VERSIONED_PACKAGES:
        try:
            versions[package] = metadata.version(package)
        except metadata.PackageNotFoundError:
            versions[package] = None
    return versions


__all__ = ["export_run", "replace_dir", "build_and_check", "check_part", "write_simulation", "sim_mesh",
           "ExportResult", "FabError", "load_stl_bytes", "read_stl"]
