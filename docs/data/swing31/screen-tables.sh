#!/usr/bin/env bash
# Phase 3's tables (`cac summarize`): the screen by family, each against its reference setting,
# with the ranking of tuning.md's rule, then the confirmation on root seed 3431.
# Usage: [CAC=build/apps/cac] docs/data/swing31/screen-tables.sh > docs/data/swing31/screen-tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$here/table-lib.sh"
csv=$here/screen-trials.csv
split "$csv" "$tmp/s"
families=("CAC:cac-ref:cac-ref cac-m0.25 cac-m0.5 cac-m0.75 cac-m0.5-a10 cac-m0.5-a1 cac-peak-m0.5 cac-boot-m0.5 lin-m0.5 lin-m0.5-c3"
  "the actor without a critic:off-ref:off-ref off-m0.25 off-m0.5 off-m0.75 off-m0.5-a10 off-m0.5-a1 off-s0.2 off-s0.45 twin16 twin16-m0.5"
  "PG:pg-ref:pg-ref pg-a1 pg-a10 pg-s0.2 pg-s0.45 pg-tn0.05 pg-tn0.2 pg-g16 pg-b0.3 pg-b0.03")
echo "## The screen: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
for fam in "${families[@]}"; do
  name=${fam%%:*}
  rest=${fam#*:}
  base=${rest%%:*}
  read -r -a labels <<< "${rest#*:}"
  echo
  echo "### $name (10 settings, 100 trials), against \`$base\`"
  summarize "$tmp/s" 3411 "$base" "${labels[@]}"
  echo
  echo "Ranked (tuning.md's rule: successes, then the median episodes over all trials, then the"
  echo "median of the won trials, then the settings' order):"
  echo
  echo "| rank | setting | won | median, all | median, won | episodes of the won trials |"
  echo "|---:|---|---:|---:|---:|---|"
  rank "$csv" 10 "${labels[@]}"
  echo
  awk -F, -v labs=" ${labels[*]} " 'NR > 1 && index(labs, " " $1 " ") { n++; w += ($6 == 1 && $7 <= 2000) }
    END { printf "The family: %d/%d won.\n", w, n }' "$csv"
done
csv=$here/confirm3431-trials.csv
[ -f "$csv" ] || exit 0
split "$csv" "$tmp/c"
mapfile -t labels < <(awk -F, 'NR > 1 && !seen[$1]++ { print $1 }' "$csv")
pg=$(printf '%s\n' "${labels[@]}" | grep '^pg' | head -1)
cac=$(printf '%s\n' "${labels[@]}" | grep -E '^(cac|lin)' | head -1)
echo
echo "## The confirmation: the family winners, root seed 3431 (never tuned on), cap 2000, 20 trials each"
summarize "$tmp/c" 3431 "$pg" "${labels[@]}"
echo
echo "Against \`$cac\`:"
summarize "$tmp/c" 3431 "$cac" "${labels[@]}" | awk '/^\| dt/ { on = 1 } on'
echo
echo "Episodes to success of the won trials:"
awk -F, 'NR > 1 && $6 == 1 { w[$1] = w[$1] " " $7 } END { for (s in w) print "- " s ":" w[s] }' \
  "$csv" | sort
# The learners run on both fresh seeds (3421: phase 2's trials.csv, 40 trials, grown from 20
# after its 20-trial table; 3431: 20), pooled under 3431's names.
split "$here/trials.csv" "$tmp/p2"
mkdir -p "$tmp/both"
for pair in cac-m0.5:cac-m0.5 twin-m0.5:twin16-m0.5 pg:pg-ref; do
  cp "$tmp/p2/${pair%%:*}.csv" "$tmp/both/${pair#*:}.3421.csv"
  cp "$tmp/c/${pair#*:}.csv" "$tmp/both/${pair#*:}.3431.csv"
done
echo
echo "## Both fresh seeds pooled: 3421 (40 trials, phase 2) and 3431 (20): 60 trials each"
"$CAC" summarize "cac-m0.5=$tmp/both/cac-m0.5.3421.csv" "cac-m0.5=$tmp/both/cac-m0.5.3431.csv" \
  "twin16-m0.5=$tmp/both/twin16-m0.5.3421.csv" "twin16-m0.5=$tmp/both/twin16-m0.5.3431.csv" \
  "pg-ref=$tmp/both/pg-ref.3421.csv" "pg-ref=$tmp/both/pg-ref.3431.csv" \
  --max-epochs 2000 --seed 3431 --baseline cac-m0.5 | sed '1d'
