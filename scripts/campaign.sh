#!/usr/bin/env bash
# The experiment campaign (issue 8): the core grid, the print-aware runs (issue 10), the other
# baselines, figure 4's low friction and figure 3's other design spaces, all into results/campaign,
# resumable (run it again after a stop; finished runs are skipped, a killed one resumes from its
# checkpoint). Then the Barrett bucket's lower-learning-rate runs, the figures and docs/RESULTS.md.
set -euo pipefail
cd "$(dirname "$0")/.."
for spec in campaign_core print_budget print_budget_soft print_aware print_aware_light campaign_baselines campaign_low_friction \
            campaign_spaces; do
  learn sweep "sweeps/$spec.toml" --out results/campaign "$@"
done
# The Barrett bucket's demonstration start at a lower actor learning rate: its [ppo] table does not
# show in run names, so it has a results folder of its own.
learn sweep sweeps/barrett_demo_lr.toml --out results/barrett_lr "$@"
learn report results/campaign results/barrett_lr --out docs/
