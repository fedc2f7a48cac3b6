#!/usr/bin/env bash
# Phase 6's tables (`cac summarize`): the failure-step screen by family on the tuning root seed
# 3411, each family's bounded B 8 base (phase 5's rows, docs/data/swing12/screen-trials.csv)
# with its three f, ranked by tuning.md's rule; then the confirmation on root seed 3471 if it
# has run.
# Usage: [CAC=build/apps/cac] docs/data/swing12b/tables.sh > docs/data/swing12b/tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$here/../swing31/table-lib.sh"
csv=$tmp/screen.csv
with_bases "$here/screen-trials.csv" "$here/../swing12/screen-trials.csv" '^(cac-m0\.5-b8|twin-m0\.5-b8|pg-s0\.2-b8),' "$csv"
split "$csv" "$tmp/s"
echo "## The failure-step screen: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
echo
echo "fF sets agent.actor.failure_step_scale to F (the actor's step at a failure scaled by F;"
echo "1 in the base: its own row, phase 5's, docs/data/swing12/screen-trials.csv)."
for fam in "CAC:cac-m0.5-b8" "the critic-off twin:twin-m0.5-b8" "PG:pg-s0.2-b8"; do
  name=${fam%%:*} base=${fam#*:}
  labels=("$base")
  for f in 0 0.25 0.5; do labels+=("$base-f$f"); done
  family "$tmp/s" "$csv" "$name" "$base" failure-step "${labels[@]}"
done
lost_steps "$tmp/screen.csv"
csv=$here/confirm3471-trials.csv
[ -f "$csv" ] || exit 0
confirmation "$csv" "$tmp/c" 3471 -f
