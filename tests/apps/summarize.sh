#!/usr/bin/env bash
# `cac summarize`: a sweep folder's trials.csv, read without its sweep.json but with the sweep's
# --seed and --max-epochs, prints the interval and comparison tables of the folder's summary.md
# (the same code, the same bootstrap seeds); a lower cap re-censors; a file given twice, a cap
# above the run's and other bad input exit 2 with one line naming the file, flag or value.
# Usage: summarize.sh CAC_BIN WORK_DIR
set -euo pipefail
bin=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
"$bin" sweep --algos cac,pg --dts 0.02,0.01 --trials 4 --max-epochs 60 --seed 5 --threads 2 \
  --quiet --out "$work/both" >/dev/null

"$bin" summarize "$work/both/trials.csv" --seed 5 --max-epochs 60 --csv "$work/cmp.csv" \
  >"$work/sum.md"
cmp "$work/cmp.csv" "$work/both/comparison.csv" || { echo "comparison.csv differs"; exit 1; }
# Its interval and comparison tables, not the last one (over successes only).
diff <(grep '^|' "$work/sum.md") \
     <(sed '/^Epochs to success over successful/,$d' "$work/both/summary.md" | grep '^|') \
  || { echo "tables differ from summary.md"; cat "$work/sum.md"; exit 1; }

# The two algorithms as two labelled files, pg the baseline: the cac rows keep their numbers.
grep -v '^pg,' "$work/both/trials.csv" >"$work/cac.csv"
grep -v '^cac,' "$work/both/trials.csv" >"$work/pg.csv"
"$bin" summarize "mine=$work/cac.csv" "theirs=$work/pg.csv" --seed 5 --max-epochs 60 \
  --baseline theirs >"$work/named.md"
diff <(grep '^| mine ' "$work/named.md" | sed 's/^| mine /| cac /') \
     <(grep '^| cac ' "$work/both/summary.md" | head -2) \
  || { echo "labelled rows differ"; cat "$work/named.md"; exit 1; }
grep -q '^| 0.02 | mine | ' "$work/named.md" || { echo "no comparison row"; exit 1; }

# A cap below the run's: nothing beyond 1 epoch is a success (4 is the least on paper2014).
"$bin" summarize "$work/both/trials.csv" --max-epochs 1 >"$work/cap1.md"
grep -q '^| cac | 0.02 | 0/4 | ' "$work/cap1.md" || { echo "re-censoring"; cat "$work/cap1.md"; exit 1; }

expect=$(dirname "$0")/expect_exit.sh
t="$work/both/trials.csv"
bash "$expect" 2 "nowhere.csv: no such file" -- "$bin" summarize "$work/nowhere.csv" --max-epochs 60
bash "$expect" 2 "sweep.json: not a trials.csv" -- "$bin" summarize "$work/both/sweep.json" --max-epochs 60
printf 'algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome\ncac,0.01,0,1,0,,60,600,0,stuck\n' >"$work/stuck.csv"
bash "$expect" 2 "stuck.csv line 2: a trial stuck after 60 epochs, fewer than --max-epochs 100" -- \
  "$bin" summarize "$work/stuck.csv" --max-epochs 100
bash "$expect" 2 "summarize: .* is given twice" -- "$bin" summarize "$t" "$t" --max-epochs 60
cp "$t" "$work/copy.csv"  # the same rows in another file
bash "$expect" 2 "trial seed [0-9]+ is already in cac at dt 0.02" -- \
  "$bin" summarize "$t" "$work/copy.csv" --max-epochs 60
# The whole argument, however deep the checkout: a path in a message keeps its end.
bash "$expect" 2 "summarize: '=.*/trials.csv' is not \[LABEL=\]TRIALS.csv" -- "$bin" summarize "=$t" --max-epochs 60
bash "$expect" 2 "--baseline: 'sarsa' is not one of 'cac', 'pg'" -- \
  "$bin" summarize "$t" --max-epochs 60 --baseline sarsa
bash "$expect" 2 "--seed" -- "$bin" summarize "$t" --max-epochs 60 --seed -3
bash "$expect" 2 "--max-epochs must be >= 1" -- "$bin" summarize "$t" --max-epochs 0
bash "$expect" 2 "--max-epochs" -- "$bin" summarize "$t"
printf 'algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome\n' >"$work/empty.csv"
bash "$expect" 2 "empty.csv: no trials" -- "$bin" summarize "$work/empty.csv" --max-epochs 60
printf 'algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome\ncac,0.01,0,1,1,x,5,5,0,success\n' >"$work/bad.csv"
bash "$expect" 2 "bad.csv line 2: bad epochs_to_success 'x'" -- "$bin" summarize "$work/bad.csv" --max-epochs 60
echo "summarize: ok"
