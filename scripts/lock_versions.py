"""Write constraints.txt: the versions of every package the project and its tests install, as
installed here (the dependency closure of `robot-adaptations[test]`, read from the installed
metadata). `scripts/install.sh` installs with `-c constraints.txt`, so a fresh machine gets the
libraries the suite and the README's figures were measured with, not whatever is newest that day
(manifold3d 4.0 broke every face mount the day it appeared on the index).

    python scripts/lock_versions.py        # after a deliberate upgrade, then run the tests
"""

from __future__ import annotations

import importlib.metadata as metadata
from pathlib import Path

from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

PROJECT = "robot-adaptations"
EXTRAS = ("test",)
OUT = Path(__file__).resolve().parent.parent / "constraints.txt"


def closure(name: str, extras: tuple[str, ...] = ()) -> dict[str, str]:
    """Installed version of `name` and of everything it requires (with `extras`), by canonical name."""
    found: dict[str, str] = {}
    pending = [(name, extras)]
    while pending:
        current, current_extras = pending.pop()
        key = canonicalize_name(current)
        if key in found:
            continue
        dist = metadata.distribution(current)
        found[key] = dist.version
        for line in dist.requires or []:
            requirement = Requirement(line)
            markers = [{"extra": e} for e in current_extras] or [{"extra": ""}]
            if requirement.marker is None or any(requirement.marker.evaluate(m) for m in markers):
                pending.append((requirement.name, tuple(requirement.extras)))
    return found


def main() -> None:
    versions = closure(PROJECT, EXTRAS)
    versions.pop(canonicalize_name(PROJECT))
    # The public version: torch's "+cpu" build comes from this machine's disk (install.sh), and
    # "==2.13.0" accepts it.
    lines = [f"{name}=={version.split('+')[0]}" for name, version in sorted(versions.items())]
    header = "# Written by scripts/lock_versions.py: the versions the suite passed with. Used by install.sh.\n"
    OUT.write_text(header + "\n".join(lines) + "\n")
    print(f"{OUT.name}: {len(lines)} packages")


if __name__ == "__main__":
    main()
