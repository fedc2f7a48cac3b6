#!/usr/bin/env bash
# Phase 3's tables (`cac summarize`): the screen by family, each against its reference setting,
# with the ranking of tuning.md's rule, then the confirmation on root seed 3431.
# Usage: [CAC=build/apps/cac] docs/data/swing31/screen-tables.sh > docs/data/swing31/screen-tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
split() {  # split CSV DIR: one trials.csv per setting (label first in CSV) into DIR
  mkdir -p "$2"
  awk -F, -v dir="$2" 'NR == 1 { sub(/^setting,/, ""); header = $0; next }
    { s = $1; sub(/^[^,]*,/, ""); f = dir "/" s ".csv"
      if (!(f in seen)) { print header > f; seen[f] = 1 } print >> f }' "$1"
}
summarize() {  # summarize DIR SEED BASELINE LABEL...: the interval and comparison tables
  local dir=$1 seed=$2 base=$3 args=()
  shift 3
  for l in "$@"; do args+=("$l=$dir/$l.csv"); done
  "$CAC" summarize "${args[@]}" --max-epochs 2000 --seed "$seed" --baseline "$base" | sed '1d'
}
rank() {  # rank CSV LABEL...: successes, then the median of all (failure 1e9), then the won's
  local csv=$1
  shift
  awk -F, -v labs="$*" 'NR > 1 { n[$1]++; e = ($6 == 1 && $7 <= 2000) ? $7 : 1e9; v[$1, n[$1]] = e
      if (e < 1e9) { w[$1]++; won[$1] = won[$1] " " $7 } }
    function med(lab, won_only,   a, i, j, t, m) {
      m = 0; for (i = 1; i <= n[lab]; i++) if (!won_only || v[lab, i] < 1e9) a[++m] = v[lab, i]
      for (i = 2; i <= m; i++) { t = a[i]; for (j = i - 1; j > 0 && a[j] > t; j--) a[j + 1] = a[j]; a[j + 1] = t }
      if (m == 0) return 1e9
      return m % 2 ? a[(m + 1) / 2] : (a[m / 2] + a[m / 2 + 1]) / 2 }
    END { k = split(labs, L, " "); for (i = 1; i <= k; i++) { l = L[i]
      printf "%d|%s|%s|%d|%s|%s\n", w[l] + 0, med(l, 0), med(l, 1), i, l, won[l] } }' "$csv" |
    sort -t'|' -k1,1nr -k2,2n -k3,3n -k4,4n |
    awk -F'|' '{ m = $2 >= 1e9 ? ">2000" : $2; mw = $3 >= 1e9 ? "–" : $3
      printf "| %d | `%s` | %s/%d | %s | %s |%s |\n", NR, $5, $1, 10, m, mw, $6 }'
}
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
  rank "$csv" "${labels[@]}"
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
