"""How far two runs' training curves agree, value by value as written, leaving out chosen columns
(a benchmark of reproducibility, not a test).

    python benchmarks/curve_match.py RUN REFERENCE [--ignore time/ --ignore design/action ...]

`learn train --like` compares every column but the wall times; this also leaves out the columns named
(by prefix), e.g. the design columns of a CMA-ES run trained before its result became the in-bounds
mean (its candidates, fitness and step size are the same, the design it reports is not). Prints the
number of iterations that agree and the first that does not.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from learn.runs.metrics import compare_metrics, read_metrics

CMAES_RESULT_COLUMNS = ("design/action", "design/shape", "design/width_m", "design/length_m")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("reference", type=Path)
    parser.add_argument("--ignore", action="append", default=None,
                        help="a column prefix to leave out (repeatable) [default: time/ and the design "
                             "columns a CMA-ES result writes]")
    args = parser.parse_args()
    ignore = tuple(args.ignore or ("time/", *CMAES_RESULT_COLUMNS))
    try:
        match = compare_metrics(args.run, args.reference, ignore)
    except OSError as exc:
        raise SystemExit(f"error: {exc}") from None
    if match.first_difference is not None:
        i, column = match.first_difference, match.column
        rows, reference = read_metrics(args.run), read_metrics(args.reference)  # for the two values only
        print(f"{match.rows} vs {match.reference_rows} iterations: the first {i} agree; iteration {i + 1} "
              f"differs in {column}: {rows[i].get(column)} vs {reference[i][column]}")
        return
    print(f"{match.rows} vs {match.reference_rows} iterations: all {min(match.rows, match.reference_rows)} "
          f"compared agree (leaving out {', '.join(ignore)})")


if __name__ == "__main__":
    main()
