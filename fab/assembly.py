"""One page to carry to the printer, the object and the robot: `assembly.pdf` and `assembly.png`.

An A4 portrait page (as `fab.template`'s: 1 data unit = 1 mm, origin bottom-left, x right, y up)
with the part in its print orientation (part.png), then what to print with, how to mount it, where
the robot stands and the verification's verdict, in the words of `fab.assembly_text`. The page is
derived from report.json: every command that changes a section it shows (`fab export`, `fab verify`,
`fab slice`, `fab robot-files`) draws it again, and `fab assembly FOLDER` draws it for an export made
before it existed. Both files are written or neither (`learn.common.atomic_files.replacing_all`).
"""

from __future__ import annotations

import re
import textwrap
from pathlib import Path

from learn.common.atomic_files import replacing_all

from .assembly_text import PageText, PrintFigures, page_text
from .printer_profiles import builtin_names, builtin_profile
from .template import MARGIN_MM, MM_PER_INCH, PAGE_MM, PNG_DPI

PDF_FILE = "assembly.pdf"
PNG_FILE = "assembly.png"
SECTION = "assembly"  # report.json's section naming the page
PART_PICTURE_FILE = "part.png"
TITLE_PT, SUBTITLE_PT, HEADING_PT, TEXT_PT = 13.0, 9.5, 10.5, 9.0  # >= 8 pt: readable on paper
MM_PER_PT = MM_PER_INCH / 72.0
NO_BREAK_SPACE = "\u00a0"
LINE_SPACING = 1.3
CHAR_WIDTH_EM = 0.54  # DejaVu Sans' mean advance: wrap text at the page's width
PART_MAX_HEIGHT_MM = 110.0


def design_estimate(report: dict) -> PrintFigures | None:
    """The design step's print time and grams of the report's parameters (`learn.design.print_cost`, by the
    run's estimator: `print_estimator`, 1 in reports from before it), or None when they cannot be read
    back (the page then says the time is not known)."""
    from learn.design.params import DesignError
    from learn.design.print_estimate import estimate
    from learn.design.spaces import params_from_json

    site_kind = "face" if (report.get("mount") or {}).get("kind") == "flange" else "rod"
    try:
        cost = estimate(params_from_json(report.get("params")), site_kind,
                        version=report.get("print_estimator", 1))  # ValueError: none of that version
    except (DesignError, KeyError, TypeError, ValueError):
        return None
    return PrintFigures(60.0 * cost.minutes, cost.grams,
                        "the design step's estimate (learn.design.print_cost; `fab slice FOLDER` gives PrusaSlicer's)",
                        sliced=False)


def profile_settings(report: dict) -> dict | None:
    """The built-in printer profile's settings of the export's printer (None: not a built-in one)."""
    printer = (report.get("options") or {}).get("printer")
    return builtin_profile(printer).settings if printer in builtin_names() else None


def report_page_text(report: dict) -> PageText:
    """The page's words for `report`: the estimate is only worked out when no slicer's figures exist."""
    from .assembly_text import slicing_section

    estimate = design_estimate(report) if slicing_section(report) is None else None
    return page_text(report, estimate, profile_settings(report))


def write_assembly(folder: Path, report: dict) -> dict:
    """Draw the page of `report` (the export in `folder`) into `folder/assembly.pdf` and `.png`, and
    put report.json's `assembly` section into `report` (the caller writes report.json); returns it."""
    folder = Path(folder)
    fig = _draw(report_page_text(report), folder / PART_PICTURE_FILE)
    with replacing_all([folder / PDF_FILE, folder / PNG_FILE]) as (pdf, png):
        fig.savefig(pdf, format="pdf")
        fig.savefig(png, format="png", dpi=PNG_DPI)
    section = {"pdf": PDF_FILE, "png": PNG_FILE, "png_dpi": PNG_DPI, "page_mm": list(PAGE_MM),
               "note": "derived from report.json (print, mount, robot, verdict); drawn again by fab verify, "
                       "fab slice, fab robot-files and fab assembly"}
    report[SECTION] = section
    return section


