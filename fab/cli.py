"""The `fab` command line: export, check, slice. The only place that prints or chooses exit codes.

Exit codes: 0 success, 1 a check failed or the input is unusable (the message names the problem,
as `Error: ...` on stderr, the form click and `learn` use), 2 a usage error (click).

The options need no CAD, mesh or simulator library (each command imports what it runs), so `fab --help`
and every command's `--help` start without trimesh, manifold3d, scipy, pybullet or torch.
"""

from __future__ import annotations

import json
import logging
import sys
from pathlib import Path
from typing import NoReturn

import click

from learn.common.package_version import package_version
from learn.design.params import DesignError
from learn.objects.folders import ObjectError

from .errors import FabError, MeshFileError, PrintabilityError
from .printer_profiles import builtin_names
from .verdicts import TRAJECTORY_FRACTION, VerifyOptions


def _verification_options(command):
    """`fab verify`'s episodes, parity threshold, open-loop fraction and workers, which `fab printouts`
    verifies its candidates with too; the defaults are `VerifyOptions`'."""
    defaults = VerifyOptions()
    for option in reversed((
        click.option("--episodes", type=click.IntRange(min=1), default=defaults.episodes, show_default=True,
                     help="Verification episodes."),
        click.option("--threshold", type=click.FloatRange(0.0, 1.0, min_open=True), default=defaults.threshold,
                     show_default=True, help="Least parity ratio (exported / ideal success) that passes."),
        click.option("--trajectory-fraction", type=click.FloatRange(0.0, 1.0, min_open=True),
                     default=TRAJECTORY_FRACTION, show_default=True,
                     help="Least open-loop success of a Panda part's timed trajectories, as a fraction of its "
                          "closed-loop success (no effect for the Barrett hand)."),
        click.option("--workers", type=click.IntRange(min=0), default=defaults.workers, show_default=True,
                     help="Verification worker processes (0: this process)."),
    )):
        command = option(command)
    return command


def _printer_names() -> list[str]:
    """`fab.options.PRINTERS`' names (one printer per built-in profile), without its imports."""
    return builtin_names()


def _fail(message: str) -> NoReturn:
    """Stop with `Error: message` on stderr and exit code 1: click's form, as `learn` prints its errors."""
    raise click.ClickException(message) from None


def _value(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, (list, tuple)):
        return " x ".join(_value(x) for x in v)
    if isinstance(v, float):
        return f"{v:.3g}" if abs(v) < 1000 else f"{v:.0f}"
    return str(v)


def _check_rows(checks) -> list[str]:
    rows = []
    for c in checks:
        c = c if isinstance(c, dict) else c.to_json()
        status = "ok" if c["passed"] else ("WARN" if c["severity"] == "warning" else "FAIL")
        limit = f"{c['comparison']} {_value(c['limit'])}"
        line = f"  {c['name']:<15} {_value(c['value']):>22}  {limit:<22} {status:<5} {c['unit']}"
        if c["where"] and not c["passed"]:
            line += f"\n  {'':<15} {c['where']}"
        rows.append(line)
    return rows


def _options(printer: str, clearance_mm: float, nozzle_mm: float):
    """The checked `fab.options.FabOptions` of the command's options."""
    from .options import FabOptions, get_printer

    options = FabOptions(printer=get_printer(printer), clearance_mm=clearance_mm, nozzle_mm=nozzle_mm)
    options.validate()
    return options


@click.group()
@click.version_option(package_version(), prog_name="fab", message="%(prog)s %(version)s")
@click.option("-v", "--verbose", is_flag=True, help="Log progress.")
def main(verbose: bool) -> None:
    """Fabrication: export learned adaptations as printable parts, check STLs, slice them."""
    logging.basicConfig(
        level=logging.INFO if verbose else logging.WARNING, format="%(levelname)s %(name)s: %(message)s"
    )


