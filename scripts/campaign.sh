#!/usr/bin/env bash
# The experiment campaign: the core grid, the print-aware runs, the other baselines, figure 4's low
# friction and figure 3's other design spaces, all into results/campaign,
# resumable (run it again after a stop; finished runs are skipped, a killed one resumes from its
# checkpoint); last the Barrett bucket's lower-learning-rate runs, then the figures and docs/RESULTS.md.
set -euo pipefail
cd "$(dirname "$0")/.."
for spec in campaign_core print_budget print_budget_soft print_aware print_aware_light campaign_baselines campaign_low_friction \
            campaign_spaces barrett_demo_lr; do
  learn sweep "sweeps/$spec.toml" --out results/campaign "$@"
done
learn report results/campaign --out docs/
