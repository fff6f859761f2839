#!/usr/bin/env bash
# The experiment campaign (issue 8): the core grid, the priced runs (issue 10), the other baselines,
# all into results/campaign, resumable (run it again after
# a stop; finished runs are skipped, a killed one resumes from its checkpoint). Figures: learn plot.
set -euo pipefail
cd "$(dirname "$0")/.."
learn sweep sweeps/campaign_core.toml --out results/campaign "$@"
learn sweep sweeps/print_aware.toml --out results/campaign "$@"
learn sweep sweeps/print_aware_light.toml --out results/campaign "$@"
learn sweep sweeps/campaign_baselines.toml --out results/campaign "$@"
learn plot results/campaign
