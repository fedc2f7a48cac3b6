#!/usr/bin/env bash
# Gathers the study.sh / tune sweeps under $1 into one CSV: setting,algo + trials.csv's columns.
set -euo pipefail
first=1
for f in "$1"/*/*/trials.csv; do
  setting=$(basename "$(dirname "$f")")
  if [ $first = 1 ]; then echo "setting,$(head -1 "$f")"; first=0; fi
  tail -n +2 "$f" | sed "s/^/$setting,/"
done
