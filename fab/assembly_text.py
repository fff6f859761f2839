"""The words of the assembly page (`fab.assembly`): pure functions of an export's report.json.

Kept apart from the drawing so that what the page says can be tested without matplotlib, and so that
a report of any age gives a page: sections a report predates (no slicing, no template, no `robot`
section) are named with the command that adds them, not left out. Units on the page: lengths in mm
(1-2 decimals), times as "1 h 19 min", joint angles in rad, success rates as fractions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from . import template
from .durations import format_duration
from .gcode_file import summarise_settings
from .options import MountDims
from .strength import weakest_factor

STRENGTH_WHERE = {"strength_joint": "glued joint", "strength_layers": "layer bond"}


@dataclass(frozen=True)
class PrintFigures:
    """Print time and filament, and whose figures they are."""

    print_time_s: float
    filament_g: float
    source: str  # "PrusaSlicer ..." or "the design step's estimate"
    sliced: bool


@dataclass(frozen=True)
class PageText:
    title: str
    subtitle: str
    sections: tuple[tuple[str, tuple[str, ...]], ...]  # (heading, lines)

    def lines(self) -> list[str]:
        """Every line of the page, in reading order."""
        return [self.title, self.subtitle] + [t for heading, lines in self.sections for t in (heading, *lines)]


def page_text(report: dict, estimate: PrintFigures | None = None, profile_settings: dict | None = None) -> PageText:
    """The page of `report`. `estimate`: the design step's print time and grams, shown when the export
    was not sliced; `profile_settings`: the printer profile's `key = value` settings (the ones `fab
    slice` would use), shown when the report holds no slicer's settings."""
    hand = {"panda": "Franka Panda", "barrett": "Barrett hand"}.get(report.get("hand"), str(report.get("hand")))
    mount = report.get("mount") or {}
    # the run's name (up to ~90 characters) goes in the wrapped subtitle: as a title it runs off the page
    subtitle = (f"{report.get('design_space')} design, {mount.get('kind', 'unknown')} mount on "
                f"{report.get('attach_link')}; printer {(report.get('options') or {}).get('printer', 'unknown')}; "
                f"run {report.get('run')}")
    return PageText(
        title=f"Assembly: the {report.get('task')} part for the {hand}",
        subtitle=subtitle,
        sections=(("1  Print", tuple(print_lines(report, estimate, profile_settings))),
                  ("2  Mount on the object", tuple(mount_lines(report))),
                  ("3  Robot", tuple(robot_lines(report))),
                  ("4  Verdict (simulation)", tuple(verdict_lines(report)))),
    )


# ------------------------------------------------------------------------------------------ print
def slicing_section(report: dict) -> dict | None:
    """The slicer's section of the export's own printer (else the first one), or None if not sliced."""
    slicing = report.get("slicing")
    if not isinstance(slicing, dict) or not slicing:
        return None
    printer = (report.get("options") or {}).get("printer")
    section = slicing.get(printer, next(iter(slicing.values())))
    return section if isinstance(section, dict) and "print_time_s" in section else None


def print_figures(report: dict, estimate: PrintFigures | None) -> PrintFigures | None:
    """PrusaSlicer's time and grams when the export was sliced, else `estimate`."""
    section = slicing_section(report)
    if section is None:
        return estimate
    whose = ", ".join(str(v) for v in (section.get("slicer", "PrusaSlicer"), section.get("profile")) if v)
    return PrintFigures(float(section["print_time_s"]), float(section["filament_g"]),
                        f"PrusaSlicer's figures ({whose})", sliced=True)


def print_lines(report: dict, estimate: PrintFigures | None, profile_settings: dict | None) -> list[str]:
    lines = []
    for piece in report.get("pieces", []):
        size = " x ".join(f"{v:.1f}" for v in piece.get("size_mm", []))
        reason = (piece.get("orientation") or {}).get("reason", "as part.png shows")
        support = "needs support" if piece.get("needs_support") else "no support"
        lines.append(f"piece {piece.get('name')} ({piece.get('file')}): {size} mm, printed with {reason} (part.png), "
                     f"{support}")
    lines.append(settings_line(report, profile_settings))
    figures = print_figures(report, estimate)
    if figures is None:
        lines.append("print time and filament: not known (`fab slice FOLDER` gives PrusaSlicer's)")
    else:
        about = "" if figures.sliced else "about "
        lines.append(f"print time {about}{format_duration(figures.print_time_s)}, {about}{figures.filament_g:.1f} g "
                     f"of filament: {figures.source}")
    section = slicing_section(report) or {}
    jobs = [j for j in section.get("jobs", []) if isinstance(j, dict)]
    projects = sorted({j["project"] for j in jobs if j.get("project")})
    if projects:
        lines.append(f"to print: open {', '.join(projects)} in PrusaSlicer (pieces placed, settings set), "
                     f"or send {', '.join(j['gcode'] for j in jobs if j.get('gcode'))} to the printer "
                     "(`fab slice FOLDER` writes it again where it is not kept)")
    else:
        lines.append("to print: slice the STL(s) as they lie (print orientation, mm, on z = 0) with these settings")
    return lines


def settings_line(report: dict, profile_settings: dict | None) -> str:
    """Layer height, walls, infill, support, material: the slicer's when sliced, else the profile's."""
    section = slicing_section(report) or {}
    settings = section.get("settings") if isinstance(section.get("settings"), dict) else None
    printer = (report.get("options") or {}).get("printer", "the printer")
    if settings:
        source = "as sliced"
    elif profile_settings:
        settings = summarise_settings(profile_settings)
        settings["support"] = bool(report.get("needs_support"))  # `fab slice` turns it on for such a piece
        source = f"fab/profiles/{printer}.ini, as `fab slice` uses it"
    else:
        options = report.get("options") or {}
        settings = {"layer_height_mm": options.get("layer_height_mm"),
                    "infill_percent": 100.0 * float(options.get("infill_fraction", 0.0)),
                    "support": bool(report.get("needs_support")), "filament_type": "PLA"}
        source = "the export's options"
    parts = []
    if settings.get("layer_height_mm") is not None:
        parts.append(f"layer {float(settings['layer_height_mm']):.2f} mm")
    if settings.get("perimeters") is not None:
        parts.append(f"{settings['perimeters']} walls")
    if settings.get("top_solid_layers") is not None and settings.get("bottom_solid_layers") is not None:
        parts.append(f"{settings['top_solid_layers']} top / {settings['bottom_solid_layers']} bottom layers")
    if settings.get("infill_percent") is not None:
        parts.append(f"infill {float(settings['infill_percent']):.0f} % {settings.get('infill_pattern', '')}".rstrip())
    parts.append(f"support {'on' if settings.get('support') else 'off'}")
    material = settings.get("filament_type", "PLA")
    if settings.get("nozzle_temperature_c") is not None:
        material += f" at {float(settings['nozzle_temperature_c']):.0f} °C"
    if settings.get("bed_temperature_c") is not None:
        material += f", bed {float(settings['bed_temperature_c']):.0f} °C"
    parts.append(material)
    if settings.get("nozzle_diameter_mm") is not None:
        parts.append(f"{float(settings['nozzle_diameter_mm']):.1f} mm nozzle")
    return f"settings ({source}): {', '.join(parts)}"


# ------------------------------------------------------------------------------------------ mount
def mount_lines(report: dict) -> list[str]:
    mount = report.get("mount") or {}
    if mount.get("kind") == "flange":
        return face_mount_lines(report, mount)
    steps = mount.get("assembly_steps") or template.rod_assembly_steps(mount)
    head = (f"split sleeve around the rod: channel {float(mount.get('channel_diameter_mm', 0.0)):.2f} mm, "
            f"split plane {mount.get('split_plane', '-')}; pins {mount.get('pin', 'of filament')} in "
            f"{float(mount.get('pin_hole_diameter_mm', 0.0)):.2f} mm holes")
    return [head] + [f"{n}. {step}" for n, step in enumerate(steps, start=1)]


def face_mount_lines(report: dict, mount: dict) -> list[str]:
    """Drill with the template, screw holes, glue. A report without a template section does not record
    the hole diameter: it is the export's default then, as `fab template` assumes."""
    section = mount.get("template") if isinstance(mount.get("template"), dict) else {}
    holes = mount.get("screw_holes_mm", [])
    hole_mm = float(section.get("hole_diameter_mm", MountDims().screw_hole_mm))
    rpy = (report.get("attach_frame") or {}).get("rpy_rad", [0.0, 0.0, 0.0])
    up = section.get("up") or template.describe_up(template.face_up_direction(rpy), rpy)
    where = ", ".join(f"({x:.2f}, {y:.2f})" for x, y in holes)
    if section.get("pdf"):
        first = (f"1. Drill with {section['pdf']} printed at 100 % (actual size, no 'fit to page'): check its 100 mm "
                 "bar and 50 mm square with a ruler before drilling")
    elif section.get("skipped"):
        first = f"1. No template ({section['skipped']}): mark the holes by their coordinates below"
    else:
        first = ("1. Drill with template.pdf printed at 100 % (actual size): this export predates it, "
                 "`fab template FOLDER` writes it")
    return [
        first,
        f"2. Lay it on the {report.get('attach_link')} face, {up}; mark the {len(holes)} hole centres through "
        "the crosshairs",
        f"3. Drill {len(holes)} holes of {hole_mm:.1f} mm for {mount.get('screw', 'the screws')} at (x, y) = "
        f"{where} mm (face frame: origin at the face's centre)",
        f"4. Glue the flange's bed face ({float(mount.get('glue_area_mm2', 0.0)):.0f} mm²; cyanoacrylate or epoxy) "
        "over the holes, screw it on, and let the glue set before the robot pulls",
    ]


# ------------------------------------------------------------------------------------------ robot
def robot_lines(report: dict) -> list[str]:
    trajectory = report.get("trajectory") if isinstance(report.get("trajectory"), dict) else None
    if report.get("hand") != "panda":
        reason = (trajectory or {}).get("reason") or "the hand is driven floating in simulation"
        return [f"no trajectory export for the Barrett hand: {reason}"]
    if trajectory is None:
        return ["not verified yet: `fab verify FOLDER` plans the Panda's trajectory and writes its files"]
    if not trajectory.get("file"):
        return [f"no trajectory to run: {trajectory.get('reason', 'none was made')}"]
    robot = report.get("robot") if isinstance(report.get("robot"), dict) else {}
    if "robot_base_in_object_frame" not in robot:
        return [f"{trajectory['file']} ({float(trajectory.get('duration_s', 0.0)):.2f} s) is here, but this report "
                "predates the placement and start angles: `fab robot-files FOLDER` writes them with "
                "trajectory_panda_ros2.yaml and run_on_franka.py"]
    files = robot.get("files") or {}
    joints = ", ".join(f"{v:.3f}" for v in robot.get("start_joints_rad", []))
    return [
        f"robot base (panda_link0) in the object's base frame: {pose_words(robot['robot_base_in_object_frame'])}",
        f"object base in the robot base frame: {pose_words(robot['object_pose_in_robot_base'])}",
        f"start joint angles q1..q7 (rad): {joints}",
        f"files: {files.get('ros2', 'trajectory_panda_ros2.yaml')} (ROS 2 JointTrajectory) or "
        f"{files.get('franky', 'run_on_franka.py')} (franky), {float(trajectory.get('duration_s', 0.0)):.2f} s",
        f"run: python {files.get('franky', 'run_on_franka.py')} --dry-run, then --host <robot FCI address>",
    ]


def pose_words(pose: dict) -> str:
    """A pose (xyz_m, xyzw) as mm and its turn about z (the layouts turn the object about z only)."""
    x, y, z = (1000.0 * float(v) for v in pose["xyz_m"])
    qx, qy, qz, qw = (float(v) for v in pose["xyzw"])
    yaw_deg = math.degrees(math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz)))
    tilt = 2.0 * math.degrees(math.asin(min(1.0, math.hypot(qx, qy))))
    turn = f"turned {yaw_deg:.1f} deg about z" + (f" (tilted {tilt:.1f} deg)" if tilt > 0.05 else "")
    return f"(x, y, z) = ({x:.1f}, {y:.1f}, {z:.1f}) mm, {turn}"


# ---------------------------------------------------------------------------------------- verdict
def verdict_lines(report: dict) -> list[str]:
    parity = report.get("parity") if isinstance(report.get("parity"), dict) else None
    if parity is None:
        return ["not verified: `fab verify FOLDER` measures parity, the open-loop replay and strength"]
    verdict = report.get("verdict") if isinstance(report.get("verdict"), dict) else None
    if verdict is not None:
        head = (f"verdict {str(verdict.get('result')).upper()}: parity {verdict.get('parity')}, "
                f"open loop {verdict.get('open_loop')}")
    else:
        head = f"verdict {str(parity.get('verdict')).upper()} (parity; this report predates the open-loop verdict)"
    ratio = parity.get("ratio")
    ratio_text = "undefined" if ratio is None else f"{float(ratio):.2f}"
    lines = [
        head,
        f"parity ratio {ratio_text} (exported {float(parity.get('exported_success', 0.0)):.2f} / ideal "
        f"{float(parity.get('ideal_success', 0.0)):.2f}, passes at >= {parity.get('threshold')}), "
        f"{parity.get('episodes')} episodes per condition",
        f"success: closed loop {float(parity.get('exported_success', 0.0)):.2f}, open loop "
        f"{float(parity.get('open_loop_success', 0.0)):.2f}, robust {float(parity.get('robust_success', 0.0)):.2f} "
        f"(worst print or mount error); fragile under: {', '.join(parity.get('fragile') or []) or 'none'}",
        strength_line(report.get("strength")),
    ]
    return lines


def strength_line(section) -> str:
    if not isinstance(section, dict):
        return "strength: not checked (`fab verify FOLDER`)"
    factor, check = weakest_factor(section)
    if check is None or not math.isfinite(factor):
        return f"strength: not loaded ({section.get('reason', 'the fingers never touched the part')})"
    where = next((words for prefix, words in STRENGTH_WHERE.items() if check.startswith(prefix)), check)
    load = section.get("load") or {}
    wanted = section.get("safety_factor")
    return (f"strength: weakest safety factor {factor:.2f} ({where}) under {float(load.get('magnitude_n', 0.0)):.1f} N"
            + (f", wanted >= {wanted:g}" if wanted is not None else ""))