def wrap(line: str, size_pt: float, width_mm: float) -> list[str]:
    """`line` broken to fit `width_mm` at `size_pt`; a numbered step's continuation lines are indented."""
    chars = max(20, int(width_mm / (CHAR_WIDTH_EM * size_pt * MM_PER_PT)))
    indent = "    " if line[:1].isdigit() and line[1:3] == ". " else "  "
    # A command in backticks stays on one line: its spaces become no-break spaces, which textwrap keeps.
    kept = re.sub(r"`[^`]*`", lambda m: m.group(0).replace(" ", NO_BREAK_SPACE), line)
    return textwrap.wrap(kept, chars, subsequent_indent=indent, break_on_hyphens=False) or [""]


def _line_mm(size_pt: float) -> float:
    return LINE_SPACING * size_pt * MM_PER_PT


def _draw(text: PageText, part_png: Path):
    from matplotlib.figure import Figure

    w, h = PAGE_MM
    width_mm = w - 2.0 * MARGIN_MM
    fig = Figure(figsize=(w / MM_PER_INCH, h / MM_PER_INCH))
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))  # spans the page: 1 data unit = 1 mm
    ax.set_xlim(0.0, w)
    ax.set_ylim(0.0, h)
    ax.axis("off")
    y = h - MARGIN_MM
    ax.text(MARGIN_MM, y, text.title, fontsize=TITLE_PT, weight="bold", va="top")
    y -= _line_mm(TITLE_PT) + 1.0
    for line in wrap(text.subtitle, SUBTITLE_PT, width_mm):
        ax.text(MARGIN_MM, y, line, fontsize=SUBTITLE_PT, va="top")
        y -= _line_mm(SUBTITLE_PT)
    body = [(heading, [part for line in lines for part in wrap(line, TEXT_PT, width_mm)])
            for heading, lines in text.sections]
    text_mm = sum(_line_mm(HEADING_PT) + 2.0 + len(lines) * _line_mm(TEXT_PT) for _, lines in body)
    footer_mm = _line_mm(8.0) + 2.0
    # The part's picture takes what the text leaves, up to PART_MAX_HEIGHT_MM.
    room = y - MARGIN_MM - footer_mm - text_mm - 4.0
    y = _picture(ax, part_png, y - 2.0, width_mm, min(PART_MAX_HEIGHT_MM, room), "part.png is missing")
    for heading, lines in body:
        y -= 2.0
        ax.text(MARGIN_MM, y, heading, fontsize=HEADING_PT, weight="bold", va="top")
        ax.plot([MARGIN_MM, w - MARGIN_MM], [y - _line_mm(HEADING_PT) + 0.8] * 2, color="0.6", lw=0.5)
        y -= _line_mm(HEADING_PT)
        for line in lines:
            ax.text(MARGIN_MM, y, line, fontsize=TEXT_PT, va="top")
            y -= _line_mm(TEXT_PT)
    ax.text(MARGIN_MM, MARGIN_MM, "drawn from report.json by fab; `fab assembly FOLDER` draws it again",
            fontsize=8.0, color="0.35", va="bottom")
    return fig


def _picture(ax, path: Path, top_mm: float, width_mm: float, max_height_mm: float, missing: str) -> float:
    """`path`'s image centred under `top_mm`, as large as fits `width_mm` x `max_height_mm` with its
    aspect kept; returns the y below it."""
    if max_height_mm <= 0.0:
        return top_mm
    if not path.is_file():
        ax.text(MARGIN_MM, top_mm, missing, fontsize=TEXT_PT, va="top", color="0.35")
        return top_mm - _line_mm(TEXT_PT)
    from matplotlib.image import imread

    image = imread(path)
    rows, cols = image.shape[:2]
    scale = min(width_mm / cols, max_height_mm / rows)
    iw, ih = cols * scale, rows * scale
    x0 = MARGIN_MM + 0.5 * (width_mm - iw)
    ax.imshow(image, extent=(x0, x0 + iw, top_mm - ih, top_mm), interpolation="antialiased")
    ax.set_xlim(0.0, PAGE_MM[0])  # imshow resets the limits: keep 1 unit = 1 mm
    ax.set_ylim(0.0, PAGE_MM[1])
    return top_mm - ih


__all__ = ["write_assembly", "report_page_text", "PDF_FILE", "PNG_FILE", "SECTION"]
