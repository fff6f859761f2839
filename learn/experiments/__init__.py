"""Sweeps and what is made of their results: specs, cells, backends, summaries, claims, figures, reports."""
