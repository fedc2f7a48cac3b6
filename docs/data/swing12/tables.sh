#!/usr/bin/env bash
# Phase 5's tables (`cac summarize`): the weight-bound screen by family on the tuning root seed
# 3411, each family's base (phase 3's rows, docs/data/swing31/screen-trials.csv) with its four
# bounds, ranked by tuning.md's rule; then the confirmation on root seed 3451 if it has run.
# Usage: [CAC=build/apps/cac] docs/data/swing12/tables.sh > docs/data/swing12/tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$here/../swing31/table-lib.sh"
csv=$tmp/screen.csv
with_bases "$here/screen-trials.csv" "$here/../swing31/screen-trials.csv" '^(cac-m0\.5|twin16-m0\.5|pg-s0\.2),' "$csv"
split "$csv" "$tmp/s"
echo "## The weight-bound screen: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
echo
echo "bB sets agent.actor.weight_bound to B (every actor weight clipped to [-B, B] after each"
echo "update; off in the base: its own row, phase 3's, docs/data/swing31/screen-trials.csv)."
for fam in "CAC:cac-m0.5:cac-m0.5" "the critic-off twin:twin-m0.5:twin16-m0.5" "PG:pg-s0.2:pg-s0.2"; do
  name=${fam%%:*} rest=${fam#*:}
  stem=${rest%%:*} base=${rest##*:}
  labels=("$base")
  for b in 4 8 16 32; do labels+=("$stem-b$b"); done
  family "$tmp/s" "$csv" "$name" "$base" bounded "${labels[@]}"
done
csv=$here/confirm3451-trials.csv
[ -f "$csv" ] || exit 0
split "$csv" "$tmp/c"
mapfile -t labels < <(awk -F, 'NR > 1 && !seen[$1]++ { print $1 }' "$csv")
echo
echo "## The confirmation: root seed 3451 (never tuned on), cap 2000, 20 trials each"
summarize "$tmp/c" 3451 "${labels[0]}" "${labels[@]}"
for pair in "cac-m0.5:cac-m0.5-b8" "twin16-m0.5:twin-m0.5-b8" "pg-s0.2:pg-s0.2-b8"; do
  [ -f "$tmp/c/${pair%%:*}.csv" ] && [ -f "$tmp/c/${pair##*:}.csv" ] || continue
  echo
  echo "### \`${pair##*:}\` against its base \`${pair%%:*}\` on 3451 (the same trial seeds)"
  summarize "$tmp/c" 3451 "${pair%%:*}" "${pair%%:*}" "${pair##*:}"
done
echo
echo "Episodes to success of the won trials:"
awk -F, 'NR > 1 && $6 == 1 { w[$1] = w[$1] " " $7 } END { for (s in w) print "- " s ":" w[s] }' \
  "$csv" | sort
# cac-m0.5 over every fresh seed it ran on: 3421 (40 trials, phase 2), 3431, 3441 and 3451 (20 each)
[ -f "$tmp/c/cac-m0.5.csv" ] || exit 0
s31=$here/../swing31
split "$s31/trials.csv" "$tmp/p2"
split "$s31/confirm3431-trials.csv" "$tmp/p3"
split "$here/../swing11/confirm3441-trials.csv" "$tmp/p4"
echo
echo "## Pooled: cac-m0.5 over its four fresh seeds (3421: 40; 3431, 3441, 3451: 20 each), against cac-m0.5-b8 on 3451"
"$CAC" summarize "cac-m0.5=$tmp/p2/cac-m0.5.csv" "cac-m0.5=$tmp/p3/cac-m0.5.csv" \
  "cac-m0.5=$tmp/p4/cac-m0.5.csv" "cac-m0.5=$tmp/c/cac-m0.5.csv" "cac-m0.5-b8=$tmp/c/cac-m0.5-b8.csv" \
  --max-epochs 2000 --seed 3451 --baseline cac-m0.5 | sed '1d'
# the preset under its own name (its own trial seeds) on root seed 3461, then the bounded CAC
# over its two fresh samples against cac-m0.5 over its four fresh seeds
p=$here/preset3461-trials.csv
[ -f "$p" ] || exit 0
echo
echo "## The preset \`cac-bounded-swingup-gated\` under its own name: root seed 3461 (never used), cap 2000, 20 trials"
"$CAC" summarize "cac-bounded-swingup-gated=$p" --max-epochs 2000 --seed 3461 | sed '1d'
echo
echo "Episodes to success of the won trials:$(awk -F, 'NR > 1 && $5 == 1 { printf " %s", $6 }' "$p")"
echo
echo "## Pooled: the bounded CAC on 3451 (as --set) and 3461 (the preset), against cac-m0.5 over its four fresh seeds"
"$CAC" summarize "cac-m0.5=$tmp/p2/cac-m0.5.csv" "cac-m0.5=$tmp/p3/cac-m0.5.csv" \
  "cac-m0.5=$tmp/p4/cac-m0.5.csv" "cac-m0.5=$tmp/c/cac-m0.5.csv" \
  "bounded=$tmp/c/cac-m0.5-b8.csv" "bounded=$p" \
  --max-epochs 2000 --seed 3461 --baseline cac-m0.5 | sed '1d'
# The bounded PG and twin's second fresh sample on 3461 (docs/tuning.md, registered by the lead
# after the preset's run there), beside the preset; then the three bounded learners pooled over
# 3451 and 3461
q=$here/second3461-trials.csv
[ -f "$q" ] || exit 0
split "$q" "$tmp/q"
echo
echo "## The bounded learners on root seed 3461: the preset beside \`twin-m0.5-b8\` and \`pg-s0.2-b8\` (their own trial seeds), cap 2000, 20 trials each"
"$CAC" summarize "cac-bounded-swingup-gated=$p" "twin-m0.5-b8=$tmp/q/twin-m0.5-b8.csv" \
  "pg-s0.2-b8=$tmp/q/pg-s0.2-b8.csv" --max-epochs 2000 --seed 3461 \
  --baseline cac-bounded-swingup-gated | sed '1d'
echo
echo "## Pooled over 3451 and 3461: the bounded CAC, twin and PG (40 trials each)"
"$CAC" summarize "bounded-cac=$tmp/c/cac-m0.5-b8.csv" "bounded-cac=$p" \
  "bounded-twin=$tmp/c/twin-m0.5-b8.csv" "bounded-twin=$tmp/q/twin-m0.5-b8.csv" \
  "bounded-pg=$tmp/c/pg-s0.2-b8.csv" "bounded-pg=$tmp/q/pg-s0.2-b8.csv" \
  --max-epochs 2000 --seed 3461 --baseline bounded-cac | sed '1d'
