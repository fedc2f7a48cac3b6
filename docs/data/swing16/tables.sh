#!/usr/bin/env bash
# Phase 12's tables (`cac summarize`): the noise screen by family on the tuning root seed
# 3411, each family's bounded B 8 base (phase 5's rows, docs/data/swing12/screen-trials.csv)
# with its three noise settings, ranked by tuning.md's rule; then the confirmation on root seed
# 3551 if it has run.
# Usage: [CAC=build/apps/cac] docs/data/swing16/tables.sh > docs/data/swing16/tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$here/../swing31/table-lib.sh"
echo "## The noise screen: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
echo
echo "n23e: the noise std s x 2/3 and the actor step eps x 9/4; n12e: s x 1/2, eps x 4 (both keep"
echo "node perturbation's mean step eps s^2); n23: s x 2/3, eps as the base. CAC and the twin from"
echo "s 0.3, eps 3; PG from s 0.2, eps 3. Each base's row is phase 5's (docs/data/swing12/screen-trials.csv)."
bounded_screen "$here" noise n23e n12e n23
lost_steps "$tmp/screen.csv"
csv=$here/confirm3551-trials.csv
[ -f "$csv" ] || exit 0
confirmation "$csv" "$tmp/c" 3551 -