@main.command()
@click.option(
    "--run", "run_dir", required=True, type=click.Path(path_type=Path), help="Run folder with design.json."
)
@click.option(
    "--out", "out_root", required=True, type=click.Path(path_type=Path), help="Where <run name>/ is written."
)
@click.option("--printer", type=click.Choice(_printer_names()), default="ender3", show_default=True,
              help="Its build volume bounds the part; `fab slice --help` lists the Ender models of each.")
@click.option(
    "--clearance-mm",
    type=float,
    default=0.3,
    show_default=True,
    help="Fit clearance per side: 0.1 press fit .. 0.5 loose.",
)
@click.option("--nozzle-mm", type=float, default=0.4, show_default=True)
@click.option(
    "--coacd", "use_coacd", is_flag=True, help="Collision from CoACD instead of the exact convex pieces."
)
@click.option("--no-verify", is_flag=True, help="Skip the sim-print verification (parity, trajectory, GIF).")
@click.option("--episodes", type=click.IntRange(min=1), default=20, show_default=True, help="Verification episodes.")
@click.option("--threshold", type=click.FloatRange(0.0, 1.0, min_open=True), default=0.9, show_default=True,
              help="Least parity ratio that passes.")
@click.option("--trajectory-fraction", type=click.FloatRange(0.0, 1.0, min_open=True), default=TRAJECTORY_FRACTION,
              show_default=True, help="Least open-loop success of the Panda's timed trajectories, as a fraction of "
                                      "the exported part's closed-loop success (no effect for the Barrett hand).")
@click.option("--force", is_flag=True,
              help="Verify even when the run's eval.json says its policy solves no episode (success 0.00).")
@click.option("--slice", "then_slice", is_flag=True,
              help="Then slice it for --printer as `fab slice` does (G-code, part.3mf, the slice section); "
                   "a part that cannot be sliced is not written either.")
def export(
    run_dir: Path,
    out_root: Path,
    printer: str,
    clearance_mm: float,
    nozzle_mm: float,
    use_coacd: bool,
    no_verify: bool,
    episodes: int,
    threshold: float,
    trajectory_fraction: float,
    force: bool,
    then_slice: bool,
) -> None:
    """Build, check and write the printable part of a run's design, then verify it in simulation
    (and slice it, --slice)."""
    from .export import export_run

    if not no_verify and not force and _evaluated_success(run_dir) == 0.0:
        _fail(f"{run_dir / 'eval.json'} says success 0.00: the policy solves no evaluation episode, so verifying "
              "its part (minutes) can only find parity undefined. Export without verifying (--no-verify), train "
              "longer, or verify anyway (--force)\nnothing was written")
    verified = {}

    def finish(folder: Path, report: dict) -> None:
        """Verify, then slice, in the staging folder: a failure of either leaves no export behind."""
        from .handoff import verify_export
        from .slice import slice_folder
        from .verify import VerifyOptions

        if not no_verify:
            checks = VerifyOptions(episodes=episodes, threshold=threshold, trajectory_fraction=trajectory_fraction)
            verified["result"] = verify_export(folder, run_dir, checks, report=report, progress=True)
        if then_slice:
            verified["sliced"] = slice_folder(folder, report, profile)

    try:
        options = _options(printer, clearance_mm, nozzle_mm)
        profile = _slice_profile(printer, None) if then_slice else None
        result = export_run(run_dir, out_root, options, use_coacd=use_coacd,
                            finish=finish if then_slice or not no_verify else None)
    except PrintabilityError as exc:
        if exc.report is not None:
            for piece in exc.report.pieces:
                click.echo(f"piece {piece.name} ({_value(list(piece.report.size_mm))} mm):", err=True)
                click.echo("\n".join(_check_rows(piece.report.checks)), err=True)
            if exc.report.assembly_checks:
                click.echo("assembly:\n" + "\n".join(_check_rows(exc.report.assembly_checks)), err=True)
        _fail(f"{exc}\nnothing was written")
    except (FabError, DesignError, ObjectError) as exc:
        _fail(f"{exc}\nnothing was written")
    report = result.report
    click.echo(
        f"{report['run']}: {report['design_space']} on {report['task']} ({report['mount']['kind']}), "
        f"printer {report['options']['printer']}, clearance {report['options']['clearance_mm']} mm"
    )
    for piece in report["pieces"]:
        click.echo(
            f"piece {piece['name']}: {_value(piece['size_mm'])} mm, {piece['orientation']['reason']}"
            f"{', needs support' if piece['needs_support'] else ''}"
        )
        click.echo("\n".join(_check_rows(piece["checks"])))
    if report["assembly_checks"]:
        click.echo("assembly:\n" + "\n".join(_check_rows(report["assembly_checks"])))
    sim = report["simulation"]
    click.echo(
        f"mass {sim['mass_kg'] * 1000:.1f} g at {sim['solid_fraction']:.0%} solid; "
        f"{sim['collision_parts']} collision parts ({sim['collision']})"
    )
    t = report["timings_s"]
    click.echo(
        f"time: cad {t['cad_s']:.2f} s, checks {t['validation_s']:.2f} s, "
        f"decomposition {t['decomposition_s']:.2f} s, total {t['total_s']:.2f} s"
    )
    click.echo(f"files in {result.out_dir.resolve()}/:")
    for name in report["files_sha256"]:
        if not name.startswith("sim/meshes/"):
            click.echo(f"  {name}")
    if "sliced" in verified:
        _print_sliced(verified["sliced"], result.out_dir)
    if "result" in verified:
        _print_parity(verified["result"])


