#!/usr/bin/env bash
# E2 again at dt 0.005 grown from 40 to 100 trials per learner (docs/results.md §5, "The
# bootstrapped critic"): the stored 40 trials are the first 40 of the larger sweep (trial seeds do
# not depend on --trials), so each learner's folder is seeded with them and `--resume --trials
# 100` runs only trials 40-99. Trial 0 is rerun first as a check that this build reproduces the
# stored rows. Low priority: nice 19, one thread. Writes e2-LABEL-dt0.005-n100-trials.csv here.
# Usage: CAC=build/apps/cac OUT=/tmp/credit/e2-grow docs/data/credit/e2-grow.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/credit/e2-grow}
DT=0.005
B2="agent.tau_c=2 agent.critic.bootstrap_lambda=0.9"
B05="agent.tau_c=0.5 agent.critic.bootstrap_lambda=0.5"
mkdir -p "$OUT"
grow() {  # grow LABEL ALGO SETS
  local label=$1 algo=$2 dir="$OUT/$1-dt$DT" sets=()
  for kv in $3; do sets+=(--set "$kv"); done
  local stored="$here/e2-$label-dt$DT-trials.csv" final="$here/e2-$label-dt$DT-n100-trials.csv"
  [ -f "$final" ] && return 0
  local base=(sweep --task long --algos "$algo" --dts "$DT" --seed 73 --max-epochs 10000
              --threads 1 --quiet --out "$dir" "${sets[@]}")
  if [ ! -f "$dir/sweep.json" ]; then
    nice -n 19 "$CAC" "${base[@]}" --trials 1 >/dev/null
    # This build's trial 0 must be the stored one (all columns but wall_s).
    cmp <(sed -n 2p "$dir/trials.csv" | cut -d, -f1-8,10) <(sed -n 2p "$stored" | cut -d, -f1-8,10)
    cp "$stored" "$dir/trials.csv"
  fi
  local start; start=$(date +%s)
  nice -n 19 "$CAC" "${base[@]}" --trials 100 --resume >/dev/null
  echo "$label dt $DT: trials 40-99, seed 73, cap 10000: $(($(date +%s) - start)) s wall, 1 thread" |
    tee -a "$here/e2-grow-walls.txt"
  cp "$dir/trials.csv" "$final"
}
grow pg pg-ct-long ""
grow twin-off cac-ct-long "agent.critic_kind=none"
grow cac-tc0.5-l0.5 cac-ct-long "$B05"
grow cac-tc2-l0.9 cac-ct-long "$B2"
