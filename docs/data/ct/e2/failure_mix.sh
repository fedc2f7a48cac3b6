#!/usr/bin/env bash
# E2's failure mix (docs/results.md, "Where the critic pays"): reruns the first $N trials of one
# (algo, dt) cell of a sweep's trials.csv with `cac train` (the same seed reruns the same trial,
# docs/sweep.md) so that each epoch's failure cause (epochs.csv's `failure`: angle | track |
# none) is recorded, into $OUT/<algo>-<dt>/<trial>/. failure_mix.py tabulates the folders.
# Usage: CAC=build/apps/cac OUT=/tmp/mix N=10 failure_mix.sh trials.csv ALGO DT [--set K=V ...]
set -euo pipefail
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/e2-mix}
N=${N:-10}
CAP=${CAP:-5000}
TASK=${TASK:-long}
trials=$1; algo=$2; dt=$3; shift 3
awk -F, -v a="$algo" -v d="$dt" 'NR > 1 && $1 == a && $2 == d { print $3, $4 }' "$trials" |
  head -n "$N" | while read -r trial seed; do
    dir="$OUT/$algo-$dt/$trial"
    [ -f "$dir/epochs.csv" ] && continue
    nice -n 10 "$CAC" train --task "$TASK" --algo "$algo" --dt "$dt" --seed "$seed" \
      --max-epochs "$CAP" --quiet --overwrite --out "$dir" "$@" >/dev/null
    rm -f "$dir/policy.json" "$dir/learning_curve.png"
  done
