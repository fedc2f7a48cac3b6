#!/usr/bin/env bash
# Issue 31, item 1: the screen of state-discriminating local critics on `--task long` at dt 0.01,
# E2's tuning protocol (docs/tuning.md): 20 trials per setting on root seed 32, cap 3,000
# epochs, each setting a resumable sweep in $OUT/LABEL on top of cac-boot-ct-2s (the bootstrapped
# cascade at tau_c 2 s, lambda 0.9; the actor of cac-ct-long: eps_a 1, s 0.1, tau_n 0.1 s,
# tau_a 1 s). Labels and their --set lists are in settings.txt ("LABEL KEY=VALUE ...").
# Usage: CAC=build/apps/cac OUT=/tmp/c31 [SETTINGS=FILE] docs/data/critic31/screen.sh [LABEL ...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/c31}
N=${N:-20}
SEED=${SEED:-32}
CAP=${CAP:-3000}
ALGO=${ALGO:-cac-boot-ct-2s}
SETTINGS=${SETTINGS:-$here/settings.txt}
mkdir -p "$OUT"
want=("$@")
while read -r label sets; do
  [ -z "$label" ] || [ "${label:0:1}" = "#" ] && continue
  if [ ${#want[@]} -gt 0 ] && [[ ! " ${want[*]} " =~ " $label " ]]; then continue; fi
  dir=$OUT/$label
  [ -f "$dir/summary.md" ] && [ "$(($(wc -l < "$dir/trials.csv") - 1))" -ge "$N" ] && continue
  args=()
  algo=$ALGO
  for kv in $sets; do
    if [ "${kv%%=*}" = algo ]; then algo=${kv#*=}; else args+=(--set "$kv"); fi
  done
  start=$(date +%s)
  if [ -f "$dir/sweep.json" ]; then
    nice -n 10 "$CAC" sweep --resume --out "$dir" --trials "$N" --threads 2 --quiet
  else
    nice -n 10 "$CAC" sweep --task long --algos "$algo" --dts 0.01 --trials "$N" --seed "$SEED" \
      --max-epochs "$CAP" --threads 2 --quiet --out "$dir" "${args[@]}"
  fi
  echo "$label $(( $(date +%s) - start )) s $(uptime | sed 's/.*load average: //')" >> "$OUT/walls.txt"
done < "$SETTINGS"
