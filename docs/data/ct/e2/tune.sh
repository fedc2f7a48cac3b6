#!/usr/bin/env bash
# E2 tuning (docs/tuning.md, "The long-horizon presets"): the same budget for cac-ct,
# cac-linear-ct, cac-nocritic-ct and pg-ct on --task long at dt 0.01, 20 trials per setting on
# root seed 32, capped at 3,000 epochs (a capped trial is a failure). Ranked, as fixed before
# the runs: most trials solved, then the lowest median over all trials, then the lowest p90.
#   stage 1: 12 settings each, eps_a in {1, 2, 4} x tau_a in {0.3, 1, 3, 10} s, at the
#            preset's own exploration (s, tau_n) and tau_c 0.5 s;
#   stage 2: 4 moves around each stage-1 best: tau_n x 3 and s x 2 for all; tau_c 2 s and 5 s
#            for the critic presets, tau_n / 3 and s / 2 for the others (16 settings each).
# Usage: CAC=build/apps/cac OUT=/tmp/e2-tune tune.sh 1 | tune.sh 2 ALGO LR SD TN TA
#        then gather: tune.sh gather > tuning-trials.csv
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
export CAC=${CAC:-build/apps/cac} TASK=long SEED=32 TRIALS=20 CAP=3000 DT=0.01
OUT=${OUT:-/tmp/e2-tune}
screen() {  # stage algo lr sd tn ta [taucs]
  OUT=$OUT/s$1/$2 ALGOS=$2 LRS=$3 STDS=$4 TAUNS=$5 TAUAS=$6 TAUCS=${7:-} "$here/../screen.sh"
}
num() { echo "$1" | bc -l | sed 's/\.\([0-9]*[1-9]\)0*$/.\1/;s/\.0*$//;s/^\./0./'; }
case $1 in
  1)
    for a in cac-ct cac-linear-ct cac-nocritic-ct; do screen 1 "$a" "0.25 0.5 1 2 4" 0.1 0.1 "0.3 1 3 10"; done
    screen 1 pg-ct "0.25 0.5 1 2 4" 0.2 0.3 "0.3 1 3 10" ;;
  2)
    a=$2 lr=$3 sd=$4 tn=$5 ta=$6
    screen 2 "$a" "$lr" "$sd" "$(num "$tn*3")" "$ta"
    screen 2 "$a" "$lr" "$(num "$sd*2")" "$tn" "$ta"
    if [ "$a" = pg-ct ] || [ "$a" = cac-nocritic-ct ]; then
      screen 2 "$a" "$lr" "$sd" "$(num "$tn/3")" "$ta"
      screen 2 "$a" "$lr" "$(num "$sd/2")" "$tn" "$ta"
    else
      screen 2 "$a" "$lr" "$sd" "$tn" "$ta" "2 5"
    fi ;;
  gather)
    echo "stage,setting,algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome"
    for f in "$OUT"/s*/*/*/trials.csv; do
      rel=${f#"$OUT"/s}; stage=${rel%%/*}; setting=$(basename "$(dirname "$f")")
      tail -n +2 "$f" | sed "s/^/$stage,$setting,/"
    done ;;
esac
