"""Typed exceptions of the fabrication stage; only `fab.cli` turns them into messages and exit codes."""

from __future__ import annotations

import learn.design.mesh_file


class FabError(Exception):
    """Base class: anything that stops a part from being built, checked, exported or sliced."""


class CadError(FabError):
    """A builder produced an invalid solid (manifold status, empty, wrong genus, several shells)."""


class MountError(CadError):
    """The mount does not fit the attachment site (flange too large, no room for pins)."""


class PrintabilityError(FabError):
    """A part failed a printability check; `report` holds every check that was measured."""

    def __init__(self, message: str, report=None):
        super().__init__(message)
        self.report = report


class MeshFileError(FabError, learn.design.mesh_file.MeshFileError):
    """An STL that cannot be read as a triangle mesh (`fab check`): fab's kind of learn's mesh error."""


class SlicerError(FabError):
    """PrusaSlicer is missing, failed, or wrote G-code without the expected estimates."""


class ExportError(FabError):
    """The output folder cannot be written."""
