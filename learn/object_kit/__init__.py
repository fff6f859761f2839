"""Bringing your own object: a new object folder, where its part goes, and the checks of a folder."""