@main.command()
@click.argument("folder", type=click.Path(path_type=Path))
@click.option("--run", "run_dir", type=click.Path(path_type=Path), default=None,
              help="The trained run [default: the run folder recorded in report.json (relative to FOLDER), "
                   "else the folder's own copy of it, as `fab printouts` writes].")
@_verification_options
@click.option("--overwrite", is_flag=True,
              help="Replace FOLDER's verification even when it is from more episodes than --episodes.")
@click.option("--out", "out_dir", type=click.Path(path_type=Path, file_okay=False), default=None,
              help="Write a copy of FOLDER with this verification into this new folder; FOLDER stays as it is.")
def verify(folder: Path, run_dir: Path | None, episodes: int, threshold: float, trajectory_fraction: float,
           workers: int, overwrite: bool, out_dir: Path | None) -> None:
    """Re-simulate an export folder's part (ideal, exported, print and mount errors, open loop).

    A verification from fewer episodes than the one FOLDER holds (a quick check of a committed printout)
    is shown and not written: --overwrite replaces it, --out DIR writes it into a copy of FOLDER."""
    from .handoff import committed_episodes, copy_export, remove_copy, verify_export
    from .verify import VerifyOptions, read_report

    if overwrite and out_dir is not None:
        raise click.UsageError("--overwrite replaces FOLDER's verification, --out writes it elsewhere: pick one")
    options = VerifyOptions(episodes=episodes, threshold=threshold, trajectory_fraction=trajectory_fraction,
                            workers=workers)
    target, keep, copied = folder, False, False
    try:
        report = read_report(folder)
        if out_dir is not None:
            target, run_dir = copy_export(folder, out_dir, run_dir)
            copied = True
        else:
            committed = committed_episodes(report)
            keep = not overwrite and committed is not None and committed > episodes
            if keep:
                click.echo(f"note: {folder / 'report.json'} holds a verification from {committed} episodes per "
                           f"condition; this one, from {episodes}, is shown and not written (--overwrite replaces "
                           "it, --out DIR writes a copy of the folder with it)")
        result = verify_export(target, run_dir, options, write=not keep, progress=True)
    except (FabError, DesignError, ObjectError) as exc:
        if copied:  # the copy without its verification would pass for one
            remove_copy(out_dir)
        _fail(f"{exc}\nnothing was written")
    if out_dir is not None:
        click.echo(f"verified a copy of {folder} in {out_dir}/; {folder} is unchanged")
    _print_parity(result)
    if keep:
        click.echo(f"kept {folder / 'report.json'} and its pictures (from {committed} episodes per condition)")


