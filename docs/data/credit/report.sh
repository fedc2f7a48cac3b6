#!/usr/bin/env bash
# Regenerates the tables of docs/results.md §5 "The bootstrapped critic" from the per-trial data
# in this folder: the tuning table (study-trials.csv), the failure mix (mix/), and E2 again
# (e2-*-trials.csv) with stats.py.
set -euo pipefail
cd "$(dirname "$0")"
/usr/bin/python3 ../ct/collect.py --rank median study-trials.csv > tuning-table.md
for base in cac-tc0.5-l0.5 cac-tc2-l0.9; do
  args=()
  for f in e2-*-trials.csv; do
    label=${f#e2-}; label=${label%-dt*}
    args+=("$label=$f")
  done
  /usr/bin/python3 stats.py --base "$base" "${args[@]}"
  echo
done
