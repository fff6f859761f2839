"""Design spaces: the one bridge from a normalised design action to physical parameters, and the
registry of the spaces.

A design action is a vector in [-1, 1]^d (d per space). A space (`DesignSpace`, the protocol in
`learn.design.spaces.base`) decodes it linearly onto the parameter ranges of `learn.design.params`
into its frozen parameter dataclass, in metres, and says everything else the code needs of that
space: its simulated body, its mount, where a demonstration holds it, how it is priced. One module
per space; `DESIGN_SPACES` maps each name to its space, `get_design_space` looks one up by name and
`space_of` finds the space of a set of parameters. A new space is its module and one entry in
`DESIGN_SPACES` (and, for a body `fab.cad` builds other than from the simulated mesh, one in
`fab.bodies.BODY_TYPES`).
"""

from __future__ import annotations

from learn.design import params as design_params
from learn.design.params import DesignError, Params
from learn.design.spaces.base import DecodeResult, DesignSpace, MountKind
from learn.design.spaces.chain import ChainSpace
from learn.design.spaces.handle import HandleSpace
from learn.design.spaces.mesh import HullSpace, MeshSpace
from learn.design.spaces.mesh_axes import MeshAxesSpace
from learn.design.spaces.none import NoneSpace
from learn.design.spaces.primitive import PrimitiveSpace

DESIGN_SPACES: dict[str, DesignSpace] = {
    s.name: s for s in (NoneSpace(), PrimitiveSpace(), HandleSpace(), MeshSpace(), MeshAxesSpace(), ChainSpace())
}


def get_design_space(name: str) -> DesignSpace:
    try:
        return DESIGN_SPACES[name]
    except KeyError:
        raise DesignError(f"unknown design space {name!r}; choose one of {sorted(DESIGN_SPACES)}") from None


def space_of(params: Params) -> DesignSpace:
    """The design space that `params` belong to (by their `space` name)."""
    return get_design_space(params.space)


def params_from_json(data: dict) -> Params:
    """Parameters of any registered space from their JSON form (`learn.design.params.params_to_json`,
    the "params" of a design.json), validated; an unknown space or key is refused."""
    return design_params.params_from_json(data, {name: space.params_type for name, space in DESIGN_SPACES.items()})


__all__ = ["DESIGN_SPACES", "ChainSpace", "DecodeResult", "DesignSpace", "HandleSpace", "HullSpace", "MeshAxesSpace",
           "MeshSpace", "MountKind", "NoneSpace", "PrimitiveSpace", "get_design_space", "params_from_json", "space_of"]
