#!/usr/bin/env bash
# Phase 11's tables (`cac summarize`): the energy-cart screen by family on the tuning root seed
# 3411, each family's bounded B 8 base (phase 5's rows, docs/data/swing12/screen-trials.csv)
# with its three energy codes over (e, x_dot), ranked by tuning.md's rule; then the
# confirmation on root seed 3531 if it has run.
# Usage: [CAC=build/apps/cac] docs/data/swing15b/tables.sh > docs/data/swing15b/tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$here/../swing31/table-lib.sh"
echo "## The energy-cart screen: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
echo
echo "e5v3, e5v5, e9v5: task.rbf.energy 5, 5, 9 and task.rbf.energy_cart 3, 5, 5, the energy code"
echo "over (e, x_dot): b(e) c(x_dot) theta_dot cos(theta) / theta_dot_max. Each base's row is"
echo "phase 5's (docs/data/swing12/screen-trials.csv)."
bounded_screen "$here" energy-cart e5v3 e5v5 e9v5
lost_steps "$tmp/screen.csv"
csv=$here/confirm3531-trials.csv
[ -f "$csv" ] || exit 0
confirmation "$csv" "$tmp/c" 3531 -
