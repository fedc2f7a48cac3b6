#!/usr/bin/env bash
# The horizon study (docs/results.md §5, "The bootstrapped critic", docs/tuning.md "The bootstrapped critic"): tau_c x
# bootstrap lambda for the cascade (cac-ct-long) and the linear critic (cac-linear-ct-long) on
# --task long at dt 0.01, 20 trials per setting on root seed 32 (the E2 tuning seed), capped at
# 3,000 epochs (a capped trial is a failure), each preset's frozen actor. One sweep per setting
# into $OUT/<algo>/tc<tau_c>_l<lambda>/; gather.sh makes study-trials.csv.
# lambda is per 0.02 s (critic.bootstrap_dt_ref): tau_lambda = -0.02/ln(lambda) [s].
# Usage: CAC=build/apps/cac OUT=/tmp/credit-study ALGOS="cac-ct-long cac-linear-ct-long" \
#        TAUCS="0.5 1 2 5" LAMBDAS="1 0.98 0.9 0.5 0" study.sh
set -euo pipefail
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/credit-study}
ALGOS=${ALGOS:-"cac-ct-long cac-linear-ct-long"}
TAUCS=${TAUCS:-"0.5 1 2 5"}
LAMBDAS=${LAMBDAS:-"1 0.98 0.9 0.5 0"}
SEED=${SEED:-32}
TRIALS=${TRIALS:-20}
CAP=${CAP:-3000}
DT=${DT:-0.01}
EXTRA=${EXTRA:-}  # more --set KEY=VALUE, space-separated, named into the setting
for a in $ALGOS; do for tc in $TAUCS; do for l in $LAMBDAS; do
  name="tc${tc}_l${l}${EXTRA:+_$(echo "$EXTRA" | tr ' =' '_-' | sed 's/agent\.//g')}"
  dir="$OUT/$a/$name"
  [ -f "$dir/done" ] && continue
  sets=(--set agent.tau_c="$tc" --set agent.critic.bootstrap_lambda="$l")
  for kv in $EXTRA; do sets+=(--set "$kv"); done
  resume=()
  [ -f "$dir/sweep.json" ] && resume=(--resume)  # an interrupted sweep continues
  start=$(date +%s)
  nice -n 10 "$CAC" sweep --task long --algos "$a" --dts "$DT" --trials "$TRIALS" \
    --seed "$SEED" --max-epochs "$CAP" --threads 2 --quiet --out "$dir" "${resume[@]}" "${sets[@]}" >/dev/null
  echo "$a $name: $(($(date +%s) - start)) s wall" | tee -a "$OUT/walls.txt"
  touch "$dir/done"
done; done; done