@main.command("robot-files")
@click.argument("folder", type=click.Path(path_type=Path))
@click.option("--run", "run_dir", type=click.Path(path_type=Path), default=None,
              help="The trained run [default: as `fab verify` finds it].")
def robot_files(folder: Path, run_dir: Path | None) -> None:
    """Write a verified Panda export's robot files again (ROS 2 trajectory, franky script, report's robot
    section) from its exported trajectory's seed, without verifying again."""
    from .robot_refresh import refresh_robot_files

    try:
        files = refresh_robot_files(folder, run_dir)
    except (FabError, DesignError, ObjectError) as exc:
        _fail(str(exc) if "nothing was written" in str(exc) else f"{exc}; nothing was written")
    for name in files.texts:
        click.echo(f"wrote {folder / name}")
    xyz = ", ".join(f"{v:.4f}" for v in files.robot["object_pose_in_robot_base"]["xyz_m"])
    click.echo(f"object base in the robot base frame: [{xyz}] m; dry run: python {folder / 'run_on_franka.py'} "
               "--dry-run")


def _evaluated_success(run_dir: Path) -> float | None:
    """The success rate `learn eval` wrote into the run's eval.json, or None (no evaluation, or none
    readable: the export's own checks then speak for the run)."""
    from learn.common.json_files import read_json

    path = Path(run_dir) / "eval.json"
    if not path.is_file():
        return None
    try:
        success = read_json(path, ValueError).get("success_rate")
    except (ValueError, AttributeError):
        return None
    return float(success) if isinstance(success, (int, float)) and not isinstance(success, bool) else None


def _print_parity(result) -> None:
    """The parity table; exit 1 when parity fails or is undefined (the files stay, with the verdict)."""
    parity = result.parity
    click.echo(f"sim-print parity, {parity.options.episodes} episodes per condition (seeds disjoint from training):")
    click.echo(f"  {'condition':<24}{'closed loop':>12}{'open loop':>11}{'return':>9}")
    for r in parity.results:
        if r.condition.loop != "closed":
            continue
        names = [o for o in parity.results if o.condition.loop == "open" and o.condition.name == r.condition.name]
        open_text = f"{names[0].success_rate:.2f}" if names else "-"
        click.echo(f"  {r.condition.name:<24}{r.success_rate:>12.2f}{open_text:>11}{r.mean_return:>9.1f}")
    ratio = "undefined" if parity.ratio is None else f"{parity.ratio:.2f}"
    click.echo(f"parity ratio {ratio} (threshold {parity.options.threshold}), robust success "
               f"{parity.robust_success:.2f}, verdict {parity.verdict}, {parity.wall_s:.0f} s")
    if parity.fragile:
        click.echo(f"fragile: below {parity.options.robust_fraction:g} x ideal under {', '.join(parity.fragile)}")
    if result.trajectory is not None:
        t = result.trajectory
        click.echo(f"trajectory: {t['file']} (+ {t['ros2_file']}, {t['script']}), {t['duration_s']:.2f} s at "
                   f"{t['rate_hz']:.0f} Hz, time scale {t['time_scale']:g}, limits {'ok' if t['passed'] else 'FAIL'}, "
                   f"open-loop replay {'succeeds' if t['open_loop_replay_success'] else 'FAILS'}")
    click.echo(result.open_loop.reason)
    section = result.report.get("strength") or {}
    if section.get("load"):
        load = section["load"]
        click.echo(f"strength under the design finger load {load['magnitude_n']:.1f} N (95th percentile; safety factor "
                   f">= {section['safety_factor']:g}):")
        click.echo("\n".join(_check_rows(section["checks"])))
    if parity.verdict == "undefined":
        _fail("parity is undefined: the trained policy solves no verification episode with its own ideal design "
              "(train longer, or export with --no-verify)")
    if parity.verdict == "fail":
        worst = parity.result("exported")
        _fail(f"sim-print parity fails: exported success {worst.success_rate:.2f} vs ideal {parity.ideal:.2f} "
              f"(ratio {ratio} < {parity.options.threshold}); failing condition: exported")
    if result.open_loop.passed is False:
        _fail(f"the robot's open-loop replay fails: {result.open_loop.reason}")


