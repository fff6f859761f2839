"""A 1:1 drilling and placement template for a face-mounted part: `template.pdf` and `template.png`.

Frames and units: everything is in mm. The face frame is the attachment frame (report.json's
`attach_frame`): the face is z = 0, +z points out of it, the face spans x and y, and the site's face
is centred on the origin (`site_face_size_mm` along x and y). The page is A4 portrait, its origin at
the bottom-left corner, x to the right and y up; the face frame's origin sits at `origin_page_mm`
with its x and y along the page's, so the page, printed face up and laid on the face, shows the face
as seen from outside (+z towards the reader). The PDF's page is exactly 210 x 297 mm, so printing at
100 % (no "fit to page") gives true size; the 100 mm bar and the 50 mm square check it.

A split-sleeve (rod) mount has no template: `rod_assembly_steps` gives its assembly order instead.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from learn.common.atomic_files import replacing_all

from .errors import FabError

PAGE_MM = (210.0, 297.0)  # A4 portrait
MM_PER_INCH = 25.4
PNG_DPI = 150
PDF_FILE = "template.pdf"
PNG_FILE = "template.png"
MARGIN_MM = 8.0  # most printers cannot print nearer the edge
HOLE_COLOUR = "#ff0000"  # only the hole crosshairs and circles use it (tests find them by it)
CROSSHAIR_MM = 6.0  # arm length beyond the hole's radius
UP_MIN_COMPONENT = 0.5  # below this the face is horizontal: "up" has no edge


class TemplateError(FabError):
    """The export cannot have a template (a rod mount, or a flange that does not fit the page)."""


@dataclass(frozen=True)
class TemplateLayout:
    """Where things go on the page, page mm (origin bottom-left, x right, y up)."""

    origin_page_mm: tuple[float, float]  # the face frame's origin
    flange_lo_page_mm: tuple[float, float]
    flange_hi_page_mm: tuple[float, float]
    holes_face_mm: tuple[tuple[float, float], ...]  # hole centres, face frame
    holes_page_mm: tuple[tuple[float, float], ...]  # the same on the page
    face_lo_page_mm: tuple[float, float] | None  # the site face's extent, None if it leaves the page
    face_hi_page_mm: tuple[float, float] | None
    up_face: tuple[float, float] | None  # object "up" in the face frame (unit), None if the face is level
    up_words: str


def rotation_from_rpy(rpy_rad) -> np.ndarray:
    """(3, 3) rotation of the URDF roll-pitch-yaw `rpy_rad` (R = Rz(yaw) Ry(pitch) Rx(roll))."""
    r, p, y = (float(v) for v in rpy_rad)
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def face_up_direction(rpy_rad) -> np.ndarray | None:
    """The object's up (+z of the link the part is fixed to, up when the object stands as in the
    simulation) projected on the face, as a unit (2,) vector in the face frame; None when the face is
    level (a lid), where no edge is up."""
    up_in_face = rotation_from_rpy(rpy_rad).T @ np.array([0.0, 0.0, 1.0])
    planar = up_in_face[:2]
    if np.linalg.norm(planar) < UP_MIN_COMPONENT:
        return None
    return planar / np.linalg.norm(planar)


def describe_up(up_face: np.ndarray | None, rpy_rad) -> str:
    """`up_face` in words, naming the page edge that goes up on the object."""
    if up_face is None:
        normal_z = float((rotation_from_rpy(rpy_rad).T @ np.array([0.0, 0.0, 1.0]))[2])
        side = "upward" if normal_z > 0 else "downward"
        x_link = rotation_from_rpy(rpy_rad)[:, 0]
        i = int(np.argmax(np.abs(x_link)))
        axis = f"{'+' if x_link[i] > 0 else '-'}{'xyz'[i]}"
        return f"the face is level ({side}-facing), no edge is up: +x here points along the object's {axis} axis"
    angle = float(np.degrees(np.arctan2(up_face[1], up_face[0])))
    edges = {90.0: "the top edge of this page", -90.0: "the bottom edge of this page",
             0.0: "the right edge of this page", 180.0: "the left edge of this page",
             -180.0: "the left edge of this page"}
    for a, words in edges.items():
        if abs(angle - a) < 1.0:
            return f"{words} goes UP on the object"
    return f"up on the object is the arrow marked UP ({angle:.0f} deg from +x)"


def layout_template(mount: dict, attach_rpy_rad, page_mm=PAGE_MM) -> TemplateLayout:
    """The page layout of `mount` (report.json's face `mount` section): the flange's box centred on
    the page. Raises TemplateError for a rod mount or a flange larger than the printable page."""
    if mount.get("kind") != "flange":
        raise TemplateError(f"a {mount.get('kind', 'unknown')} mount has no face to drill: no template")
    lo = np.asarray(mount["flange_lo_mm"], dtype=float)
    hi = np.asarray(mount["flange_hi_mm"], dtype=float)
    page = np.asarray(page_mm, dtype=float)
    if np.any(hi - lo > page - 2.0 * MARGIN_MM):
        raise TemplateError(
            f"the flange ({hi[0] - lo[0]:.0f} x {hi[1] - lo[1]:.0f} mm) does not fit an A4 page "
            f"inside {MARGIN_MM:.0f} mm margins"
        )
    origin = 0.5 * page - 0.5 * (lo + hi)
    holes = tuple((float(x), float(y)) for x, y in mount["screw_holes_mm"])
    face = 0.5 * np.asarray(mount["site_face_size_mm"], dtype=float)
    face_lo, face_hi = origin - face, origin + face
    fits = bool(np.all(face_lo >= MARGIN_MM) and np.all(face_hi <= page - MARGIN_MM))
    up = face_up_direction(attach_rpy_rad)
    return TemplateLayout(
        origin_page_mm=tuple(float(v) for v in origin),
        flange_lo_page_mm=tuple(float(v) for v in origin + lo),
        flange_hi_page_mm=tuple(float(v) for v in origin + hi),
        holes_face_mm=holes,
        holes_page_mm=tuple((float(origin[0] + x), float(origin[1] + y)) for x, y in holes),
        face_lo_page_mm=tuple(float(v) for v in face_lo) if fits else None,
        face_hi_page_mm=tuple(float(v) for v in face_hi) if fits else None,
        up_face=None if up is None else (float(up[0]), float(up[1])),
        up_words=describe_up(up, attach_rpy_rad),
    )


def rod_assembly_steps(mount: dict) -> list[str]:
    """The assembly order of a split-sleeve mount (report.json's rod `mount` section)."""
    pins = len(mount.get("pins_xz_mm", []))
    return [
        f"dry-fit: put the {pins} alignment pins ({mount.get('pin', 'filament')}) into one half's pin holes",
        "close both halves around the rod, split faces together, pins in the other half's holes; check they seat",
        "open, glue the split faces (cyanoacrylate or epoxy), keep the glue out of the rod channel",
        "close around the rod with the pins in place and clamp until the glue has set",
    ]


def _draw(layout: TemplateLayout, run: str, hole_diameter_mm: float, corner_mm: float, page_mm):
    from matplotlib.figure import Figure
    from matplotlib.patches import Circle, FancyArrow, FancyBboxPatch, Rectangle

    w, h = page_mm
    fig = Figure(figsize=(w / MM_PER_INCH, h / MM_PER_INCH))
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))  # spans the page: 1 data unit = 1 mm
    ax.set_xlim(0.0, w)
    ax.set_ylim(0.0, h)
    ax.set_aspect("equal")
    ax.axis("off")
    lw = 0.5  # points
    ax.text(MARGIN_MM, h - MARGIN_MM - 4, f"Drilling template: {run}", fontsize=12, weight="bold", va="top")
    ax.text(MARGIN_MM, h - MARGIN_MM - 11, "print at 100 % (actual size, no fit to page); check the 100 mm bar "
            "and the 50 mm square", fontsize=7, va="top")
    ax.text(MARGIN_MM, h - MARGIN_MM - 16, f"orientation: {layout.up_words}", fontsize=7, va="top")
    if layout.face_lo_page_mm is not None:
        (fx0, fy0), (fx1, fy1) = layout.face_lo_page_mm, layout.face_hi_page_mm
        ax.add_patch(Rectangle((fx0, fy0), fx1 - fx0, fy1 - fy0, fill=False, lw=lw, ls="--", color="0.4"))
        ax.text(fx0 + 1, fy1 - 1, "usable face (site extent)", fontsize=6, color="0.4", va="top")
    (x0, y0), (x1, y1) = layout.flange_lo_page_mm, layout.flange_hi_page_mm
    corner_mm = min(corner_mm, 0.49 * min(x1 - x0, y1 - y0))  # as `fab.solids.rounded_rect_prism` rounds the pad
    ax.add_patch(FancyBboxPatch((x0, y0), x1 - x0, y1 - y0, boxstyle=f"round,pad=0,rounding_size={corner_mm}",
                                fill=False, lw=2 * lw, color="black"))
    ax.text(x0, y0 - 2, f"flange outline {x1 - x0:.1f} x {y1 - y0:.1f} mm (glue area inside)", fontsize=6, va="top")
    r = 0.5 * hole_diameter_mm
    arm = r + CROSSHAIR_MM
    for (px, py), (fx, fy) in zip(layout.holes_page_mm, layout.holes_face_mm, strict=True):
        ax.plot([px - arm, px + arm], [py, py], color=HOLE_COLOUR, lw=lw)
        ax.plot([px, px], [py - arm, py + arm], color=HOLE_COLOUR, lw=lw)
        ax.add_patch(Circle((px, py), r, fill=False, lw=lw, color=HOLE_COLOUR))
        ax.text(px + 1, py + arm + 1, f"drill {hole_diameter_mm:.1f} mm\n({fx:.1f}, {fy:.1f})", fontsize=5,
                ha="center", va="bottom")
    ox, oy = layout.origin_page_mm
    axis_mm = 25.0
    for (dx, dy), label, colour in (((1, 0), "+x", "tab:blue"), ((0, 1), "+y", "tab:green")):
        ax.add_patch(FancyArrow(ox, oy, dx * axis_mm, dy * axis_mm, width=0.3, head_width=2.0,
                                length_includes_head=True, color=colour))
        ax.text(ox + dx * (axis_mm + 2), oy + dy * (axis_mm + 2), label, fontsize=7, color=colour,
                ha="center", va="center")
    ax.text(ox - 1, oy - 1, "frame origin (+z out of the face)", fontsize=5, ha="right", va="top")
    if layout.up_face is not None:
        ux, uy = layout.up_face
        bx, by = w - MARGIN_MM - 20, h - MARGIN_MM - 45
        ax.add_patch(FancyArrow(bx - ux * 12, by - uy * 12, ux * 24, uy * 24, width=1.0, head_width=5.0,
                                length_includes_head=True, color="black"))
        ax.text(bx + ux * 16, by + uy * 16, "UP", fontsize=9, weight="bold", ha="center", va="center")
    # Scale checks at the bottom: a 100 mm bar with 10 mm ticks and a 50 mm square.
    sx, sy = MARGIN_MM + 2, MARGIN_MM + 8
    ax.plot([sx, sx + 100], [sy, sy], color="black", lw=1.0)
    for t in range(0, 101, 10):
        ax.plot([sx + t, sx + t], [sy, sy + (4 if t % 50 == 0 else 2)], color="black", lw=lw)
    ax.text(sx + 50, sy - 2, "100 mm", fontsize=7, ha="center", va="top")
    qx = w - MARGIN_MM - 2 - 50
    ax.add_patch(Rectangle((qx, MARGIN_MM + 2), 50, 50, fill=False, lw=1.0, color="black"))
    ax.text(qx + 25, MARGIN_MM + 27, "50 x 50 mm", fontsize=7, ha="center", va="center")
    return fig


