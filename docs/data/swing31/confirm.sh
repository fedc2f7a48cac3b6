#!/usr/bin/env bash
# Issue 31, item 3: phase 1's pick carried to the swing-up against PG and the critic-off twins,
# on a root seed never tuned on (3421), cap 2,000 episodes (the goal's), dt 0.01, 20 trials;
# no setting was tuned on the swing-up for this: each learner is its preset (their recorded
# tuning budgets: docs/swingup.md), the pick's actor signal (1-m) delta + m (r-b), m 0.5, chosen
# on `long`. The swing-up's critic already reads a grid code (the pick's other half).
# Usage: CAC=build/apps/cac OUT=/tmp/sw31c SEED=3421 TRIALS=20 docs/data/swing31/confirm.sh [LABEL ...]
set -euo pipefail
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/sw31c}
SEED=${SEED:-3421}
TRIALS=${TRIALS:-20}
CAP=${CAP:-2000}
declare -A ALGO=([cac-m0.5]=cac-swingup-gated [twin-m0.5]=cac-swingup-gated [pg]=pg-swingup-gated
                 [cac]=cac-swingup-gated [nocritic]=cac-nocritic-swingup-gated)
declare -A SETS=(
  [cac-m0.5]="agent.signal_mix.baseline_weight=0.5"
  [twin-m0.5]="agent.critic_kind=none agent.signal_mix.baseline_weight=0.5"
  [pg]=""
  [cac]=""
  [nocritic]=""
)
labels=("$@")
[ ${#labels[@]} -eq 0 ] && labels=(cac-m0.5 pg twin-m0.5 cac nocritic)
mkdir -p "$OUT"
for label in "${labels[@]}"; do
  dir=$OUT/$label
  if [ -f "$dir/summary.md" ] && [ "$(($(wc -l < "$dir/trials.csv") - 1))" -ge "$TRIALS" ]; then
    continue
  fi
  args=()
  for kv in ${SETS[$label]}; do args+=(--set "$kv"); done
  start=$(date +%s)
  if [ -f "$dir/sweep.json" ]; then
    nice -n 10 "$CAC" sweep --resume --out "$dir" --trials "$TRIALS" --threads 2 --quiet
  else
    nice -n 10 "$CAC" sweep --task swingup --algos "${ALGO[$label]}" --dts 0.01 --trials "$TRIALS" \
      --seed "$SEED" --max-epochs "$CAP" --threads 2 --quiet --out "$dir" "${args[@]}"
  fi
  echo "$label: $(( $(date +%s) - start )) s, load $(uptime | sed 's/.*load average: //')" \
    >> "$OUT/walls.txt"
done
