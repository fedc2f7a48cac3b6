#!/usr/bin/env bash
# Failure mix of the horizon study (docs/results.md §5, "The bootstrapped critic"): reruns the first N trials of four
# cascade settings of study.sh (seed 32, dt 0.01, cap 3000) with `cac train` through
# docs/data/ct/e2/failure_mix.sh, one folder per setting; failure_mix.py tabulates them.
# Usage: CAC=build/apps/cac STUDY=/tmp/credit/study OUT=/tmp/credit/mix N=10 mix.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
STUDY=${STUDY:-/tmp/credit/study}
OUT=${OUT:-/tmp/credit/mix}
export CAC=${CAC:-build/apps/cac} N=${N:-10} CAP=${CAP:-3000}
for s in "0.5 1" "0.5 0.5" "2 1" "2 0.9"; do
  set -- $s
  OUT="$OUT/tc$1_l$2" "$here/../ct/e2/failure_mix.sh" "$STUDY/cac-ct-long/tc$1_l$2/trials.csv" \
    cac-ct-long 0.01 --set agent.tau_c="$1" --set agent.critic.bootstrap_lambda="$2"
done
