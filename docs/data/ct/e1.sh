#!/usr/bin/env bash
# E1 (docs/results.md, "Where the critic pays"): the dt sweep of the frozen -ct presets, OU
# noise (the presets as frozen) and white noise (each preset's best tau_n = 0 setting of the
# same tuning screen), full 40,000-epoch budget, on root seeds not tuned on (tuning: 11).
# TRIALS per point and SEED: the published run is TRIALS=20 with SEED=21 and SEED=22, and
# TRIALS=60 with SEED=24: 100 trials per point. (A folder can also be grown in place with
# `cac sweep --out DIR --trials N --resume`, which runs only the new trial indices.)
set -euo pipefail
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-out/e1}
TRIALS=${TRIALS:-100}
SEED=${SEED:-21}
DTS=0.04,0.02,0.01,0.005,0.0025,0.00125
sweep() { nice -n 10 "$CAC" sweep --dts "$DTS" --trials "$TRIALS" --seed "$SEED" --threads 2 --quiet "$@"; }
sweep --algos cac-ct,pg-ct,cac-nocritic-ct --out "$OUT/ou-s$SEED"
W="--set agent.tau_n=0 --set agent.actor.noise_std=0.1"
# shellcheck disable=SC2086
sweep --algos cac-ct $W --set agent.actor.learning_rate=1 --set agent.tau_a=3 --out "$OUT/white-cac-s$SEED"
# shellcheck disable=SC2086
sweep --algos pg-ct $W --set agent.actor.learning_rate=2 --set agent.tau_a=0.3 --out "$OUT/white-pg-s$SEED"
# shellcheck disable=SC2086
sweep --algos cac-nocritic-ct $W --set agent.actor.learning_rate=2 --set agent.tau_a=0.3 --out "$OUT/white-nocritic-s$SEED"
