#!/usr/bin/env bash
# Phase 10's tables (`cac summarize`): the energy-code screen by family on the tuning root seed
# 3411, each family's bounded B 8 base (phase 5's rows, docs/data/swing12/screen-trials.csv)
# with its three energy codes, ranked by tuning.md's rule; then the confirmation on root seed
# 3511 if it has run.
# Usage: [CAC=build/apps/cac] docs/data/swing15/tables.sh > docs/data/swing15/tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$here/../swing31/table-lib.sh"
echo "## The energy-code screen: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
echo
echo "e5, e9: task.rbf.energy 5 and 9, b(e) theta_dot cos(theta) / theta_dot_max over the pole's"
echo "scaled energy e in [-1, 0.5]; e5g: 5 centres times 1 - g(theta) (task.rbf.energy_gated)."
echo "Each base's row is phase 5's (docs/data/swing12/screen-trials.csv)."
bounded_screen "$here" energy-code e5 e9 e5g
lost_steps "$tmp/screen.csv"
csv=$here/confirm3511-trials.csv
[ -f "$csv" ] || exit 0
confirmation "$csv" "$tmp/c" 3511 -
