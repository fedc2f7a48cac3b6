#!/usr/bin/env bash
# Gathers the sweeps $1/LABEL/trials.csv into one CSV on stdout: setting (= LABEL), then
# trials.csv's columns. Usage: docs/data/tail/gather.sh DIR [LABEL ...] (default: every folder)
set -euo pipefail
dir=$1; shift
labels=("$@")
if [ ${#labels[@]} -eq 0 ]; then
  for f in "$dir"/*/trials.csv; do labels+=("$(basename "$(dirname "$f")")"); done
fi
first=1
for label in "${labels[@]}"; do
  f=$dir/$label/trials.csv
  if [ $first = 1 ]; then echo "setting,$(head -1 "$f")"; first=0; fi
  tail -n +2 "$f" | sed "s/^/$label,/"
done
