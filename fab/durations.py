"""How fab writes a duration for a person: "1 h 19 min" (print times in README.md and on the
assembly page). Seconds in, whole minutes out: a print estimate is not better than a minute."""

from __future__ import annotations


def format_duration(seconds: float) -> str:
    """`seconds` as "<h> h <mm> min", rounded to the minute."""
    minutes = int(round(seconds / 60))
    return f"{minutes // 60} h {minutes % 60:02d} min"