@main.command()
@click.argument("stl", type=click.Path(path_type=Path))
@click.option("--printer", type=click.Choice(_printer_names()), default="ender3", show_default=True)
@click.option("--nozzle-mm", type=float, default=0.4, show_default=True)
@click.option("--json", "as_json", is_flag=True,
              help="Print the report as JSON (file, triangles, size_mm, orientation, checks, passed); errors stay "
                   "'Error: ...' on stderr.")
def check(stl: Path, printer: str, nozzle_mm: float, as_json: bool) -> None:
    """Check any STL (mm) for printability in its best orientation; writes nothing."""
    from . import orient, printability
    from .export import read_stl
    from .stl_file import looks_like_metres

    try:
        options = _options(printer, 0.3, nozzle_mm)
        if not stl.is_file():
            raise MeshFileError(f"{stl} does not exist")
        mesh = read_stl(stl, MeshFileError)
        if len(mesh.faces) == 0:
            raise MeshFileError(f"{stl} has no triangles")
        if looks_like_metres(mesh.extents):
            raise MeshFileError(f"{stl} looks like metres ({_value(list(mesh.extents))} units across, printed as "
                                "mm): export in millimetres, or scale by 1000")
        valid = all(c.passed for c in printability.check_validity(mesh))
        orientation = orient.choose_orientation(mesh, printability.MAX_OVERHANG_DEG) if valid else None
        printed = orient.apply_orientation(mesh, orientation) if valid else mesh
        report = printability.check_piece(stl.name, printed, options)
    except (FabError, DesignError) as exc:
        _fail(str(exc))
    if as_json:
        click.echo(json.dumps({"file": str(stl), "triangles": len(mesh.faces),
                               "orientation": orientation.to_json() if orientation else None,
                               **report.to_json()}, indent=2))
        if not report.passed:
            sys.exit(1)  # the JSON says which checks failed
        return
    where = (
        f"down = {_value(list(orientation.down))} ({orientation.reason})"
        if orientation
        else "as given (invalid mesh)"
    )
    click.echo(f"{stl}: {len(mesh.faces)} triangles, {_value(list(report.size_mm))} mm, orientation {where}")
    click.echo("\n".join(_check_rows(report.checks)))
    if not report.passed:
        names = ", ".join(c.name for c in report.failures())
        _fail(f"{stl.name} is not printable: {names}")
    click.echo("printable" + (" with support" if report.needs_support else ""))


def _printer_epilog() -> str:
    """One line per built-in profile: the Ender models it is for and their build volume (its printer_notes)."""
    from .printer_profiles import builtin_names, builtin_profile

    lines = []
    for name in builtin_names():
        models, _, rest = builtin_profile(name).description.partition(": ")
        lines.append(f"  {name:<11} {models.removeprefix('Creality ')}: {rest.split(';')[0]}")
    return "\b\nPrinters (--printer, fab/profiles/<name>.ini; PLA, 0.4 mm nozzle, 0.2 mm layers):\n" + "\n".join(lines)


def _slice_profile(printer: str | None, profile_file: Path | None):
    """The profile `--printer` or `--profile` names (not both), checked before anything is written."""
    from .printer_profiles import load_profile
    from .slice import find_slicer

    if printer is not None and profile_file is not None:
        raise click.UsageError("--printer names a built-in profile, --profile your own file: give one")
    profile = load_profile(printer or "ender3", profile_file)
    find_slicer()
    return profile


