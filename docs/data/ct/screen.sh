#!/usr/bin/env bash
# Tuning screen of the -ct presets at one dt (docs/tuning.md, "-ct presets"): every setting in
# the grid below for every preset in $ALGOS, $TRIALS trials each on root seed $SEED, capped at
# $CAP epochs (a capped trial counts as a failure), on task $TASK. One sweep per setting into
# $OUT/<name>/; collect.py then tabulates them. TAUCS (critic horizons tau_c [s]) adds a grid
# axis, named _tc<value>; unset, the critic keeps its preset's tau_c and names have no _tc.
# Usage: CAC=build/apps/cac OUT=/tmp/screen screen.sh
set -euo pipefail
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/ct-screen}
ALGOS=${ALGOS:-cac-ct,pg-ct,cac-nocritic-ct}
SEED=${SEED:-11}
TRIALS=${TRIALS:-20}
CAP=${CAP:-2000}
DT=${DT:-0.01}
LRS=${LRS:-"0.5 1 2 4"}
STDS=${STDS:-"0.05 0.1"}
TAUNS=${TAUNS:-"0 0.1 0.3"}
TAUAS=${TAUAS:-"0.3 1 3"}
TASK=${TASK:-paper2014}
TAUCS=${TAUCS:-}
mkdir -p "$OUT"
for lr in $LRS; do for sd in $STDS; do for tn in $TAUNS; do for ta in $TAUAS; do
for tc in ${TAUCS:--}; do
  name="lr${lr}_sd${sd}_tn${tn}_ta${ta}"
  critic=()
  if [ "$tc" != - ]; then name="${name}_tc${tc}"; critic=(--set agent.tau_c="$tc"); fi
  [ -f "$OUT/$name/summary.csv" ] && [ -f "$OUT/$name/done" ] && continue
  nice -n 10 "$CAC" sweep --task "$TASK" --algos "$ALGOS" --dts "$DT" --trials "$TRIALS" \
    --seed "$SEED" --max-epochs "$CAP" --threads 2 --quiet --out "$OUT/$name" \
    --set agent.actor.learning_rate="$lr" --set agent.actor.noise_std="$sd" \
    --set agent.tau_n="$tn" --set agent.tau_a="$ta" "${critic[@]}" >/dev/null
  touch "$OUT/$name/done"
done; done; done; done; done
