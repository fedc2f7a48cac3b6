#!/usr/bin/env bash
# Phase 13's tables (`cac summarize`): the actor-trace screen by family on the tuning root seed
# 3411, each family's bounded B 8 base (phase 5's rows, docs/data/swing12/screen-trials.csv)
# with its three tau_a settings, ranked by tuning.md's rule; then the confirmation on root seed
# 3571 if it has run.
# Usage: [CAC=build/apps/cac] docs/data/swing16b/tables.sh > docs/data/swing16b/tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$here/../swing31/table-lib.sh"
echo "## The actor-trace screen: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
echo
echo "ta0.5, ta2, ta4: the actor's trace time constant tau_a 0.5, 2 and 4 s (every base: 1 s), the"
echo "actor step as the base's. Each base's row is phase 5's (docs/data/swing12/screen-trials.csv)."
bounded_screen "$here" tau_a ta0.5 ta2 ta4
lost_steps "$tmp/screen.csv"
csv=$here/confirm3571-trials.csv
[ -f "$csv" ] || exit 0
confirmation "$csv" "$tmp/c" 3571 -