def _print_sliced(sliced, folder: Path) -> None:
    for note in sliced.notes:
        click.echo(note)
    for job in sliced.jobs:
        support = ", support" if job.support else ""
        click.echo(f"{', '.join(job.pieces)}: {job.gcode}  {job.print_time}  {job.filament_g:.1f} g "
                   f"({job.part_g:.1f} g part)  {job.filament_mm / 1000:.2f} m filament{support}")
    section = sliced.section
    total_s = section["print_time_s"]
    click.echo(f"project: {', '.join(job.project for job in sliced.jobs)} (PrusaSlicer opens and slices it)")
    mass = section["mass"]
    click.echo(f"total: {total_s // 3600}h {total_s % 3600 // 60}m, {section['filament_g']:.1f} g "
               f"{section['settings'].get('filament_type', '')}; part {mass['sliced_part_g']:.1f} g vs the "
               f"simulation's {mass['model_g']:.1f} g; report: {folder / 'report.json'}")
    for warning in sliced.warnings:
        click.echo(f"warning: {warning}", err=True)


@main.command()
@click.argument("folder", type=click.Path(path_type=Path))
def template(folder: Path) -> None:
    """(Re)write a face-mount export's 1:1 drilling template (template.pdf, template.png, A4) and its
    report.json section `mount.template`. Print it at 100 %; a rod (split-sleeve) mount has none."""
    from learn.common.atomic_files import write_json_atomic

    from .assembly import PDF_FILE, PNG_FILE, write_assembly
    from .export import REPORT_FILE, record_hashes
    from .options import MountDims
    from .template import write_template

    try:
        report = _export_report(folder)
        dims = MountDims()  # the export's defaults: report.json does not record the mount's dimensions
        section = write_template(folder, report, dims.screw_hole_mm, dims.flange_corner_radius_mm)
    except FabError as exc:
        _fail(f"{exc}; nothing was written")
    report["mount"]["template"] = section
    write_assembly(folder, report)  # its mounting steps name the template now
    record_hashes(folder, report, (section["pdf"], section["png"], PDF_FILE, PNG_FILE))
    write_json_atomic(folder / REPORT_FILE, report)
    click.echo(f"wrote {folder / section['pdf']} and {section['png']} (A4; print at 100 %): {section['up']}")


@main.command()
@click.argument("folder", type=click.Path(path_type=Path))
def assembly(folder: Path) -> None:
    """(Re)draw an export's assembly page (assembly.pdf, assembly.png, A4): the part and its print
    settings, time and grams, the mounting steps, the robot's placement and files, and the verdict,
    from FOLDER's report.json; and name it in report.json's `assembly` section."""
    from learn.common.atomic_files import write_json_atomic

    from .assembly import PDF_FILE, PNG_FILE, write_assembly
    from .export import REPORT_FILE, record_hashes

    try:
        report = _export_report(folder)
        try:
            write_assembly(folder, report)
        except (KeyError, TypeError, AttributeError, ValueError) as exc:  # a report.json of the wrong shape
            raise FabError(f"{folder / REPORT_FILE} is not an export report fab can draw a page from "
                           f"({type(exc).__name__}: {exc})") from None
    except FabError as exc:
        _fail(f"{exc}; nothing was written")
    record_hashes(folder, report, (PDF_FILE, PNG_FILE))
    write_json_atomic(folder / REPORT_FILE, report)
    click.echo(f"wrote {folder / PDF_FILE} and {PNG_FILE} (A4)")


def _export_report(folder: Path) -> dict:
    """FOLDER's report.json as a dict, or FabError naming what FOLDER or the file is instead."""
    from learn.common.json_files import read_json

    from .export import export_report_path

    path = export_report_path(folder, FabError)
    report = read_json(path, FabError, "a readable report (JSON)")
    if not isinstance(report, dict):
        raise FabError(f"{path} is not an export report: it holds a JSON {type(report).__name__}, not an object")
    return report


@main.command(name="slice", epilog=_printer_epilog())
@click.argument("folder", type=click.Path(path_type=Path))
@click.option("--printer", type=click.Choice(_printer_names()), default=None,
              help="A built-in profile (listed below) [default: ender3].")
@click.option("--profile", "profile_file", type=click.Path(path_type=Path), default=None,
              help="Your own PrusaSlicer printer config (.ini, File > Export > Export Config) instead of --printer.")
