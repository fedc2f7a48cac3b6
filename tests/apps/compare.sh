#!/usr/bin/env bash
# `cac compare`: two folders of one plan compare like one sweep with both algorithms (same
# intervals, same comparison table); a folder compared with its re-run labels DIR:algo; plans
# that differ in more than the algorithms are refused with exit 2 and one line naming the key.
# Usage: compare.sh CAC_BIN WORK_DIR
set -euo pipefail
bin=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
args=(--dts 0.02,0.01 --trials 3 --max-epochs 60 --seed 5 --threads 2 --quiet)

"$bin" sweep --algos cac,pg "${args[@]}" --out "$work/both" >/dev/null
"$bin" sweep --algos cac "${args[@]}" --out "$work/cac" >/dev/null
"$bin" sweep --algos pg "${args[@]}" --out "$work/pg" >/dev/null

# Seeds depend on (seed, algo, dt, trial) only, so the two one-algorithm folders hold the
# trials of the two-algorithm one: the comparison must be the one its summary.md printed.
"$bin" compare "$work/cac" "$work/pg/" --csv "$work/cmp.csv" >"$work/cmp.md"
cmp "$work/cmp.csv" "$work/both/comparison.csv" || { echo "comparison.csv differs"; exit 1; }
grep -q '^| 0.02 | pg | ' "$work/cmp.md" || { echo "comparison table missing"; cat "$work/cmp.md"; exit 1; }
# The interval table's rows equal those of the folder's own summary.md.
diff <(grep '^| cac \|^| pg ' "$work/cmp.md") \
     <(grep '^| cac \|^| pg ' "$work/both/summary.md" | head -4) \
  || { echo "interval rows differ from summary.md"; exit 1; }

# The same algorithm in two folders: labelled by folder; a sweep against itself has ratio 1.
"$bin" compare "$work/both" "$work/pg" --baseline "$work/pg:pg" >"$work/self.md"
grep -q "| 0.02 | $work/both:pg | 1 \[" "$work/self.md" \
  || { echo "DIR:algo labels or self ratio wrong"; cat "$work/self.md"; exit 1; }

# Refusals: exit 2 and one line naming the difference, the file or the label.
"$bin" sweep --algos pg --dts 0.02,0.01 --trials 3 --max-epochs 50 --seed 5 --quiet \
  --out "$work/other" >/dev/null
expect=$(dirname "$0")/expect_exit.sh
bash "$expect" 2 "different sweeps: 'max_epochs' is 60 against 50" -- \
  "$bin" compare "$work/cac" "$work/other"
bash "$expect" 2 "nowhere/sweep.json" -- "$bin" compare "$work/cac" "$work/nowhere"
bash "$expect" 2 "^cac: error: compare: give one or more sweep folders" -- "$bin" compare
bash "$expect" 2 "--baseline: 'sarsa' is not one of" -- "$bin" compare "$work/cac" --baseline sarsa
echo '{"algos": 3}' >"$work/bad.json"; mkdir -p "$work/bad"; mv "$work/bad.json" "$work/bad/sweep.json"
bash "$expect" 2 "bad/sweep.json: not a sweep configuration" -- "$bin" compare "$work/bad"
echo "compare: ok"
