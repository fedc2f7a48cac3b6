#!/usr/bin/env bash
# Gathers the study.sh / tune_actor.sh sweeps under $1 into one CSV: stage (= $2, default
# credit), setting, then trials.csv's columns (the layout docs/data/ct/collect.py reads).
set -euo pipefail
first=1
for f in "$1"/*/*/trials.csv; do
  setting=$(basename "$(dirname "$f")")
  if [ $first = 1 ]; then echo "stage,setting,$(head -1 "$f")"; first=0; fi
  tail -n +2 "$f" | sed "s/^/${2:-credit},$setting,/"
done