def slice_cmd(folder: Path, printer: str | None, profile_file: Path | None) -> None:
    """Slice an exported folder with PrusaSlicer: G-code, a 3MF project (part.3mf) and report.json's slice
    section. Every piece goes on one plate when they fit the bed together; the G-code's header must
    match the profile (printer, bed, nozzle, temperatures, material), else nothing is written."""
    from .slice import slice_export

    try:
        profile = _slice_profile(printer, profile_file)
        sliced = slice_export(folder, profile_file=profile.path if profile_file else None,
                              printer=profile.name)
    except FabError as exc:
        _fail(f"{exc}\nnothing was written")
    _print_sliced(sliced, folder)


@main.command()
@click.argument("results", nargs=-1, required=True, type=click.Path(path_type=Path, file_okay=False))
@click.option("--out", "out", required=True, type=click.Path(path_type=Path, file_okay=False),
              help="Where <task>-<hand>/ and README.md are written, e.g. printouts/.")
@click.option("--min-success", type=click.FloatRange(0.0, 1.0, min_open=True), default=0.8, show_default=True,
              help="Least evaluation success of a run whose part is printed.")
@click.option("--printer", type=click.Choice(_printer_names()), default="ender3", show_default=True)
@_verification_options
@click.option("--min-strength", type=click.FloatRange(min=0.0), default=3.0, show_default=True,
              help="Least safety factor of a part's weakest strength check under the design load (capped at the "
                   "hand's documented limit); a weaker part is not printed.")
@click.option("--allow-weak", is_flag=True,
              help="When neither the first --tries verified parts nor the part carried in --out reaches "
                   "--min-strength, print the strongest of them (with a warning) instead of none.")
@click.option("--tries", type=click.IntRange(min=1), default=3, show_default=True,
              help="Verified parts per environment compared for strength (minutes each); the part carried "
                   "in --out is still tried after them.")
@click.option("--max-print-min", type=click.FloatRange(min=0.0, min_open=True), default=120.0, show_default=True,
              help="A part estimated to print longer ranks after every part within it (README marks it).")
@click.option("--no-slice", is_flag=True, help="Skip PrusaSlicer (README then gives the simulated mass only).")
@click.option("--env", "only", multiple=True, metavar="TASK-HAND",
              help="Remake only this environment's part (repeatable, e.g. --env lever-panda); the others keep "
                   "their folders.")
@click.option("--readme-only", is_flag=True,
              help="Export nothing: write README.md from the parts --out holds (printouts made apart and copied "
                   "together).")
@click.option("--list", "list_only", is_flag=True,
              help="Only list each environment's runs in the order they would be tried (within --max-print-min, "
                   "evaluation success, estimated print time, steps to 80 %); export nothing.")
def printouts(results, out, min_success, printer, episodes, threshold, trajectory_fraction, workers, min_strength,
              allow_weak, tries, max_print_min, no_slice, only, readme_only, list_only):
    """The best proven part of every environment from sweep results: export, verify, slice, README.md."""
    from .printouts import PrintoutOptions, make_printouts, ranking_lines

    options = PrintoutOptions(min_success=min_success, printer=printer, episodes=episodes, threshold=threshold,
                              trajectory_fraction=trajectory_fraction, workers=workers, min_strength=min_strength,
                              allow_weak=allow_weak, tries=tries, max_print_min=max_print_min, slice=not no_slice)
    if list_only:
        try:
            click.echo("\n".join(ranking_lines(list(results), out, options)))
        except FabError as exc:
            _fail(str(exc))
        return
    try:
        made = make_printouts(list(results), out, options, progress=click.echo, only=tuple(only),
                              readme_only=readme_only)
    except (FabError, DesignError, ObjectError, OSError) as exc:
        _fail(f"{exc}\nnothing was written")
    for p in made:
        click.echo(f"{p.env}: {out / p.env} from {p.run.name}" if p.run else f"{p.env}: no part")
    click.echo(f"wrote {out / 'README.md'}")


if __name__ == "__main__":
    main()
