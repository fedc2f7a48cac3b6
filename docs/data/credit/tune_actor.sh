#!/usr/bin/env bash
# The equal budget for the learners without a critic (docs/tuning.md "The bootstrapped
# critic"): the critics got 20 settings (tau_c x lambda, study.sh) beyond their E2 tuning, so
# pg-ct-long and cac-nocritic-ct-long get 20 more too: exploration tau_n x s at their frozen
# actor step and trace, on the same seed, trials and cap. One sweep per setting into
# $OUT/<algo>/tn<tau_n>_sd<s>/.
# Usage: CAC=build/apps/cac OUT=/tmp/credit-study ALGOS="pg-ct-long cac-nocritic-ct-long" tune_actor.sh
set -euo pipefail
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/credit-study}
ALGOS=${ALGOS:-"pg-ct-long cac-nocritic-ct-long"}
TAUNS=${TAUNS:-"0 0.03 0.1 0.3 1"}
STDS=${STDS:-"0.05 0.1 0.2 0.4"}
SEED=${SEED:-32}
TRIALS=${TRIALS:-20}
CAP=${CAP:-3000}
DT=${DT:-0.01}
for a in $ALGOS; do for tn in $TAUNS; do for sd in $STDS; do
  name="tn${tn}_sd${sd}"
  dir="$OUT/$a/$name"
  [ -f "$dir/done" ] && continue
  resume=()
  [ -f "$dir/sweep.json" ] && resume=(--resume)  # an interrupted sweep continues
  start=$(date +%s)
  nice -n 10 "$CAC" sweep --task long --algos "$a" --dts "$DT" --trials "$TRIALS" \
    --seed "$SEED" --max-epochs "$CAP" --threads 2 --quiet --out "$dir" "${resume[@]}" \
    --set agent.tau_n="$tn" --set agent.actor.noise_std="$sd" >/dev/null
  echo "$a $name: $(($(date +%s) - start)) s wall" | tee -a "$OUT/walls.txt"
  touch "$dir/done"
done; done; done
