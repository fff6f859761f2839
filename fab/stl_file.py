"""Why a file is not an STL: the message `fab check` gives instead of the parser's.

trimesh's STL reader answers a file it cannot read with whatever broke inside it (a KeyError
'vertices' for a text file, for a truncated one, for random bytes): no help to the person holding the
file. `stl_problem` looks at the bytes as the STL format defines them and names what is wrong:

- binary: an 80-byte header, a little-endian uint32 triangle count n, then 50 bytes per triangle
  (normal and three vertices as 12 float32, a 2-byte attribute): exactly 84 + 50 n bytes;
- ASCII: `solid <name>`, then per triangle `facet normal nx ny nz`, `outer loop`, three
  `vertex x y z`, `endloop`, `endfacet`, and `endsolid`.

Units are not part of the format (the file holds bare numbers); `looks_like_metres` is the test for
the common mix-up, a part in metres that a printer would read as millimetres.
"""

from __future__ import annotations

import struct

import numpy as np

BINARY_HEADER_BYTES, BINARY_TRIANGLE_BYTES = 80, 50
METRES_IF_ALL_EXTENTS_BELOW = 1.0  # a part under 1 unit in every direction is no millimetre part


def stl_problem(data: bytes) -> str | None:
    """What keeps `data` from being an STL, in a sentence; None if its structure is that of one."""
    if not data:
        return "the file is empty"
    if _looks_like_text(data):
        return _ascii_problem(data.decode("utf-8", errors="replace"))
    return _binary_problem(data)


def looks_like_metres(extents: np.ndarray) -> bool:
    """Do the mesh's extents (3,) read as metres: every one below 1 (a part under 1 mm in every
    direction cannot be printed; one in metres, read as millimetres, is that)?"""
    return bool(np.all(np.asarray(extents, float) < METRES_IF_ALL_EXTENTS_BELOW))


def _looks_like_text(data: bytes) -> bool:
    # Binary STL headers may begin with "solid" too (some exporters write it): the size decides first.
    if _binary_size_matches(data):
        return False
    head = data[:512]
    return b"\0" not in head and all(b >= 9 for b in head)


def _binary_size_matches(data: bytes) -> bool:
    if len(data) < BINARY_HEADER_BYTES + 4:
        return False
    (count,) = struct.unpack_from("<I", data, BINARY_HEADER_BYTES)
    return len(data) == BINARY_HEADER_BYTES + 4 + BINARY_TRIANGLE_BYTES * count


def _binary_problem(data: bytes) -> str | None:
    if len(data) < BINARY_HEADER_BYTES + 4:
        return (f"{len(data)} bytes of binary data: a binary STL starts with an 80-byte header and a 4-byte "
                "triangle count")
    (count,) = struct.unpack_from("<I", data, BINARY_HEADER_BYTES)
    expected = BINARY_HEADER_BYTES + 4 + BINARY_TRIANGLE_BYTES * count
    if len(data) != expected:
        return (f"not a binary STL: its header counts {count} triangles, which take {expected} bytes, but the "
                f"file has {len(data)} (truncated, or another format)")
    if count == 0:
        return "a binary STL with no triangles"
    return None


def _ascii_problem(text: str) -> str | None:
    lines = [(n, line.split()) for n, line in enumerate(text.splitlines(), start=1) if line.strip()]
    if not lines or lines[0][1][0].lower() != "solid":
        first = text.strip().splitlines()[0][:60] if text.strip() else ""
        return f"text, but not an ASCII STL: that starts with 'solid', this with {first!r}"
    expected = ("facet", "outer", "vertex", "vertex", "vertex", "endloop", "endfacet")
    at, facets = 0, 0
    for number, words in lines[1:]:
        keyword = words[0].lower()
        if at == 0 and keyword == "endsolid":
            return None if facets else "an ASCII STL with no triangles"
        if keyword != expected[at]:
            return f"line {number}: expected '{expected[at]}', found {' '.join(words)[:60]!r}"
        if keyword == "vertex" and not _are_numbers(words[1:], 3):
            return f"line {number}: a vertex needs three numbers, found {' '.join(words)[:60]!r}"
        at = (at + 1) % len(expected)
        facets += at == 0
    return f"the file ends inside triangle {facets + 1} (expected '{expected[at]}')" if at else \
        "the file ends without 'endsolid' (truncated?)"


def _are_numbers(words: list[str], n: int) -> bool:
    if len(words) != n:
        return False
    try:
        values = [float(w) for w in words]
    except ValueError:
        return False
    return all(np.isfinite(values))
