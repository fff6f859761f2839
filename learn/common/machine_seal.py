"""A seal on data that only this machine can make: an HMAC-SHA256 under a key kept outside every run folder.

CMA-ES checkpoints hold the optimiser as a pickle (the `cma` package's object has no plain-data form
that resumes it exactly), and a pickle can run code when it is read. So such a checkpoint is sealed
when it is written and unpickled only when its seal checks out: it is resumed only on the machine
(and by the user) that wrote it, never from a folder someone else made. The key is 32 random bytes in
`$ROBOT_ADAPTATIONS_STATE` (default `~/.local/state/robot-adaptations/`), made on first use.
"""

from __future__ import annotations

import hashlib
import hmac
import os
import secrets
from pathlib import Path

KEY_FILE = "seal.key"


def key_path() -> Path:
    root = os.environ.get("ROBOT_ADAPTATIONS_STATE") or Path.home() / ".local" / "state" / "robot-adaptations"
    return Path(root) / KEY_FILE


def _key() -> bytes:
    path = key_path()
    if not path.is_file():
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{KEY_FILE}.tmp{os.getpid()}")
        tmp.write_bytes(secrets.token_bytes(32))
        tmp.chmod(0o600)
        try:
            os.link(tmp, path)  # fails if another process made the key first: then its key is the key
        except FileExistsError:
            pass
        finally:
            tmp.unlink(missing_ok=True)
    return path.read_bytes()


def seal(data: bytes) -> str:
    """The seal of `data` (hex)."""
    return hmac.new(_key(), data, hashlib.sha256).hexdigest()


def is_sealed(data: bytes, tag) -> bool:
    """Was `tag` made by `seal(data)` on this machine?"""
    return isinstance(tag, str) and hmac.compare_digest(seal(data), tag)
