"""The one protocol of a design space: everything the code asks of a space, in one abstract class.

A space maps a normalised design action in [-1, 1]^d onto its frozen parameter dataclass
(`decode`, `encode`; `learn.design.params`, metres) and says, for those parameters:
- the simulated body: `build_mesh` (a watertight mesh, also the printed surface) and
  `collision_parts` (convex pieces whose union is the body), in the attachment frame of a site kind;
- how it is mounted: `mount` (what the fabrication stage adds: a neck under the body, the loops it
  closes), `face_footprint` and `mount_problem` (the design step's mount and wall rules,
  `learn.design.mountability`);
- where a scripted demonstration holds it (`grasp_offset_m`) and which fitted print-cost model prices
  it (`print_cost_model`, `learn.design.print_cost`).

`learn.design.geometry.build_mesh`, `learn.design.mountability.mount_problem` and the other entry points ask the
space of the parameters (`learn.design.spaces.space_of`) and never test the parameters' type. Metres
and the attachment frame of `learn.design.params` throughout.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from learn.design.mountability import FACE_MOUNT, FaceMountDims, Footprint, MountabilityError, flange_problem
from learn.design.params import DesignError, Params

if TYPE_CHECKING:
    import trimesh

    from learn.design.geometry import ConvexPart
    from learn.objects.catalogue import Site


@dataclass(frozen=True)
class DecodeResult:
    """What `decode` made of an action: the parameters and which entries had to be clipped."""

    params: Params
    action: np.ndarray  # (d,) the clipped action actually used
    clipped_indices: tuple[int, ...]


@dataclass(frozen=True)
class MountKind:
    """How the fabrication stage fixes a space's body to its site (`fab.cad`), beyond a flange on a face
    and a sleeve split on y = 0 around a rod, which every body gets."""

    neck: bool = False
    """on a face the body may touch it at a point or an edge only: a neck fuses it to the flange"""
    arch_loops: int = 0
    """loops the body closes with the flange on a face (a handle's arch: one)"""
    counts_loops: bool = False
    """the body may close loops on itself and through the flange, counted on the solid (a chain)"""


class DesignSpace(abc.ABC):
    """A named design space of dimension `dim` whose actions decode to `params_type`."""

    name: ClassVar[str]
    dim: ClassVar[int]
    params_type: ClassVar[type]
    has_body: ClassVar[bool] = True
    """False for the space without an adaptation (nothing to simulate, mount or print)"""
    mount: ClassVar[MountKind] = MountKind()
    print_cost_model: ClassVar[str | None] = None
    """the space whose fitted print-cost model prices this one's designs (None: its own)"""

    def decode(self, action) -> DecodeResult:
        """Map a normalised action to parameters. NaN is refused; values outside [-1, 1] are clipped."""
        a = np.asarray(action, dtype=float).reshape(-1)
        if a.shape != (self.dim,):
            raise DesignError(f"the {self.name} design space takes {self.dim} values, got {a.size}")
        if not np.all(np.isfinite(a)):
            raise DesignError(f"design action contains NaN or infinite values: {a.tolist()}")
        clipped = tuple(int(i) for i in np.flatnonzero(np.abs(a) > 1.0))
        a = np.clip(a, -1.0, 1.0)
        params = self._decode(a)
        params.validate()
        return DecodeResult(params=params, action=a, clipped_indices=clipped)

    def encode(self, params: Params) -> np.ndarray:
        """The action in [-1, 1]^d that decodes to `params` (after validating them)."""
        if params.space != self.name:
            raise DesignError(f"{type(params).__name__} does not belong to the {self.name} design space")
        params.validate()
        return np.asarray(self._encode(params), dtype=float)

    def default(self) -> Params:
        return self.decode(np.zeros(self.dim)).params

    def initial_action(self) -> np.ndarray:
        """(d,) where a learned design starts (the design Gaussian's initial mean): the centre of
        [-1, 1]^d unless the space's centre is a poor start (see `MeshSpace`)."""
        return np.zeros(self.dim)

    def initial_spread(self) -> np.ndarray:
        """(d,) factors on the design Gaussian's initial standard deviation, per entry (ones unless
        the entries differ in how much one unit changes the part, see `MeshSpace`)."""
        return np.ones(self.dim)

    @abc.abstractmethod
    def _decode(self, a: np.ndarray) -> Params:
        """Parameters of a clipped action `a` (d,)."""

    @abc.abstractmethod
    def _encode(self, params) -> list[float]:
        """The d action entries of valid parameters."""

    @abc.abstractmethod
    def build_mesh(self, params, site_kind: str) -> trimesh.Trimesh | None:
        """The body as a watertight mesh (metres), or None without one (`learn.design.geometry.build_mesh`)."""

    @abc.abstractmethod
    def collision_parts(self, params, site_kind: str) -> list[ConvexPart]:
        """Convex pieces whose union is the body (`learn.design.geometry.collision_parts`)."""

    @abc.abstractmethod
    def grasp_offset_m(self, params, site_kind: str) -> float:
        """How far along the site normal a scripted demonstration holds the body (metres)."""

    def face_footprint(self, params, dims: FaceMountDims = FACE_MOUNT) -> Footprint:
        """Where the body standing on a face meets the flange (`learn.design.mountability.face_footprint`)."""
        raise MountabilityError(f"no footprint for {type(params).__name__} on a face")

    def mount_problem(self, params, site: Site, dims: FaceMountDims = FACE_MOUNT) -> str | None:
        """Why the fabrication stage could not mount or print `params` at `site`, or None: on a face,
        a flange that does not lie on it; a rod takes every body."""
        if site.kind != "face":
            return None
        return flange_problem(self.face_footprint(params, dims), site, dims)
