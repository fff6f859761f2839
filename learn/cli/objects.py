"""`learn object ...`: make an object folder from a URDF (`init`) and check that the robot can do its task
(`check`). A thin layer: the work is in `learn.object_kit.new_folder`, `learn.object_kit.layout` and `learn.object_kit.check`;
their ObjectErrors become one-line messages with exit code 1.
"""

from __future__ import annotations

from pathlib import Path

import click

from learn.common.names import FACES
from learn.objects.folders import ObjectError


@click.group("object")
def object_group() -> None:
    """Your own articulated object: a folder with object.json, its URDF and meshes."""


@object_group.command("init")
@click.argument("urdf", type=click.Path(path_type=Path, dir_okay=False))
@click.option("--out", type=click.Path(path_type=Path, file_okay=False), required=True,
              help="the object folder to write (its name is the object's)")
@click.option("--link", required=True, help="the link the part is fixed to")
@click.option("--face", type=click.Choice(FACES), default=None,
              help="the side of the link's collision bounds the part stands on (link frame)")
@click.option("--rod", is_flag=True, help="the link is a rod the part clamps around (instead of --face)")
@click.option("--joint", required=True, help="the revolute or prismatic joint the task moves")
@click.option("--target", type=float, required=True, help="the joint position (m or rad) that solves the task")
@click.option("--tolerance", type=float, default=None,
              help="how close to the target counts as solved  [default: 5 % of the target, at least 5 mm / 0.02 rad]")
@click.option("--floating", is_flag=True, help="the object's base is free (it stands on the floor) instead of fixed")
@click.option("--flip-axis", is_flag=True,
              help="reverse the joint's axis and limits in the copied URDF (a task toward negative positions)")
@click.option("--force", is_flag=True, help="replace --out if it exists")
def init_command(urdf, out, link, face, rod, joint, target, tolerance, floating, flip_axis, force):
    """Make an object folder from URDF: object.json (site, task, layout), the URDF and its meshes."""
    from learn.object_kit.new_folder import check_out_folder, plan_object, write_object_folder

    if (face is None) == (not rod):
        raise click.UsageError("give the site: --face SIDE or --rod (one of them)")
    try:
        check_out_folder(out, force)
        plan = plan_object(urdf, out.resolve().name, link, face, joint, target, tolerance, floating, flip_axis)
        write_object_folder(plan, out, force)
    except ObjectError as exc:
        raise click.ClickException(str(exc)) from None
    except OSError as exc:
        raise click.ClickException(f"cannot write {out}: {exc}") from None
    meta = plan.meta
    frame, site, state, layout = meta["attach_frame"], meta["site"], meta["state"], meta["layout"]
    if site["kind"] == "face":
        where = f"face {face} of link {link!r}, {_mm(site['face_size_m'])} mm usable"
    else:
        where = f"rod link {link!r}, radius {site['rod_radius_m'] * 1e3:.1f} mm"
    meshes = len(plan.mesh_copies)
    click.echo(f"wrote {out}: object.json, {plan.urdf_name}" + (f", {meshes} mesh files" if meshes else ""))
    click.echo(f"  site    {where}; frame at {_v(frame['xyz_m'])} m, rpy {_v(frame['rpy_rad'])} rad")
    click.echo(f"  task    joint {joint!r} from 0 to {state['target']:g} {state['unit']} "
               f"(tolerance {state['tolerance']:g} {state['unit']})")
    click.echo(f"  layout  object at {_v(layout['object_xyz_m'])} m, yaw {layout['object_yaw_rad']:.3f} rad; "
               f"hand starts at {_v(layout['ee_start_m'])} m (edit object.json's layout to move them)")
    for note in plan.notes:
        click.echo(f"  note    {note}")
    click.echo(f"next: learn object check {out}")


def _v(values) -> str:
    return "[" + ", ".join(f"{round(float(v), 3) + 0.0:.3f}" for v in values) + "]"


def _mm(values) -> str:
    return " x ".join(f"{v * 1e3:.0f}" for v in values)


@object_group.command("check")
@click.argument("folder", type=click.Path(path_type=Path, file_okay=False))
def check_command(folder):
    """Check that the Panda can do FOLDER's task where its layout puts it, and draw FOLDER/check.png (start
    and target). Exit 1 with the reason when a check fails."""
    from learn.design.params import DesignError
    from learn.object_kit.check import CheckRow, check_object, render_check

    if not Path(folder).is_dir():
        raise click.ClickException(f"{folder} is not a folder: give an object folder (`learn object init` makes one)")
    try:
        report = check_object(folder)
    except ObjectError as exc:
        raise click.ClickException(str(exc)) from None
    rows = list(report.rows)
    image = Path(folder) / "check.png"
    try:
        render_check(report.spec, image)
        rows.append(CheckRow("picture", str(image), "ok"))
    except DesignError as exc:
        rows.append(CheckRow("picture", "not drawn", "FAIL", f"the environment refuses the start: {exc}"))
    except OSError as exc:
        raise click.ClickException(f"cannot write {image}: {exc}") from None
    width = max(len(r.check) for r in rows)
    value_width = max(len(r.value) for r in rows)
    for row in rows:
        click.echo(f"{row.check:<{width}}  {row.value:<{value_width}}  {row.status}")
    failures = [r for r in rows if r.status == "FAIL"]
    if failures:
        raise click.ClickException("; ".join(r.reason for r in failures))
    click.echo(f"{report.spec.name}: every check passed")
