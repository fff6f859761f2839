"""constraints.txt (scripts/lock_versions.py) pins every library the project and its tests need, at
versions its own requirements accept: a dependency added without a lock, or a lock that contradicts
pyproject.toml, would install something the suite never ran with."""

from __future__ import annotations

import importlib.metadata as metadata
from pathlib import Path

from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

ROOT = Path(__file__).resolve().parent.parent


def _locked() -> dict[str, Version]:
    pins = {}
    for line in (ROOT / "constraints.txt").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            requirement = Requirement(line)
            (specifier,) = requirement.specifier
            assert specifier.operator == "==", line
            pins[canonicalize_name(requirement.name)] = Version(specifier.version)
    return pins


def test_every_requirement_is_locked_at_a_version_it_accepts():
    requirements = metadata.requires("robot-adaptations")  # pyproject.toml's, extras included, as installed
    assert requirements and any("extra ==" in r for r in requirements)
    locked = _locked()
    for line in requirements:
        requirement = Requirement(line)
        name = canonicalize_name(requirement.name)
        assert name in locked, f"{requirement.name} is not in constraints.txt (python scripts/lock_versions.py)"
        assert requirement.specifier.contains(locked[name], prereleases=True), (line, locked[name])


def test_the_install_script_uses_the_lock():
    assert "-c constraints.txt" in (ROOT / "scripts" / "install.sh").read_text()
