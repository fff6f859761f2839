#!/usr/bin/env bash
# Installs everything the project and its tests need on a fresh Debian machine (run as root).
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v admesh >/dev/null || ! command -v prusa-slicer >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq admesh prusa-slicer >/dev/null
fi
# The CPU build of torch from this machine's disk first: a looser requirement pulls a CUDA build.
python -m pip install -q torch==2.13.0
# The versions the suite passed with (constraints.txt, scripts/lock_versions.py), not the newest of the day.
python -m pip install -q -c constraints.txt -e ".[test]"
