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
# The preset's own run on 3501 beside the bounded CAC, twin and PG (docs/tuning.md, registered
# after the confirmation), then every fresh sample of the three bounded learners pooled: phase
# 7's pool of 3451, 3461 and 3471 with 3491 (CAC and twin) and 3501 (all three), a pool formed
# after these samples were read
p=$here/preset3501-trials.csv
[ -f "$p" ] || exit 0
split "$p" "$tmp/p"
s12=$here/../swing12 s13=$here/../swing13
split "$s12/confirm3451-trials.csv" "$tmp/c51"
split "$s12/second3461-trials.csv" "$tmp/q61"
split "$s13/third3471-trials.csv" "$tmp/t71"
split "$s13/confirm3471-trials.csv" "$tmp/c71"
echo
echo "## The preset \`cac-bounded-swingup-critic-grid\` under its own name on root seed 3501, beside the bounded CAC (as the preset \`cac-bounded-swingup-gated\`), twin and PG, cap 2000, 20 trials each"
"$CAC" summarize "cac-bounded-swingup-critic-grid=$tmp/p/cac-bounded-swingup-critic-grid.csv" \
  "cac-bounded-swingup-gated=$tmp/p/cac-bounded-swingup-gated.csv" \
  "twin-m0.5-b8=$tmp/p/twin-m0.5-b8.csv" "pg-s0.2-b8=$tmp/p/pg-s0.2-b8.csv" \
  --max-epochs 2000 --seed 3501 --baseline cac-bounded-swingup-gated | sed '1d'
echo
echo "## The critic-only grid's two fresh samples (3491 as --set, 3501 under its name; 40 trials) against the bounded CAC's on the same root seeds"
"$CAC" summarize "critic-grid=$tmp/c/cac-m0.5-b8-cf5c.csv" \
  "critic-grid=$tmp/p/cac-bounded-swingup-critic-grid.csv" \
  "bounded-cac=$tmp/c/cac-m0.5-b8.csv" "bounded-cac=$tmp/p/cac-bounded-swingup-gated.csv" \
  --max-epochs 2000 --seed 3501 --baseline bounded-cac | sed '1d'
echo
echo "## Every fresh sample of the bounded learners pooled: CAC on 3451, 3461, 3471, 3491 and 3501 (100 trials), the twin on the same five (100), PG on 3451, 3461, 3471 and 3501 (80)"
"$CAC" summarize "bounded-cac=$tmp/c51/cac-m0.5-b8.csv" "bounded-cac=$s12/preset3461-trials.csv" \
  "bounded-cac=$tmp/t71/cac-m0.5-b8.csv" "bounded-cac=$tmp/c/cac-m0.5-b8.csv" \
  "bounded-cac=$tmp/p/cac-bounded-swingup-gated.csv" \
  "bounded-twin=$tmp/c51/twin-m0.5-b8.csv" "bounded-twin=$tmp/q61/twin-m0.5-b8.csv" \
  "bounded-twin=$tmp/c71/twin-m0.5-b8.csv" "bounded-twin=$tmp/c/twin-m0.5-b8.csv" \
  "bounded-twin=$tmp/p/twin-m0.5-b8.csv" \
  "bounded-pg=$tmp/c51/pg-s0.2-b8.csv" "bounded-pg=$tmp/q61/pg-s0.2-b8.csv" \
  "bounded-pg=$tmp/t71/pg-s0.2-b8.csv" "bounded-pg=$tmp/p/pg-s0.2-b8.csv" \
  --max-epochs 2000 --seed 3501 --baseline bounded-cac | sed '1d'
