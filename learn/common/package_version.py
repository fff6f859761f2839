"""The installed version of the project (pyproject.toml's), which `learn --version` and `fab --version` print."""

from __future__ import annotations

from importlib import metadata

DISTRIBUTION = "robot-adaptations"


def package_version() -> str:
    """The version of the installed distribution; a checkout used without installing says so."""
    try:
        return metadata.version(DISTRIBUTION)
    except metadata.PackageNotFoundError:
        return "unknown (not installed: pip install -e .)"
