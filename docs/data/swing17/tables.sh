#!/usr/bin/env bash
# Phase 14's tables (`cac summarize`): the step-schedule screen by family on the tuning root seed
# 3411, each family's bounded B 8 base (phase 5's rows, docs/data/swing12/screen-trials.csv)
# with its four caught settings, ranked by tuning.md's rule; then the confirmation on root seed
# 3601 if it has run, with its pairs (pairs.py), the preset's own run on 3611 and the second
# confirmation on 3621 with the pairs of both, and the pools over six fresh seeds (pool.py), each
# if it has run.
# Usage: [CAC=build/apps/cac] docs/data/swing17/tables.sh > docs/data/swing17/tables.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$here/../swing31/table-lib.sh"
echo "## The step-schedule screen: swing-up, dt 0.01, root seed 3411 (the tuning seed), cap 2000, 10 trials per setting"
echo
echo "c6, c9: the actor's step 3 until the first exploring episode with return G >= 6 (9), then 1;"
echo "-e0.3: then 0.3. Each base's row is phase 5's (docs/data/swing12/screen-trials.csv)."
bounded_screen "$here" "step-schedule" c6 c9 c6-e0.3 c9-e0.3
lost_steps "$tmp/screen.csv"
csv=$here/confirm3601-trials.csv
[ -f "$csv" ] || exit 0
confirmation "$csv" "$tmp/c" 3601 -c
echo
echo "### The pairs on 3601: each trial seed with its base and with the caught setting"
echo
/usr/bin/python3 "$here/pairs.py" "$csv"
csv=$here/run3611-trials.csv
[ -f "$csv" ] || exit 0
split "$csv" "$tmp/r"
echo
echo "## The preset's own run: root seed 3611 (never tuned on), cap 2000, 20 trials each"
summarize "$tmp/r" 3611 cac-bounded-swingup-caught cac-bounded-swingup-caught \
  cac-bounded-swingup-gated twin-m0.5-b8-c6 pg-s0.2-b8-c9
echo
echo "Episodes to success of the won trials:"
awk -F, 'NR > 1 && $6 == 1 { w[$1] = w[$1] " " $7 } END { for (s in w) print "- " s ":" w[s] }' \
  "$csv" | sort
csv=$here/confirm3621-trials.csv
[ -f "$csv" ] || exit 0
confirmation "$csv" "$tmp/c2" 3621 -c
echo
echo "### The pairs of both confirmations, 3601 and 3621"
echo
/usr/bin/python3 "$here/pairs.py" <(cat "$here/confirm3601-trials.csv"; tail -n +2 "$csv")
[ -f "$here/more3651-trials.csv" ] || exit 0
echo
echo "## The caught learners on six fresh root seeds (pool.py), 20 trials per seed, cap 2000"
echo
/usr/bin/python3 "$here/pool.py" 3601="$here/confirm3601-trials.csv" 3611="$here/run3611-trials.csv" \
  3621="$here/confirm3621-trials.csv" 3631="$here/more3631-trials.csv" \
  3641="$here/more3641-trials.csv" 3651="$here/more3651-trials.csv"
