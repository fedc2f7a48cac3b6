#!/usr/bin/env bash
# E2 (docs/results.md, "Where the critic pays"): the dt sweep of the frozen long-horizon
# presets and ASE/ACE (the paper's settings; it has no continuous-time version) on --task long,
# on root seeds not tuned on (tuning: 32). TRIALS per point, SEED, CAP and DTS as given; one
# sweep folder per dt, so that each dt's wall time is its own and a slow dt can run fewer trials.
# Usage: CAC=build/apps/cac OUT=out/e2 TRIALS=100 SEED=41 CAP=5000 DTS="0.02 0.01" e2.sh
set -euo pipefail
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-out/e2}
TRIALS=${TRIALS:-100}
SEED=${SEED:-41}
CAP=${CAP:-40000}
DTS=${DTS:-"0.02 0.01 0.005 0.0025"}
ALGOS=${ALGOS:-cac-ct-long,cac-linear-ct-long,cac-nocritic-ct-long,pg-ct-long,asace}
for dt in $DTS; do
  start=$(date +%s)
  nice -n 10 "$CAC" sweep --task long --algos "$ALGOS" --dts "$dt" --trials "$TRIALS" \
    --seed "$SEED" --max-epochs "$CAP" --threads 2 --quiet --out "$OUT/dt$dt-s$SEED" >/dev/null
  echo "dt $dt: $TRIALS trials x $ALGOS, seed $SEED, cap $CAP: $(($(date +%s) - start)) s wall"
done
