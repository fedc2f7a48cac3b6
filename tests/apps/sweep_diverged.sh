#!/usr/bin/env bash
# Trials that diverge are recorded as failed trials with outcome "diverged" and the sweep
# completes (exit 0) with one warning line; a resume keeps them and does not rerun them.
# Usage: sweep_diverged.sh CAC_BIN WORK_DIR
set -euo pipefail
bin=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
expect=$(dirname "$0")/expect_exit.sh
# A critic step a million times too large diverges within the first epoch.
args=(sweep --algos cac --dts 0.01 --trials 2 --max-epochs 50 --quiet
      --set agent.critic_step_coef=1e6 --out "$work/d")
bash "$expect" 0 "warning: 2 of 2 trials diverged" -- "$bin" "${args[@]}"
grep -Eq '^cac,0.01,0,[0-9]+,0,,[0-9]+,[0-9]+,[0-9.]+,diverged$' "$work/d/trials.csv" \
  || { echo "no diverged row:"; cat "$work/d/trials.csv"; exit 1; }
grep -q '^cac,0.01,2,0,0,,,,,2,' "$work/d/summary.csv" \
  || { echo "summary does not count them:"; cat "$work/d/summary.csv"; exit 1; }
out=$("$bin" "${args[@]}" --resume 2>/dev/null)
echo "$out" | grep -q "(2 from a previous run, 0 run now" || { echo "resume reran them: $out"; exit 1; }
echo "diverged trials recorded"
