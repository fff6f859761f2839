"""The run-folder contract: `runs/<name>/design.json`, written by training, read by `fab export`.

Schema (format "robot-adaptations/design@1"; every key required, no others):

    {"format": "robot-adaptations/design@1",
     "task": "box", "hand": "panda", "design_space": "handle",
     "action": [0.1, -0.3],                    # the learned normalised vector in [-1, 1]^d
     "params": {"space": "handle", "r_major_m": 0.05, "r_minor_m": 0.008},  # params_to_json, metres
     "attach_link": "lid", "attach_frame": {"xyz_m": [...], "rpy_rad": [...]},
     "site": {"kind": "face", "face_size_m": [0.2, 0.07]}}

The reader checks that `params` validate, that they are what `action` decodes to, and that the
attachment link, frame and site are the ones of the task's object today (a design exported onto a
changed object would not fit it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from learn.common.atomic_files import write_json_atomic
from learn.common.folder_files import path_inside
from learn.common.json_files import read_json
from learn.design.params import DesignError, Params, params_to_json
from learn.design.spaces import get_design_space, params_from_json
from learn.objects.catalogue import ObjectError, ObjectSpec, load_object

DESIGN_FORMAT = "robot-adaptations/design@1"
DESIGN_FILE = "design.json"
DESIGN_KEYS = frozenset(
    {"format", "task", "hand", "design_space", "action", "params", "attach_link", "attach_frame", "site"}
)
DECODE_REL_TOL = 1e-6


class DesignFileError(DesignError):
    """A run folder without a usable `design.json` (missing, malformed, inconsistent)."""


@dataclass(frozen=True)
class Design:
    """A validated design: what the policy chose and where it goes."""

    task: str
    """as `EnvConfig.task`: a built-in object's name or an object folder's path (`spec.name` names it)"""
    hand: str
    design_space: str
    action: tuple[float, ...]
    params: Params
    spec: ObjectSpec


def load_design(run_dir: Path) -> Design:
    """Read and validate `run_dir/design.json`; raises DesignFileError naming the problem."""
    if not Path(run_dir).is_dir():
        raise DesignFileError(f"run folder {run_dir} does not exist")
    path = path_inside(run_dir, DESIGN_FILE, DesignFileError)
    if not path.is_file():
        raise DesignFileError(f"{path} is missing: the run folder holds no learned design (yet)")
    data = read_json(path, DesignFileError)
    try:
        return design_from_json(data)
    except (DesignError, DesignFileError, ObjectError) as exc:
        raise DesignFileError(f"{path}: {exc}") from None


def design_from_json(data: dict) -> Design:
    if not isinstance(data, dict):
        raise DesignFileError("design must be a JSON object")
    missing, unknown = DESIGN_KEYS - set(data), set(data) - DESIGN_KEYS
    if missing or unknown:
        raise DesignFileError(f"design keys: missing {sorted(missing)}, unknown {sorted(unknown)}")
    if data["format"] != DESIGN_FORMAT:
        raise DesignFileError(f"format must be {DESIGN_FORMAT!r}, got {data['format']!r}")
    space = get_design_space(data["design_space"])
    params = params_from_json(data["params"])
    if params.space != space.name:
        raise DesignFileError(f"params are of space {params.space!r} but design_space is {space.name!r}")
    action = _finite_vector(data["action"], "action")
    decoded = space.decode(action).params
    if not _params_close(decoded, params):
        raise DesignFileError(f"params do not match what the action decodes to: {params_to_json(decoded)}")
    spec = load_object(str(data["task"]))
    _check_site_matches(data, spec)
    return Design(
        task=str(data["task"]),
        hand=str(data["hand"]),
        design_space=space.name,
        action=tuple(action),
        params=params,
        spec=spec,
    )


def design_to_json(task: str, hand: str, params: Params, action=None) -> dict:
    """The design.json content for `params` on `task` (the action defaults to `encode(params)`)."""
    space = get_design_space(params.space)
    spec = load_object(task)
    action = space.encode(params) if action is None else np.asarray(action, dtype=float)
    site = {"kind": spec.site.kind}
    if spec.site.face_size_m is not None:
        site["face_size_m"] = list(spec.site.face_size_m)
    if spec.site.rod_radius_m is not None:
        site["rod_radius_m"] = spec.site.rod_radius_m
    return {
        "format": DESIGN_FORMAT,
        "task": task,
        "hand": hand,
        "design_space": space.name,
        "action": [float(a) for a in action],
        "params": params_to_json(params),
        "attach_link": spec.attach_link,
        "attach_frame": {"xyz_m": list(spec.attach_xyz_m), "rpy_rad": list(spec.attach_rpy_rad)},
        "site": site,
    }


def write_design(run_dir: Path, task: str, hand: str, params: Params, action=None) -> Path:
    """Write `run_dir/design.json` atomically and return its path."""
    return write_json_atomic(Path(run_dir) / DESIGN_FILE, design_to_json(task, hand, params, action))


def _finite_vector(values, name: str) -> np.ndarray:
    try:
        array = np.asarray(values, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise DesignFileError(f"{name} must be a list of numbers, got {values!r}") from None
    if not np.all(np.isfinite(array)):
        raise DesignFileError(f"{name} contains NaN or infinite values: {array.tolist()}")
    return array


def _params_close(a: Params, b: Params) -> bool:
    ja, jb = params_to_json(a), params_to_json(b)
    for key, va in ja.items():
        vb = jb[key]
        if isinstance(va, str):
            if va != vb:
                return False
        elif not np.allclose(np.asarray(va, float), np.asarray(vb, float), rtol=DECODE_REL_TOL, atol=1e-9):
            return False
    return True


def _check_site_matches(data: dict, spec: ObjectSpec) -> None:
    if data["attach_link"] != spec.attach_link:
        raise DesignFileError(
            f"attach_link {data['attach_link']!r} is not the {spec.name} site {spec.attach_link!r}"
        )
    frame = data["attach_frame"]
    if not isinstance(frame, dict) or set(frame) != {"xyz_m", "rpy_rad"}:
        raise DesignFileError("attach_frame must be {'xyz_m': [3], 'rpy_rad': [3]}")
    for key, expected in (("xyz_m", spec.attach_xyz_m), ("rpy_rad", spec.attach_rpy_rad)):
        got = _finite_vector(frame[key], f"attach_frame.{key}")
        if got.shape != (3,) or not np.allclose(got, expected, atol=1e-6):
            raise DesignFileError(
                f"attach_frame.{key} {got.tolist()} differs from the {spec.name} object's {list(expected)}"
            )
    site = data["site"]
    if not isinstance(site, dict) or site.get("kind") != spec.site.kind:
        raise DesignFileError(f"site {site!r} is not the {spec.name} object's {spec.site.kind} site")
    if spec.site.kind == "face":
        got = _finite_vector(site.get("face_size_m", []), "site.face_size_m")
        if got.shape != (2,) or not np.allclose(got, spec.site.face_size_m, atol=1e-6):
            raise DesignFileError(
                f"site.face_size_m {got.tolist()} differs from {list(spec.site.face_size_m)}"
            )
    else:
        radius = site.get("rod_radius_m")
        if not isinstance(radius, (int, float)) or not math.isclose(
            radius, spec.site.rod_radius_m, abs_tol=1e-9
        ):
            raise DesignFileError(f"site.rod_radius_m {radius!r} differs from {spec.site.rod_radius_m}")
