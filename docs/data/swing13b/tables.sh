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
echo "## The cart-axes screen: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
echo
echo "xd5: task.rbf.x_dot 5 (1,260 grid units); c5: task.rbf.x 5 and x_dot 5 (2,100); the base's"
echo "grid has 3 and 3 (756 units): its own row, phase 5's (docs/data/swing12/screen-trials.csv)."
bounded_screen "$here" cart-axes xd5 c5
lost_steps "$tmp/screen.csv"
csv=$here/confirm3481-trials.csv
[ -f "$csv" ] || exit 0
confirmation "$csv" "$tmp/c" 3481 -
