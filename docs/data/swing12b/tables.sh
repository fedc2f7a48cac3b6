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
echo "## The failure-step screen: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
echo
echo "fF sets agent.actor.failure_step_scale to F (the actor's step at a failure scaled by F;"
echo "1 in the base: its own row, phase 5's, docs/data/swing12/screen-trials.csv)."
bounded_screen "$here" failure-step f0 f0.25 f0.5
lost_steps "$tmp/screen.csv"
csv=$here/confirm3471-trials.csv
[ -f "$csv" ] || exit 0
confirmation "$csv" "$tmp/c" 3471 -f
