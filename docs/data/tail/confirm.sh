#!/usr/bin/env bash
# Issue 31, item 4: the new default-learner candidate cac-rbf-boot-ct and today's cac-rbf-ct on
# a root seed never used before (3111), dt 0.01, 2,000 trials each with the full 40,000-epoch
# cap (the goal's 400 fresh trials are its first 400). Resumable.
# Usage: CAC=build/apps/cac OUT=/tmp/tail/confirm docs/data/tail/confirm.sh
set -euo pipefail
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/tail/confirm}
N=${N:-2000}
SEED=${SEED:-3111}
dir=$OUT/s$SEED
if [ -f "$dir/sweep.json" ]; then
  nice -n 10 "$CAC" sweep --resume --out "$dir" --trials "$N" --threads 2 --quiet
else
  nice -n 10 "$CAC" sweep --algos cac-rbf-boot-ct,cac-rbf-ct --dts 0.01 --trials "$N" \
    --seed "$SEED" --threads 2 --quiet --out "$dir"
fi
