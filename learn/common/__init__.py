"""Small helpers every layer may use: atomic files, JSON and torch files, seeds, progress bars, Ctrl-C."""
