"""Design spaces: the one bridge from a normalised design action to physical parameters.

A design action is a vector in [-1, 1]^d (d per space). `decode` maps it linearly onto the
parameter ranges of `learn.design_params` and returns the space's frozen parameter dataclass, in
metres; `encode` is its inverse. A space also says where a learned design starts
(`initial_action`, `initial_spread`). `get_design_space` looks a space up by name.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from learn.design_params import (
    ICOSPHERE_HALF_WIDTH,
    ChainParams,
    DesignError,
    HandleParams,
    MeshAxesParams,
    MeshParams,
    NoneParams,
    Params,
    PrimitiveParams,
)


@dataclass(frozen=True)
class DecodeResult:
    """What `decode` made of an action: the parameters and which entries had to be clipped."""

    params: Params
    action: np.ndarray  # (d,) the clipped action actually used
    clipped_indices: tuple[int, ...]


class DesignSpace:
    """A named design space of dimension `dim`; subclasses map actions to their parameters."""

    name: ClassVar[str]
    dim: ClassVar[int]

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

    def _decode(self, a: np.ndarray) -> Params:
        raise NotImplementedError

    def _encode(self, params) -> list[float]:
        raise NotImplementedError


class NoneSpace(DesignSpace):
    name = "none"
    dim = 0

    def _decode(self, a):
        return NoneParams()

    def _encode(self, params):
        return []


class PrimitiveSpace(DesignSpace):
    """a[0] < 0 picks the cylinder, a[0] >= 0 the cuboid; a[1] the width, a[2] the length."""

    name = "primitive"
    dim = 3

    def _decode(self, a):
        shape = "cylinder" if a[0] < 0 else "cuboid"
        return PrimitiveParams(
            shape=shape,
            width_m=PrimitiveParams.WIDTH_M.decode(a[1]),
            length_m=PrimitiveParams.LENGTH_M.decode(a[2]),
        )

    def _encode(self, params):
        return [
            -0.5 if params.shape == "cylinder" else 0.5,
            PrimitiveParams.WIDTH_M.encode(params.width_m),
            PrimitiveParams.LENGTH_M.encode(params.length_m),
        ]


class HandleSpace(DesignSpace):
    name = "handle"
    dim = 2

    def _decode(self, a):
        return HandleParams(
            r_major_m=HandleParams.R_MAJOR_M.decode(a[0]),
            r_minor_m=HandleParams.R_MINOR_M.decode(a[1]),
        )

    def _encode(self, params):
        return [HandleParams.R_MAJOR_M.encode(params.r_major_m), HandleParams.R_MINOR_M.encode(params.r_minor_m)]


class MeshSpace(DesignSpace):
    """a[0:36] are the 12 x 3 vertex deltas (row-major), a[36] the scale.

    A learned mesh starts as the undeformed icosphere INITIAL_WIDTH_M across, not at the centre of the
    scale's range: that one is 64 mm across, too wide for the Panda's 80 mm opening to close on
    reliably, and a policy that cannot grasp it never tells the design which way to go
    (docs/notes/mesh-designs.md). Its spread starts smaller than the simple spaces': with one spread for
    all 37 entries the sampled part's size varies by 29 % (a unit of the scale entry is 22.5 mm on a
    23.5 mm start) and every vertex by 10 % of the radius, episode to episode; the spread factors make
    it 14 % and 3 %, about the 15-20 % by which the primitive's and the handle's sizes vary at their
    start.
    """

    name = "mesh"
    dim = 37
    INITIAL_WIDTH_M: ClassVar[float] = 0.040
    OFFSET_SPREAD: ClassVar[float] = 1.0 / 3.0
    SCALE_SPREAD: ClassVar[float] = 0.5

    def initial_action(self):
        action = np.zeros(self.dim)
        action[36] = MeshParams.SCALE_M.encode(self.INITIAL_WIDTH_M / (2.0 * ICOSPHERE_HALF_WIDTH))
        return action

    def initial_spread(self):
        return np.concatenate([np.full(36, self.OFFSET_SPREAD), [self.SCALE_SPREAD]])

    def _decode(self, a):
        deltas = np.array([MeshParams.DELTA.decode(x) for x in a[:36]]).reshape(12, 3)
        return MeshParams(
            deltas=tuple(tuple(float(v) for v in row) for row in deltas),
            scale_m=MeshParams.SCALE_M.decode(a[36]),
        )

    def _encode(self, params):
        deltas = np.asarray(params.deltas, dtype=float).reshape(-1)
        return [MeshParams.DELTA.encode(x) for x in deltas] + [MeshParams.SCALE_M.encode(params.scale_m)]


class MeshAxesSpace(DesignSpace):
    """a[0:36] are the 12 x 3 vertex deltas (row-major, as `MeshSpace`), a[36:39] the scales along x, y, z.

    Starts, like `MeshSpace`, as the undeformed icosphere INITIAL_WIDTH_M across, its spread set the
    same way (a unit of a scale entry is 35 mm here: a factor of 1/3 makes the 15 % of `MeshSpace`).
    """

    name = "mesh_axes"
    dim = 39
    INITIAL_WIDTH_M: ClassVar[float] = MeshSpace.INITIAL_WIDTH_M
    SCALE_SPREAD: ClassVar[float] = 1.0 / 3.0

    def initial_action(self):
        action = np.zeros(self.dim)
        action[36:] = MeshAxesParams.SCALE_AXIS_M.encode(self.INITIAL_WIDTH_M / (2.0 * ICOSPHERE_HALF_WIDTH))
        return action

    def initial_spread(self):
        return np.concatenate([np.full(36, MeshSpace.OFFSET_SPREAD), np.full(3, self.SCALE_SPREAD)])

    def _decode(self, a):
        deltas = np.array([MeshAxesParams.DELTA.decode(x) for x in a[:36]]).reshape(12, 3)
        return MeshAxesParams(
            deltas=tuple(tuple(float(v) for v in row) for row in deltas),
            scale_xyz_m=tuple(MeshAxesParams.SCALE_AXIS_M.decode(x) for x in a[36:39]),
        )

    def _encode(self, params):
        deltas = np.asarray(params.deltas, dtype=float).reshape(-1)
        return ([MeshAxesParams.DELTA.encode(x) for x in deltas]
                + [MeshAxesParams.SCALE_AXIS_M.encode(v) for v in params.scale_xyz_m])


class ChainSpace(DesignSpace):
    """a[0], a[1]: the first sphere's x and radius; a[2 + 3 (i - 1) : 5 + 3 (i - 1)]: sphere i's (x, z, r).

    The centre of [-1, 1]^d is a tapered post (every sphere but the first at x = 0, 40 mm up): a
    knob. A learned chain starts instead as an arch like the handle's (`initial_action`: the
    spheres on a half circle of INITIAL_ARCH_R_M about the site's origin, both ends on the site),
    the shape that hooks the box lid. Positions start with a third of the design Gaussian's spread
    (7 mm along x, 4 mm in height, about 15 % of the arch as the handle's size varies at its
    start), radii with all of it (1.2 mm).
    """

    name = "chain"
    dim = 2 + 3 * (ChainParams.N_SPHERES - 1)
    INITIAL_ARCH_R_M: ClassVar[float] = 0.045
    INITIAL_FIRST_R_M: ClassVar[float] = 0.010
    INITIAL_R_M: ClassVar[float] = 0.008
    POSITION_SPREAD: ClassVar[float] = 1.0 / 3.0

    def initial_action(self):
        angles = np.linspace(np.pi, 0.0, ChainParams.N_SPHERES)
        rows = [(self.INITIAL_ARCH_R_M * np.cos(a), self.INITIAL_ARCH_R_M * np.sin(a), self.INITIAL_R_M)
                for a in angles]
        rows[0] = (rows[0][0], 0.0, self.INITIAL_FIRST_R_M)
        rows[-1] = (rows[-1][0], 0.0, self.INITIAL_R_M)  # sin(0) exactly: the far end rests on the site
        return np.asarray(self._encode(ChainParams(spheres_xzr_m=tuple(rows))))

    def initial_spread(self):
        position, radius = self.POSITION_SPREAD, 1.0
        return np.array([position, radius] + [position, position, radius] * (ChainParams.N_SPHERES - 1))

    def _decode(self, a):
        rows = [(ChainParams.X_M.decode(a[0]), 0.0, ChainParams.R_FIRST_M.decode(a[1]))]
        for x, z, r in a[2:].reshape(-1, 3):
            rows.append((ChainParams.X_M.decode(x), ChainParams.Z_M.decode(z), ChainParams.RADIUS_M.decode(r)))
        return ChainParams(spheres_xzr_m=tuple(rows))

    def _encode(self, params):
        (x0, _, r0), *rest = params.spheres_xzr_m
        action = [ChainParams.X_M.encode(x0), ChainParams.R_FIRST_M.encode(r0)]
        for x, z, r in rest:
            action += [ChainParams.X_M.encode(x), ChainParams.Z_M.encode(z), ChainParams.RADIUS_M.encode(r)]
        return action


DESIGN_SPACES: dict[str, DesignSpace] = {
    s.name: s for s in (NoneSpace(), PrimitiveSpace(), HandleSpace(), MeshSpace(), MeshAxesSpace(), ChainSpace())
}


def get_design_space(name: str) -> DesignSpace:
    try:
        return DESIGN_SPACES[name]
    except KeyError:
        raise DesignError(f"unknown design space {name!r}; choose one of {sorted(DESIGN_SPACES)}") from None
