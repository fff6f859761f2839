"""A run's training record: `metrics.csv` (one row per iteration) and its plot `curve.png`.

Columns, CleanRL-style namespaces: iteration, env_steps, episodes; `charts/` (episode return,
success rate, holding rate, episode length, control std); `design/` (the deterministic design, std
of the design Gaussian, refused designs); `losses/`; `time/` (steps per second, wall time in
seconds: the only columns that differ between two runs of one seed).

The design is one column per parameter, named as in `design.json` with its unit: `design/width_m`,
`design/length_m` and `design/shape` (cylinder | cuboid) for primitives, `design/r_major_m` and
`design/r_minor_m` for handles, `design/scale_m` and `design/deltas_<vertex>_<x|y|z>` for meshes,
`design/scale_xyz_m_<x|y|z>` and the deltas for `mesh_axes`, `design/spheres_xzr_m_<sphere>_<x|z|r>` for
chains (none for the `none` space);
`design/action` is the normalised vector as a JSON list.
"""

from __future__ import annotations

import csv
import io
import numbers
from dataclasses import dataclass
from pathlib import Path

from learn.common.atomic_files import replace_into, write_text_atomic
from learn.design.params import Params, params_to_json

METRICS_FILE, CURVE_FILE = "metrics.csv", "curve.png"
ROW_AXES = {"deltas": "xyz", "spheres_xzr_m": "xzr"}  # a table's columns, named per row and axis


def design_columns(params: Params) -> dict:
    """The design's parameters as metrics columns, one value each (see the module docstring)."""
    columns = {}
    for key, value in params_to_json(params).items():
        if key == "space":
            continue
        if key in ROW_AXES:
            for i, row in enumerate(value):
                columns.update({f"design/{key}_{i:02d}_{axis}": float(v)
                                for axis, v in zip(ROW_AXES[key], row, strict=True)})
        elif isinstance(value, list):  # one value per axis (mesh_axes: scale_xyz_m)
            columns.update({f"design/{key}_{axis}": float(v) for axis, v in zip("xyz", value, strict=True)})
        else:
            columns[f"design/{key}"] = value if isinstance(value, str) else float(value)
    return columns


def scalar_columns(row: dict) -> dict[str, float]:
    """A row's numeric columns but `env_steps`, the x-axis: the scalars TensorBoard and W&B show
    (`learn.runs.metrics_board`); text columns (`design/action`, `design/shape`) are left out."""
    return {name: float(value) for name, value in row.items()
            if name != "env_steps" and isinstance(value, numbers.Real) and not isinstance(value, bool)}


def write_metrics(run_dir: Path, rows: list[dict]) -> Path:
    buffer = io.StringIO()
    if rows:
        writer = csv.DictWriter(buffer, fieldnames=list(rows[0]), lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    return write_text_atomic(Path(run_dir) / METRICS_FILE, buffer.getvalue())


def read_metrics(run_dir: Path) -> list[dict]:
    """The rows of `metrics.csv`, every value as the string written."""
    with open(Path(run_dir) / METRICS_FILE, newline="") as handle:
        return list(csv.DictReader(handle))


@dataclass(frozen=True)
class CurveMatch:
    """How a run's training curve compares with another's, iteration by iteration (`compare_metrics`)."""

    rows: int  # iterations of the run compared
    reference_rows: int
    first_difference: int | None  # index of the first iteration that differs, None if none does
    column: str  # the first column that differs there ("" if none)

    @property
    def identical(self) -> bool:
        return self.first_difference is None and self.rows == self.reference_rows


def compare_metrics(run_dir: Path, reference_dir: Path, ignore: tuple[str, ...] = ("time/",)) -> CurveMatch:
    """Compare two runs' metrics.csv value by value as written (repr floats: bit for bit), every column
    but those starting with an `ignore` prefix (by default the wall-clock ones, which no two runs share)."""
    rows, reference = read_metrics(run_dir), read_metrics(reference_dir)
    for i, (row, ref) in enumerate(zip(rows, reference, strict=False)):
        for column in ref:
            if not column.startswith(ignore) and row.get(column) != ref[column]:
                return CurveMatch(len(rows), len(reference), i, column)
    return CurveMatch(len(rows), len(reference), None, "")


def plot_curve(run_dir: Path, rows: list[dict]) -> Path:
    """curve.png: episode return and success rate against environment steps."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt

    steps = [float(r["env_steps"]) for r in rows]
    fig, (ax_return, ax_success) = plt.subplots(1, 2, figsize=(10, 3.6))
    ax_return.plot(steps, [float(r["charts/episode_return"]) for r in rows])
    ax_return.set(xlabel="environment steps", ylabel="episode return", title="return")
    ax_success.plot(steps, [float(r["charts/success_rate"]) for r in rows])
    ax_success.set(xlabel="environment steps", ylabel="success rate", ylim=(-0.02, 1.02), title="success")
    fig.suptitle(Path(run_dir).name)
    fig.tight_layout()
    path = replace_into(Path(run_dir) / CURVE_FILE, lambda tmp: fig.savefig(tmp, format="png", dpi=100))
    plt.close(fig)
    return path