def write_template(
    folder: Path, report: dict, hole_diameter_mm: float, corner_mm: float = 0.0, page_mm=PAGE_MM
) -> dict:
    """Write `folder/template.pdf` and `folder/template.png` (both or neither) for the export whose
    report is `report` (holes of `hole_diameter_mm`, the pad's corners rounded by `corner_mm`);
    returns report.json's `mount.template` section. Raises TemplateError."""
    layout = layout_template(report["mount"], report["attach_frame"]["rpy_rad"], page_mm)
    fig = _draw(layout, report["run"], hole_diameter_mm, corner_mm, page_mm)
    folder = Path(folder)
    with replacing_all([folder / PDF_FILE, folder / PNG_FILE]) as (pdf, png):
        fig.savefig(pdf, format="pdf")
        fig.savefig(png, format="png", dpi=PNG_DPI)
    return {
        "pdf": PDF_FILE,
        "png": PNG_FILE,
        "png_dpi": PNG_DPI,
        "page_mm": list(page_mm),
        "frame": "face (attachment frame), mm; on the page x right, y up, seen from outside the face",
        "origin_on_page_mm": [round(v, 3) for v in layout.origin_page_mm],
        "holes_mm": [list(h) for h in layout.holes_face_mm],
        "hole_diameter_mm": hole_diameter_mm,
        "face_extent_drawn": layout.face_lo_page_mm is not None,
        "up": layout.up_words,
    }
