"""The `learn` command line (`learn.cli.main.main`); its commands import what they run in their bodies."""
