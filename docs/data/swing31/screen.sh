#!/usr/bin/env bash
# Issue 31, item 3: the swing-up screen of settings.txt (three families of 10: CAC, no critic,
# PG), N trials per setting (default 10) on the tuning root seed 3411, cap 2,000 episodes (the
# goal's), dt 0.01; each setting a resumable sweep in $OUT/LABEL.
# Usage: CAC=build/apps/cac OUT=/tmp/sw31 docs/data/swing31/screen.sh [LABEL ...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/sw31}
N=${N:-10}
SEED=${SEED:-3411}
CAP=${CAP:-2000}
THREADS=${THREADS:-2}
SETTINGS=${SETTINGS:-$here/settings.txt}
mkdir -p "$OUT"
want=("$@")
while read -r label sets; do
  [ -z "$label" ] || [ "${label:0:1}" = "#" ] && continue
  if [ ${#want[@]} -gt 0 ] && [[ ! " ${want[*]} " =~ " $label " ]]; then continue; fi
  dir=$OUT/$label
  [ -f "$dir/summary.md" ] && [ "$(($(wc -l < "$dir/trials.csv") - 1))" -ge "$N" ] && continue
  args=()
  algo=
  for kv in $sets; do
    if [ "${kv%%=*}" = algo ]; then algo=${kv#*=}; else args+=(--set "$kv"); fi
  done
  start=$(date +%s)
  if [ -f "$dir/sweep.json" ]; then
    nice -n 10 "$CAC" sweep --resume --out "$dir" --trials "$N" --threads "$THREADS" --quiet
  else
    nice -n 10 "$CAC" sweep --task swingup --algos "$algo" --dts 0.01 --trials "$N" --seed "$SEED" \
      --max-epochs "$CAP" --threads "$THREADS" --quiet --out "$dir" "${args[@]}"
  fi
  echo "$label $(( $(date +%s) - start )) s $(uptime | sed 's/.*load average: //')" >> "$OUT/walls.txt"
done < "$SETTINGS"
