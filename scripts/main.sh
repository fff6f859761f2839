#!/usr/bin/env bash
# Set up, then run the main job on a small default: a scripted Panda episode on the box with a
# handle adaptation, and renders of the scene, written to printouts/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install.sh
learn demo --task box --episodes 2 --out printouts/box_demo.png
learn render --task box --hand panda --design handle --params '[0.0, 0.0]' --out printouts/box_handle.png
