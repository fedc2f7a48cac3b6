#!/usr/bin/env bash
# Phase 7's tables (`cac summarize`): the upright-grid screen by family on the tuning root seed
# 3411, each family's bounded B 8 base (phase 5's rows, docs/data/swing12/screen-trials.csv)
# with its three grid settings, ranked by tuning.md's rule; then the confirmation on root seed
# 3471 if it has run.
# Usage: [CAC=build/apps/cac] docs/data/swing13/tables.sh > docs/data/swing13/tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$here/../swing31/table-lib.sh"
echo "## The upright-grid screen: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
echo
echo "g9: task.rbf.upright_grid 9 (the odd grid over theta, theta_dot: 40 inputs); g5c: 5 centres"
echo "over all four coordinates (312 inputs); g5c-nl: that grid without the four linear upright"
echo "features. The base: its own row, phase 5's (docs/data/swing12/screen-trials.csv)."
bounded_screen "$here" upright-grid g9 g5c g5c-nl
lost_steps "$tmp/screen.csv"
csv=$here/confirm3471-trials.csv
[ -f "$csv" ] || exit 0
confirmation "$csv" "$tmp/c" 3471 -g
# The third fresh sample of the bounded learners (docs/tuning.md, registered after the twin's
# confirmation): the bounded CAC and PG on 3471 beside the twin's base there, then the three
# pooled over 3451, 3461 and 3471 (60 trials each)
t=$here/third3471-trials.csv
[ -f "$t" ] || exit 0
split "$t" "$tmp/t"
s12=$here/../swing12
split "$s12/confirm3451-trials.csv" "$tmp/c51"
split "$s12/second3461-trials.csv" "$tmp/q61"
echo
echo "## The bounded learners on root seed 3471: \`cac-m0.5-b8\` and \`pg-s0.2-b8\` beside \`twin-m0.5-b8\` (the CAC and the twin on the same trial seeds), cap 2000, 20 trials each"
"$CAC" summarize "cac-m0.5-b8=$tmp/t/cac-m0.5-b8.csv" "twin-m0.5-b8=$tmp/c/twin-m0.5-b8.csv" \
  "pg-s0.2-b8=$tmp/t/pg-s0.2-b8.csv" --max-epochs 2000 --seed 3471 --baseline cac-m0.5-b8 | sed '1d'
echo
echo "## Pooled over 3451, 3461 and 3471: the bounded CAC, twin and PG (60 trials each)"
"$CAC" summarize "bounded-cac=$tmp/c51/cac-m0.5-b8.csv" "bounded-cac=$s12/preset3461-trials.csv" \
  "bounded-cac=$tmp/t/cac-m0.5-b8.csv" \
  "bounded-twin=$tmp/c51/twin-m0.5-b8.csv" "bounded-twin=$tmp/q61/twin-m0.5-b8.csv" \
  "bounded-twin=$tmp/c/twin-m0.5-b8.csv" \
  "bounded-pg=$tmp/c51/pg-s0.2-b8.csv" "bounded-pg=$tmp/q61/pg-s0.2-b8.csv" \
  "bounded-pg=$tmp/t/pg-s0.2-b8.csv" \
  --max-epochs 2000 --seed 3471 --baseline bounded-cac | sed '1d'
