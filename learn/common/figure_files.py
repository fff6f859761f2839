"""Matplotlib without a display, and PNG files that are the same bytes for the same figure."""

from __future__ import annotations

import io
from pathlib import Path

from learn.common.atomic_files import write_bytes_atomic


def pyplot():
    """matplotlib.pyplot on the Agg backend (reports run on machines without a display)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig, path: Path) -> Path:
    """`fig` as a 100 dpi PNG at `path` (written atomically), then closed."""
    buffer = io.BytesIO()
    # no software version in the PNG: the same runs give the same bytes on every machine
    fig.savefig(buffer, format="png", dpi=100, metadata={"Software": None})
    pyplot().close(fig)
    return write_bytes_atomic(Path(path), buffer.getvalue())
