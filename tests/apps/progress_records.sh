#!/usr/bin/env bash
# With stderr to a file (a batch job's log), a long command prints one progress record per
# --progress-interval: "cac CMD: DONE/TOTAL UNIT, RATE UNIT/s, ETA ..." (done never going back,
# total fixed); with --quiet it prints none; a bad interval exits 2 naming the flag.
# Usage: progress_records.sh CAC_BIN WORK_DIR CASE [SIZE]
#   CASE: train | sweep | cues | render; SIZE: large (default; an optimized binary) | small (an
#   -O0 or sanitizer build, about 100x slower)
set -u
bin=$1; work=$2; case=$3; size=${4:-large}
here=$(dirname "$0")
rm -rf "$work"; mkdir -p "$work"
interval=0.2  # records 5 times a second: 8 or more within each case's 2-4 s of work on an idle machine
case $size in
  large) epochs=15000; nets=150; seconds=200 ;;
  small) epochs=3000; nets=8; seconds=60 ;;
  *) echo "unknown size $size"; exit 2 ;;
esac

case $case in
  # Learners that never learn run to their epoch cap: long enough for a few records.
  train) cmd=(train --algo pg --max-epochs $epochs --set agent.actor.learning_rate=0 --out "$work/o")
         unit=epochs ;;
  sweep) cmd=(sweep --algos pg --dts 0.01 --trials 8 --max-epochs 1500 --threads 2
              --set agent.actor.learning_rate=0 --out "$work/o")
         unit=trials ;;
  cues)  cmd=(cues --critic both --nets $nets --out "$work/o"); unit=nets ;;
  render) cmd=(render --policy "$here/../data/cartpole_policy.json" --seconds $seconds --fps 20
               --width 64 --height 48 --msaa 0 --out "$work/o")
          unit=frames ;;
  *) echo "unknown case $case"; exit 2 ;;
esac

"$bin" "${cmd[@]}" --progress-interval $interval >/dev/null 2>"$work/stderr" \
  || { echo "$case failed:"; cat "$work/stderr"; exit 1; }
pattern="^cac $case: [0-9]+/[0-9]+ $unit(, [0-9.e+-]+ $unit/s, ETA (at most )?[0-9hms]+|, [0-9hms]+ in, none finished yet)\$"
records=$(grep -cE "$pattern" "$work/stderr")
[ "$records" -ge 2 ] || { echo "$case: $records records, expected >= 2:"; cat "$work/stderr"; exit 1; }
# Nothing else but records (and, for train, no warning either: gnuplot is optional, so
# warnings lines are let through), counts that never go back and one total.
grep -vE "$pattern" "$work/stderr" | grep -v "warning" && { echo "$case: other lines on stderr"; exit 1; }
grep -E "$pattern" "$work/stderr" | sed -E 's/^[^:]*: ([0-9]+)\/([0-9]+).*/\1 \2/' \
  | awk 'NR > 1 && ($1 < done || $2 != total) { bad = 1 } { done = $1; total = $2 } END { exit bad }' \
  || { echo "$case: counts went back or the total changed:"; cat "$work/stderr"; exit 1; }
echo "$case: $records records, e.g. $(head -1 "$work/stderr")"

rm -rf "$work/o"
"$bin" "${cmd[@]}" --progress-interval $interval --quiet >/dev/null 2>"$work/quiet.stderr" \
  || { echo "$case --quiet failed"; exit 1; }
[ ! -s "$work/quiet.stderr" ] || { echo "$case --quiet printed:"; cat "$work/quiet.stderr"; exit 1; }

for bad in 0 -1 abc nan 1e9; do
  rm -rf "$work/o"
  bash "$here/expect_exit.sh" 2 "--progress-interval" -- "$bin" "${cmd[@]}" --progress-interval "$bad" \
    >/dev/null || { echo "$case: --progress-interval $bad not refused"; exit 1; }
done
echo "$case: --quiet silent, bad intervals refused"
