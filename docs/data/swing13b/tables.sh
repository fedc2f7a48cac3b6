#!/usr/bin/env bash
# Phase 8's tables (`cac summarize`): the cart-axes screen by family on the tuning root seed
# 3411, each family's bounded B 8 base (phase 5's rows, docs/data/swing12/screen-trials.csv)
# with its two grids, ranked by tuning.md's rule; then the confirmation on root seed 3481 if it
# has run.
# Usage: [CAC=build/apps/cac] docs/data/swing13b/tables.sh > docs/data/swing13b/tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$here/../swing31/table-lib.sh"
csv=$tmp/screen.csv
with_bases "$here/screen-trials.csv" "$here/../swing12/screen-trials.csv" '^(cac-m0\.5-b8|twin-m0\.5-b8|pg-s0\.2-b8),' "$csv"
split "$csv" "$tmp/s"
echo "## The cart-axes screen: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
echo
echo "xd5: task.rbf.x_dot 5 (1,260 grid units); c5: task.rbf.x 5 and x_dot 5 (2,100); the base's"
echo "grid has 3 and 3 (756 units): its own row, phase 5's (docs/data/swing12/screen-trials.csv)."
for fam in "CAC:cac-m0.5-b8" "the critic-off twin:twin-m0.5-b8" "PG:pg-s0.2-b8"; do
  name=${fam%%:*} base=${fam#*:}
  family "$tmp/s" "$csv" "$name" "$base" cart-axes "$base" "$base-xd5" "$base-c5"
done
lost_steps "$tmp/screen.csv"
csv=$here/confirm3481-trials.csv
[ -f "$csv" ] || exit 0
confirmation "$csv" "$tmp/c" 3481 -
