#!/usr/bin/env bash
# Issue 31: the screen's pick on seeds never tuned on, against PG and the critic-off twins, on
# `--task long`: one resumable sweep per learner and dt in $OUT/LABEL-dtDT (E2's cap, 10,000).
# Usage: CAC=build/apps/cac OUT=/tmp/c31c SEED=3201 TRIALS=100 DTS="0.01" \
#          docs/data/critic31/confirm.sh [LABEL ...]
set -euo pipefail
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/c31c}
SEED=${SEED:-3201}
TRIALS=${TRIALS:-100}
CAP=${CAP:-10000}
DTS=${DTS:-0.01}
CODED="agent.critic_kind=coded agent.critic.bias_input=0 agent.critic_code.step_gain=30"
declare -A ALGO=([coded-mix]=cac-boot-ct-2s [coded-mix-off]=cac-boot-ct-2s [pg]=pg-ct-long
                 [boot2s]=cac-boot-ct-2s [boot2s-off]=cac-boot-ct-2s
                 [preset]=cac-coded-ct-2s [preset-off]=cac-coded-ct-2s [pg-ct]=pg-ct)
declare -A SETS=(
  [coded-mix]="$CODED agent.signal_mix.baseline_weight=0.5"
  [coded-mix-off]="agent.signal_mix.baseline_weight=0.5 agent.critic_kind=none"  # the critic keys are inert without it
  [pg]=""
  [boot2s]=""
  [boot2s-off]="agent.critic_kind=none"
  [preset]=""                            # the pick as a preset (presets/cac-coded-ct-2s.json)
  [preset-off]="agent.critic_kind=none"  # its twin: the same trial seeds, signal r - 0.5 b
  [pg-ct]=""
)
labels=("$@")
[ ${#labels[@]} -eq 0 ] && labels=(coded-mix coded-mix-off pg boot2s boot2s-off)
mkdir -p "$OUT"
for dt in $DTS; do
  for label in "${labels[@]}"; do
    dir=$OUT/$label-dt$dt
    if [ -f "$dir/summary.md" ] && [ "$(($(wc -l < "$dir/trials.csv") - 1))" -ge "$TRIALS" ]; then
      continue
    fi
    args=()
    for kv in ${SETS[$label]}; do args+=(--set "$kv"); done
    start=$(date +%s)
    if [ -f "$dir/sweep.json" ]; then
      nice -n 10 "$CAC" sweep --resume --out "$dir" --trials "$TRIALS" --threads "${THREADS:-2}" --quiet
    else
      nice -n 10 "$CAC" sweep --task long --algos "${ALGO[$label]}" --dts "$dt" --trials "$TRIALS" \
        --seed "$SEED" --max-epochs "$CAP" --threads "${THREADS:-2}" --quiet --out "$dir" "${args[@]}"
    fi
    echo "$label dt $dt: $(( $(date +%s) - start )) s, load $(uptime | sed 's/.*load average: //')" \
      >> "$OUT/walls.txt"
  done
done
