#!/usr/bin/env bash
# `cac sweep` with --threads 1 and --threads 2 writes the same results (but for wall_s), with
# the contract's columns, one row per trial in canonical order, and a figure.
# Usage: sweep_threads.sh CAC_BIN WORK_DIR
set -euo pipefail
bin=$1; work=$2
source "$(dirname "$0")/sweep_lib.sh"
rm -rf "$work"; mkdir -p "$work"

"$bin" sweep "${SWEEP_ARGS[@]}" --threads 1 --out "$work/t1" >"$work/t1.stdout"
"$bin" sweep "${SWEEP_ARGS[@]}" --threads 2 --out "$work/t2" >"$work/t2.stdout"
same_results "$work/t1" "$work/t2"

# The contract's columns first (docs/cli.md), then ours.
[ "$(head -1 "$work/t1/trials.csv")" = "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome" ] \
  || { echo "bad trials.csv header"; exit 1; }
[ "$(head -1 "$work/t1/summary.csv" | cut -d, -f1-10)" = "algo,dt,trials,successes,success_rate,mean_epochs,median_epochs,p10_epochs,p90_epochs,diverged" ] \
  || { echo "bad summary.csv header"; exit 1; }
# Canonical order: algo in --algos order, dt in --dts order (printed as given), trial index.
order=$(cut -d, -f1-3 "$work/t1/trials.csv" | tail -n +2 | tr '\n' ' ')
[ "$order" = "cac,0.02,0 cac,0.02,1 cac,0.01,0 cac,0.01,1 pg,0.02,0 pg,0.02,1 pg,0.01,0 pg,0.01,1 " ] \
  || { echo "rows not in canonical order: $order"; exit 1; }
# Seeds are integers; epochs_to_success is empty exactly for failed trials; outcome agrees.
awk -F, 'NR > 1 && ($4 !~ /^[0-9]+$/ || ($5 == 1) != ($6 != "") || ($5 == 1) != ($10 == "success") ||
                    $10 !~ /^(success|stuck|diverged)$/) { print "bad row " NR ": " $0; bad = 1 }
         END { exit bad }' "$work/t1/trials.csv"
[ "$(data_rows "$work/t1/summary.csv")" -eq 4 ] || { echo "summary.csv: expected 4 cells"; exit 1; }
grep -q '^| cac | 0.02 |' "$work/t1.stdout" || { echo "summary table not printed"; exit 1; }
if command -v gnuplot >/dev/null; then
  [ -s "$work/t1/fig2.png" ] || { echo "fig2.png missing"; exit 1; }
fi
echo "threads 1 and 2 agree"
