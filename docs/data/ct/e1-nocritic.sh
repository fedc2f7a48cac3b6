#!/usr/bin/env bash
# E1: cac-ct's own actor with its critic switched off, at every dt, on the same trial seeds as
# cac-ct (the algo keeps its name, so each trial draws the same seed). docs/results.md §5.
set -euo pipefail
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-out/e1}
DTS=0.04,0.02,0.01,0.005,0.0025,0.00125
for st in 21:20 22:20 24:60; do
  s=${st%%:*}; n=${st##*:}
  nice -n 10 "$CAC" sweep --algos cac-ct --set agent.critic_kind=none --dts "$DTS" --trials "$n" \
    --seed "$s" --threads 2 --quiet --out "$OUT/cacct-nocritic-s$s"
done
