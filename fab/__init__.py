"""Fabrication: learned designs to printable parts, checks, STLs, URDFs, verification, slicing."""

import learn  # noqa: F401  (first: it caps numpy's CPU kernels before numpy is imported, see learn/__init__.py)
