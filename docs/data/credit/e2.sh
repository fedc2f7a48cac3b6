#!/usr/bin/env bash
# E2 again (docs/results.md §5, "The bootstrapped critic"): one learner at the dts given, on root seed $SEED (never tuned
# on), $TRIALS trials per point, capped at $CAP epochs, one sweep folder per (label, dt) so each
# dt's wall time is its own. LABEL names the folder (trials.csv's algo column stays the preset's
# name, so that the critic-on and critic-off runs of one preset share their trial seeds).
# Usage: CAC=build/apps/cac OUT=/tmp/credit/e2 LABEL=cac-boot ALGO=cac-ct-long \
#        SETS="agent.tau_c=2 agent.critic.bootstrap_lambda=0.9" DTS="0.01 0.0025" e2.sh
set -euo pipefail
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/credit/e2}
TRIALS=${TRIALS:-100}
SEED=${SEED:-73}
CAP=${CAP:-10000}
DTS=${DTS:-"0.01 0.0025"}
sets=()
for kv in ${SETS:-}; do sets+=(--set "$kv"); done
for dt in $DTS; do
  dir="$OUT/$LABEL-dt$dt"
  [ -f "$dir/done" ] && continue
  resume=()
  [ -f "$dir/sweep.json" ] && resume=(--resume)  # an interrupted sweep continues
  start=$(date +%s)
  nice -n 10 "$CAC" sweep --task long --algos "$ALGO" --dts "$dt" --trials "$TRIALS" \
    --seed "$SEED" --max-epochs "$CAP" --threads 2 --quiet --out "$dir" "${resume[@]}" "${sets[@]}" >/dev/null
  echo "$LABEL dt $dt: $TRIALS trials, seed $SEED, cap $CAP: $(($(date +%s) - start)) s wall" |
    tee -a "$OUT/walls.txt"
  touch "$dir/done"
done
