#!/usr/bin/env bash
# Set up, then run the main job on a small default: train the Panda's drawer knob (design and
# control together under the default objective: at most 90 min and 20 g of PLA, three times the
# Franka Hand's load; 40k environment steps, a few minutes on 2 cores, the control started from 32
# scripted demonstrations), evaluate it, export the learned knob as a printable part for an Ender-3
# and slice it. Everything lands in runs/ and printouts/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install.sh
run=runs/drawer_primitive
if [ -d "$run" ]; then
  learn train --resume "$run"                    # a finished run resumes as a no-op
else
  learn train --task drawer --hand panda --design primitive --seed 0 --steps 40000 \
    --demo-episodes 32 --demo-noise 0.2 --demo-control-std 0.1 --demo-design-std 0.1 --out "$run"
fi
learn eval --run "$run" --episodes 20
rm -rf printouts/drawer_primitive                # exports are rebuilt from the run, never patched
fab export --run "$run" --out printouts/ --printer ender3
fab slice printouts/drawer_primitive --printer ender3
learn render --task drawer --hand panda --design primitive \
  --params "$(python -c 'import json; print(json.load(open("runs/drawer_primitive/design.json"))["action"])')" \
  --out printouts/drawer_primitive/scene.png
