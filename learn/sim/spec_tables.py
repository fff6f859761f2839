"""The environment's tables in docs/reference.md (observation, control action, reward), made from the code.

    python -m learn.sim.spec_tables [docs/reference.md]           # rewrite the tables in place
    python -m learn.sim.spec_tables [docs/reference.md] --check   # exit 1 if they are not current

Each table sits between `<!-- spec_tables:NAME -->` and `<!-- /spec_tables -->` in the page; the rest
of the page is prose and stays as written. The values come from `learn.sim.observations.FIELD_MEANINGS`
and `ObservationLayout`, `learn.sim.envs.CONTROL_ENTRIES` and `REWARD_TERMS`, and the hands' finger
counts (`learn.sim.hands.HAND_CLASSES`).
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

from learn.common.atomic_files import write_text_atomic
from learn.common.folder_files import PROJECT_DIR
from learn.sim.envs import CONTROL_ENTRIES, REWARD_TERMS
from learn.sim.hands import HAND_CLASSES
from learn.sim.observations import FIELD_MEANINGS, ObservationLayout

REFERENCE = PROJECT_DIR / "docs" / "reference.md"
HAND_LABELS = {"panda": "Panda", "barrett": "Barrett"}
BLOCK = re.compile(r"(<!-- spec_tables:(\w+) -->\n)(.*?)(<!-- /spec_tables -->)", re.S)


def _markdown(header: tuple[str, ...], rows) -> str:
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
    return "\n".join(lines + ["| " + " | ".join(row) + " |" for row in rows]) + "\n"


def _layouts() -> dict[str, ObservationLayout]:
    """Each hand's layout for one moving joint and no design (the design's d entries are symbolic)."""
    return {hand: ObservationLayout(cls.n_fingers, 1, 0) for hand, cls in HAND_CLASSES.items()}


def _size_text(field: str, layouts: dict[str, ObservationLayout]) -> str:
    if field == "design":
        return "d"
    if field.startswith("joint_"):
        return "n_j (1 for the built-in objects)"
    sizes = {hand: layout.sizes()[field] for hand, layout in layouts.items()}
    if len(set(sizes.values())) == 1:
        return str(next(iter(sizes.values())))
    return " or ".join(f"{size} ({HAND_LABELS.get(hand, hand)})" for hand, size in sizes.items())


def observation_table() -> str:
    layouts = _layouts()
    fields = next(iter(layouts.values())).sizes()
    missing = set(fields) - set(FIELD_MEANINGS)
    if missing:
        raise KeyError(f"observation fields without a meaning in FIELD_MEANINGS: {sorted(missing)}")
    totals = ", ".join(f"{layout.dim} + d values with the {HAND_LABELS.get(hand, hand)} hand"
                       for hand, layout in layouts.items())
    table = _markdown(("field", "size", "unit"),
                      ((f"`{name}`", _size_text(name, layouts), FIELD_MEANINGS[name]) for name in fields))
    return f"{table}\nIn all, with one moving joint: {totals}.\n"


def control_table() -> str:
    return _markdown(("control entry", "meaning"), CONTROL_ENTRIES)


def reward_table() -> str:
    return _markdown(("term", "value"), ((f"`{name}`", value) for name, value in REWARD_TERMS))


TABLES = {"observation": observation_table, "control": control_table, "reward": reward_table}


def refreshed(text: str) -> str:
    """`text` with every spec_tables block made again; an unknown block name is a KeyError."""
    def block(match: re.Match) -> str:
        if match.group(2) not in TABLES:
            raise KeyError(f"no table named {match.group(2)!r}; the tables are {sorted(TABLES)}")
        return match.group(1) + TABLES[match.group(2)]() + match.group(4)

    return BLOCK.sub(block, text)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("page", nargs="?", type=Path, default=REFERENCE)
    parser.add_argument("--check", action="store_true", help="change nothing; exit 1 if a table is not current")
    args = parser.parse_args(argv)
    text = args.page.read_text()
    found = {m.group(2) for m in BLOCK.finditer(text)}
    if found != set(TABLES):
        print(f"{args.page}: expected the blocks {sorted(TABLES)}, found {sorted(found)}", file=sys.stderr)
        return 1
    new = refreshed(text)
    if args.check:
        if new != text:
            print(f"{args.page}: the environment's tables are not current; run python -m learn.sim.spec_tables",
                  file=sys.stderr)
            return 1
        return 0
    if new != text:
        write_text_atomic(args.page, new)
        print(f"{args.page}: tables rewritten")
    return 0


if __name__ == "__main__":
    sys.exit(main())
