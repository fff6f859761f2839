"""Policies and checkpoints as torch files that hold tensors and plain data only.

Run folders are made to be shared (printouts/ ships runs with their policies), so a torch file is
untrusted input. It is read with `torch.load(weights_only=True)`, which rebuilds tensors, numbers,
strings, bytes, lists, tuples and dicts, and refuses anything else (a pickle that would run code)
without running it. Checkpoints written before this module stored numpy's RNG state as an array:
numpy's array and dtype constructors, which build data and run nothing, are allowed for those.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from learn.common.atomic_files import replace_into

_OLD_NUMPY_STATE = [np._core.multiarray._reconstruct, np.ndarray, np.dtype, type(np.dtype(np.uint32))]


def save_torch(path: Path, payload: dict) -> Path:
    """Write `payload` (tensors and plain data) to `path` atomically."""
    return replace_into(Path(path), lambda tmp: torch.save(payload, tmp))


def load_torch(path: Path, keys: tuple[str, ...], error: type[Exception]) -> dict:
    """The dict in the torch file `path`, which must hold `keys`; `error` for a file that is missing,
    corrupt, not ours, or holds anything but tensors and plain data (refused unread)."""
    path = Path(path)
    try:
        with torch.serialization.safe_globals(_OLD_NUMPY_STATE):
            payload = torch.load(path, weights_only=True, map_location="cpu")
    except FileNotFoundError:
        raise error(f"{path} is missing") from None
    except Exception as exc:  # pickle.UnpicklingError for code or foreign objects, assorted others for a corrupt file
        if "Weights only load failed" in str(exc) or "Unsupported global" in str(exc):
            raise error(f"{path} holds more than tensors and plain data (it could run code), so it is not "
                        "opened: it is not a policy or checkpoint written by this project") from None
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise error(f"{path} cannot be loaded: {reason}") from None
    if not isinstance(payload, dict) or not set(keys) <= set(payload):
        raise error(f"{path} is not a file of this project (it lacks {list(keys)})")
    return payload


def numpy_rng_state() -> dict:
    """numpy's global RNG state as plain data (the key as an int64 tensor)."""
    state = np.random.get_state(legacy=False)
    return {"bit_generator": state["bit_generator"], "key": torch.from_numpy(state["state"]["key"].astype(np.int64)),
            "pos": int(state["state"]["pos"]), "has_gauss": int(state["has_gauss"]), "gauss": float(state["gauss"])}


def set_numpy_rng_state(state) -> None:
    """Restore what `numpy_rng_state` returned (or the legacy tuple of older checkpoints)."""
    if isinstance(state, dict):
        key = state["key"].numpy().astype(np.uint32) if isinstance(state["key"], torch.Tensor) else state["key"]
        state = {"bit_generator": state["bit_generator"], "state": {"key": key, "pos": state["pos"]},
                 "has_gauss": state["has_gauss"], "gauss": state["gauss"]}
    np.random.set_state(state)
