#!/usr/bin/env bash
# The slow-tail screen of issue 31, item 4: settings on top of cac-rbf-ct at dt 0.01 on the
# tuning root seed 3101, N trials each (default 2000), cap 2000 epochs; each setting a resumable
# sweep in $OUT/LABEL. Usage: CAC=build/apps/cac OUT=/tmp/tail/screen docs/data/tail/screen.sh
#   [LABEL ...]   (default: every label below; a finished setting is skipped)
set -euo pipefail
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/tail/screen}
N=${N:-2000}
SEED=${SEED:-3101}
declare -A SETS=(
  [base]=""
  [coded-g10]="agent.critic_kind=coded agent.critic.bias_input=0 agent.critic_code.step_gain=10"
  [coded-g30]="agent.critic_kind=coded agent.critic.bias_input=0 agent.critic_code.step_gain=30"
  [boot-tc1]="agent.tau_c=1 agent.critic.bootstrap_lambda=0.9"
  [lr4]="agent.actor.learning_rate=4"
  [s0.3]="agent.actor.noise_std=0.3"
  [ta0.5]="agent.tau_a=0.5"
  [off]="agent.critic_kind=none"
  # round 2: the bootstrapped critic (round 1's boot-tc1 had no trial beyond 500 epochs)
  [b-tc0.5-l0.9]="agent.critic.bootstrap_lambda=0.9"
  [b-tc0.5-l0.5]="agent.critic.bootstrap_lambda=0.5"
  [b-tc1-l0.5]="agent.tau_c=1 agent.critic.bootstrap_lambda=0.5"
  [b-tc2-l0.9]="agent.tau_c=2 agent.critic.bootstrap_lambda=0.9"
  [b-tc1-lr10]="agent.tau_c=1 agent.critic.bootstrap_lambda=0.9 agent.actor.learning_rate=10"
  [b-tc1-lr12]="agent.tau_c=1 agent.critic.bootstrap_lambda=0.9 agent.actor.learning_rate=12"
  [b-tc1-s0.15]="agent.tau_c=1 agent.critic.bootstrap_lambda=0.9 agent.actor.noise_std=0.15"
)
labels=("$@")
[ ${#labels[@]} -eq 0 ] && labels=(base coded-g10 coded-g30 boot-tc1 lr4 s0.3 ta0.5 off
  b-tc0.5-l0.9 b-tc0.5-l0.5 b-tc1-l0.5 b-tc2-l0.9 b-tc1-lr10 b-tc1-lr12 b-tc1-s0.15)
for label in "${labels[@]}"; do
  dir=$OUT/$label
  if [ -f "$dir/summary.md" ] && [ "$(($(wc -l < "$dir/trials.csv") - 1))" -ge "$N" ]; then continue; fi
  args=()
  for kv in ${SETS[$label]}; do args+=(--set "$kv"); done
  if [ -f "$dir/sweep.json" ]; then
    nice -n 10 "$CAC" sweep --resume --out "$dir" --trials "$N" --threads 2 --quiet
  else
    start=$(date +%s)
    nice -n 10 "$CAC" sweep --algos cac-rbf-ct --dts 0.01 --trials "$N" --seed "$SEED" \
      --max-epochs 2000 --threads 2 --quiet --out "$dir" "${args[@]}"
    echo "$label $(( $(date +%s) - start )) s" >> "$OUT/walls.txt"
  fi
done
