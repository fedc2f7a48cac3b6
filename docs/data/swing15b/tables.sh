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
# The pools balanced (docs/tuning.md, registered after the confirmation): each bounded learner
# on the same seven fresh root seeds, 140 trials each, every row of each on those seeds
p=$here/pool3511-trials.csv
[ -f "$p" ] && [ -f "$here/pool3531-trials.csv" ] && [ -f "$here/pool3491-trials.csv" ] || exit 0
s12=$here/../swing12 s13=$here/../swing13 s14=$here/../swing14 s15=$here/../swing15
split "$s12/confirm3451-trials.csv" "$tmp/c51"
split "$s12/second3461-trials.csv" "$tmp/q61"
split "$s13/third3471-trials.csv" "$tmp/t71"
split "$s13/confirm3471-trials.csv" "$tmp/c71"
split "$s14/confirm3491-trials.csv" "$tmp/c91"
split "$s14/preset3501-trials.csv" "$tmp/p01"
split "$s15/confirm3511-trials.csv" "$tmp/c11"
split "$p" "$tmp/b11"
split "$here/pool3531-trials.csv" "$tmp/b31"
split "$here/pool3491-trials.csv" "$tmp/b91"
echo
echo "## The pools balanced: the bounded CAC, its critic-off twin and PG, each on the same seven fresh root seeds (3451, 3461, 3471, 3491, 3501, 3511, 3531), 140 trials each"
"$CAC" summarize "bounded-cac=$tmp/c51/cac-m0.5-b8.csv" "bounded-cac=$s12/preset3461-trials.csv" \
  "bounded-cac=$tmp/t71/cac-m0.5-b8.csv" "bounded-cac=$tmp/c91/cac-m0.5-b8.csv" \
  "bounded-cac=$tmp/p01/cac-bounded-swingup-gated.csv" \
  "bounded-cac=$tmp/b11/cac-bounded-swingup-gated.csv" \
  "bounded-cac=$tmp/b31/cac-bounded-swingup-gated.csv" \
  "bounded-twin=$tmp/c51/twin-m0.5-b8.csv" "bounded-twin=$tmp/q61/twin-m0.5-b8.csv" \
  "bounded-twin=$tmp/c71/twin-m0.5-b8.csv" "bounded-twin=$tmp/c91/twin-m0.5-b8.csv" \
  "bounded-twin=$tmp/p01/twin-m0.5-b8.csv" "bounded-twin=$tmp/c11/twin-m0.5-b8.csv" \
  "bounded-twin=$tmp/c/twin-m0.5-b8.csv" \
  "bounded-pg=$tmp/c51/pg-s0.2-b8.csv" "bounded-pg=$tmp/q61/pg-s0.2-b8.csv" \
  "bounded-pg=$tmp/t71/pg-s0.2-b8.csv" "bounded-pg=$tmp/b91/pg-s0.2-b8.csv" \
  "bounded-pg=$tmp/p01/pg-s0.2-b8.csv" "bounded-pg=$tmp/b11/pg-s0.2-b8.csv" \
  "bounded-pg=$tmp/c/pg-s0.2-b8.csv" \
  --max-epochs 2000 --seed 3531 --baseline bounded-cac | sed '1d'
echo
echo "Won of 20 per root seed (3451, 3461, 3471, 3491, 3501, 3511, 3531):"
echo
echo "| learner | 3451 | 3461 | 3471 | 3491 | 3501 | 3511 | 3531 |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
won() { awk -F, 'NR > 1 { n++; w += ($5 == 1) } END { printf " %d/%d |", w, n }' "$1"; }
printf "| bounded CAC |"
for f in "$tmp/c51/cac-m0.5-b8.csv" "$s12/preset3461-trials.csv" "$tmp/t71/cac-m0.5-b8.csv" \
  "$tmp/c91/cac-m0.5-b8.csv" "$tmp/p01/cac-bounded-swingup-gated.csv" \
  "$tmp/b11/cac-bounded-swingup-gated.csv" "$tmp/b31/cac-bounded-swingup-gated.csv"; do won "$f"; done
echo
printf "| bounded twin |"
for f in "$tmp/c51/twin-m0.5-b8.csv" "$tmp/q61/twin-m0.5-b8.csv" "$tmp/c71/twin-m0.5-b8.csv" \
  "$tmp/c91/twin-m0.5-b8.csv" "$tmp/p01/twin-m0.5-b8.csv" "$tmp/c11/twin-m0.5-b8.csv" \
  "$tmp/c/twin-m0.5-b8.csv"; do won "$f"; done
echo
printf "| bounded PG |"
for f in "$tmp/c51/pg-s0.2-b8.csv" "$tmp/q61/pg-s0.2-b8.csv" "$tmp/t71/pg-s0.2-b8.csv" \
  "$tmp/b91/pg-s0.2-b8.csv" "$tmp/p01/pg-s0.2-b8.csv" "$tmp/b11/pg-s0.2-b8.csv" \
  "$tmp/c/pg-s0.2-b8.csv"; do won "$f"; done
echo
