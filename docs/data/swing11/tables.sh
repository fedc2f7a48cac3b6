#!/usr/bin/env bash
# Phase 4's tables (`cac summarize`): the scale and penalty screens by family on the tuning root
# seed 3411, each family's base (phase 3's rows, docs/data/swing31/screen-trials.csv) with its
# four settings, ranked by tuning.md's rule; then the confirmation on root seed 3441.
# Usage: [CAC=build/apps/cac] docs/data/swing11/tables.sh > docs/data/swing11/tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$here/../swing31/table-lib.sh"
# each screen: phase 3's rows of the three bases, then the screen's 12 settings
screen() {  # screen FILE TITLE WHAT SUFFIX...
  local file=$1 title=$2 what=$3
  shift 3
  [ -f "$here/$file" ] || return 0
  local csv=$tmp/$file
  { head -1 "$here/$file"
    grep -E '^(cac-m0\.5|twin16-m0\.5|pg-s0\.2),' "$here/../swing31/screen-trials.csv"
    tail -n +2 "$here/$file"; } > "$csv"
  split "$csv" "$tmp/${file%.csv}"
  echo "## $title: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
  echo
  echo "$what"
  for fam in "CAC:cac-m0.5" "the critic-off twin:twin-m0.5:twin16-m0.5" "PG:pg-s0.2"; do
    local name=${fam%%:*} rest=${fam#*:}
    local stem=${rest%%:*} base=${rest##*:}
    local labels=("$base")
    for x in "$@"; do labels+=("$stem-$x"); done
    family "$tmp/${file%.csv}" "$csv" "$name" "$base" new "${labels[@]}"
  done
}
screen screen-trials.csv "The scale screen" "u multiplies the upright features' theta and theta_dot scales (0.2 rad, 2 rad/s at u = 1: the
base's own row, phase 3's, docs/data/swing31/screen-trials.csv)." u0.5 u2 u4 u8
echo
screen screen2-trials.csv "The penalty screen" "fP sets the track end's penalty task.reward_fail to -P (-2 in the presets: the base's own
row, phase 3's)." f1 f1.5 f4 f8
csv=$here/confirm3441-trials.csv
[ -f "$csv" ] || exit 0
split "$csv" "$tmp/c"
mapfile -t labels < <(awk -F, 'NR > 1 && !seen[$1]++ { print $1 }' "$csv")
cac=${labels[0]}
echo
echo "## The confirmation: the family winners, root seed 3441 (never tuned on), cap 2000, 20 trials each"
summarize "$tmp/c" 3441 "$cac" "${labels[@]}"
echo
echo "Episodes to success of the won trials:"
awk -F, 'NR > 1 && $6 == 1 { w[$1] = w[$1] " " $7 } END { for (s in w) print "- " s ":" w[s] }' \
  "$csv" | sort
# cac-m0.5 and pg-s0.2 over every fresh seed they ran on: cac-m0.5 on 3421 (40 trials, phase 2,
# grown from 20 after its table), 3431 and 3441 (20 each); pg-s0.2 on 3431 and 3441.
s31=$here/../swing31
split "$s31/trials.csv" "$tmp/p2"
split "$s31/confirm3431-trials.csv" "$tmp/p3"
echo
echo "## Pooled over the fresh seeds: cac-m0.5 on 3421 (40), 3431 and 3441 (20 each); pg-s0.2 on 3431 and 3441"
"$CAC" summarize "cac-m0.5=$tmp/p2/cac-m0.5.csv" "cac-m0.5=$tmp/p3/cac-m0.5.csv" \
  "cac-m0.5=$tmp/c/cac-m0.5.csv" "pg-s0.2=$tmp/p3/pg-s0.2.csv" "pg-s0.2=$tmp/c/pg-s0.2.csv" \
  --max-epochs 2000 --seed 3441 --baseline cac-m0.5 | sed '1d'
