#!/usr/bin/env bash
# Phase 9's tables (`cac summarize`): the screen by family on the tuning root seed 3411, each
# family's bounded B 8 base (phase 5's rows, docs/data/swing12/screen-trials.csv) with its three
# settings (CAC's a critic-only value code, the others' actor step and noise), ranked by
# tuning.md's rule; then the confirmation on root seed 3491 if it has run.
# Usage: [CAC=build/apps/cac] docs/data/swing14/tables.sh > docs/data/swing14/tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$here/../swing31/table-lib.sh"
echo "## The screen: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
echo
echo "CAC, a value code near upright for the critic only (the actor reads the first 760 inputs,"
echo "as in the base): cq the gated quadratic upright features (11 inputs), cf9 the whole upright"
echo "grid of 9 centres over (theta, theta_dot) (81), cf5c the whole grid of 5 centres over all"
echo "four coordinates (625). The twin and PG: the actor step 1 and 10 (a1, a10; the bases' 3) and"
echo "a smaller noise (the twin's s0.2 against 0.3, PG's s0.1 against 0.2). Each base's row is"
echo "phase 5's (docs/data/swing12/screen-trials.csv)."
with_bases "$here/screen-trials.csv" "$here/../swing12/screen-trials.csv" \
  '^(cac-m0\.5-b8|twin-m0\.5-b8|pg-s0\.2-b8),' "$tmp/screen.csv"
split "$tmp/screen.csv" "$tmp/s"
family "$tmp/s" "$tmp/screen.csv" CAC cac-m0.5-b8 "critic-code" \
  cac-m0.5-b8 cac-m0.5-b8-cq cac-m0.5-b8-cf9 cac-m0.5-b8-cf5c
family "$tmp/s" "$tmp/screen.csv" "the critic-off twin" twin-m0.5-b8 "actor" \
  twin-m0.5-b8 twin-m0.5-b8-a1 twin-m0.5-b8-a10 twin-m0.5-b8-s0.2
family "$tmp/s" "$tmp/screen.csv" PG pg-s0.2-b8 "actor" \
  pg-s0.2-b8 pg-s0.2-b8-a1 pg-s0.2-b8-a10 pg-s0.2-b8-s0.1
lost_steps "$tmp/screen.csv"
csv=$here/confirm3491-trials.csv
[ -f "$csv" ] || exit 0
confirmation "$csv" "$tmp/c" 3491 -
