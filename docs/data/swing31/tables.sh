#!/usr/bin/env bash
# Item 3's table from trials.csv here (`cac summarize`, baseline pg, then cac-m0.5).
# Usage: [CAC=build/apps/cac] docs/data/swing31/tables.sh > docs/data/swing31/tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
table() {  # table NAME MAX_TRIAL: the trials below MAX_TRIAL of each learner
  mkdir -p "$tmp/$1"
  awk -F, -v dir="$tmp/$1" -v max="$2" 'NR == 1 { sub(/^setting,/, ""); header = $0; next }
    $4 < max { s = $1; sub(/^[^,]*,/, ""); f = dir "/" s ".csv"
      if (!(f in seen)) { print header > f; seen[f] = 1 } print >> f }' "$here/trials.csv"
  args=()
  for f in "$tmp/$1"/*.csv; do args+=("$(basename "$f" .csv)=$f"); done
  "$CAC" summarize "${args[@]}" --max-epochs 2000 --seed 3421 --baseline pg | sed '1d'
  echo
  echo "Against cac-m0.5:"
  "$CAC" summarize "${args[@]}" --max-epochs 2000 --seed 3421 --baseline cac-m0.5 | sed '1d' |
    awk '/^\| dt/ { on = 1 } on'
}
echo "## Swing-up, dt 0.01, root seed 3421 (never tuned on), cap 2000: the planned 20 trials each"
table first20 20
echo
echo "## The same, cac-m0.5, pg and twin-m0.5 grown to 40 (trials 20-39, decided after the 20)"
table all 40
echo
echo "Episodes to success of the won trials:"
awk -F, 'NR > 1 && $6 == 1 { w[$1] = w[$1] " " $7 } END { for (s in w) print "- " s ":" w[s] }' \
  "$here/trials.csv" | sort
