"""The one way this project reads a JSON file it did not just build: the caller's typed error, naming
the file and what is wrong with it (missing, unreadable, not UTF-8, not JSON), never a traceback."""

from __future__ import annotations

import json
from pathlib import Path


def read_json(path: Path, error: type[Exception], what: str = "valid JSON"):
    """The parsed content of `path`, or `error` with a message such as "<path> is not <what>: ..."."""
    path = Path(path)
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except UnicodeDecodeError:
        raise error(f"{path} is not UTF-8 text, so not {what}") from None
    except (OSError, json.JSONDecodeError) as exc:
        raise error(f"{path} is not {what}: {exc}") from None
