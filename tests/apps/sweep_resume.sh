#!/usr/bin/env bash
# `cac sweep --resume` finishes an interrupted sweep without redoing finished trials, and the
# result equals an uninterrupted run (but for wall_s): after a truncated trials.csv and after a
# kill -9 mid-sweep. Also: an existing sweep is refused without --resume, a resume with a
# different configuration is refused naming the difference, and a resume with more --trials
# grows the sweep.
# Usage: sweep_resume.sh CAC_BIN WORK_DIR
set -euo pipefail
bin=$1; work=$2
source "$(dirname "$0")/sweep_lib.sh"
rm -rf "$work"; mkdir -p "$work"
expect=$(dirname "$0")/expect_exit.sh

"$bin" sweep "${SWEEP_ARGS[@]}" --threads 2 --out "$work/full" >/dev/null
total=$(data_rows "$work/full/trials.csv")

# 1. Simulated interruption: keep sweep.json and the first 3 finished trials only.
mkdir -p "$work/cut"
cp "$work/full/sweep.json" "$work/cut/"
head -4 "$work/full/trials.csv" >"$work/cut/trials.csv"
# Only --out and --resume: the other flags come from the stored sweep.json.
out=$("$bin" sweep --quiet --threads 2 --out "$work/cut" --resume)
echo "$out" | grep -q "($((3)) from a previous run, $((total - 3)) run now" \
  || { echo "resume did not skip the 3 finished trials: $out"; exit 1; }
same_results "$work/full" "$work/cut"

# 2. Real interruption: kill -9 once some trials are written, then resume. (Results are
# rewritten at most every half second, so the first rows appear after about that long.)
"$bin" sweep "${SWEEP_LONG_ARGS[@]}" --threads 2 --out "$work/long" >/dev/null
long_total=$(data_rows "$work/long/trials.csv")
# Started from a subshell so that this shell does not report the killed job.
pid=$( ("$bin" sweep "${SWEEP_LONG_ARGS[@]}" --threads 2 --out "$work/killed" >/dev/null 2>&1 &
        echo $!) )
for _ in $(seq 1 2000); do
  if [ "$(data_rows "$work/killed/trials.csv")" -ge 1 ] || ! kill -0 "$pid" 2>/dev/null; then break; fi
  sleep 0.005
done
if kill -9 "$pid" 2>/dev/null; then
  echo "killed with $(data_rows "$work/killed/trials.csv") of $long_total trials written"
else
  echo "note: the sweep finished before the kill; resume is then a no-op"
fi
# Wait for it to be gone (bounded: an unreaped zombie would still answer kill -0).
for _ in $(seq 1 300); do kill -0 "$pid" 2>/dev/null || break; sleep 0.01; done
"$bin" sweep "${SWEEP_LONG_ARGS[@]}" --threads 2 --out "$work/killed" --resume >/dev/null
same_results "$work/long" "$work/killed"
if ls "$work/killed" | grep -q '\.tmp\.'; then echo "stale temp files left"; exit 1; fi

# 3. Refusals (exit 2, one stderr line naming the problem).
bash "$expect" 2 "already holds a sweep.*--resume" -- "$bin" sweep "${SWEEP_ARGS[@]}" --out "$work/full"
other=("$bin" sweep "${SWEEP_COMMON[@]}" --out "$work/full" --resume)
bash "$expect" 2 "--resume: .*sweep.json differs from this sweep at 'trials' \(stored 2, requested 1\)" -- \
  "${other[@]}" --dts 0.02,0.01 --trials 1 --max-epochs $SWEEP_MAX_EPOCHS
bash "$expect" 2 "--resume: .*sweep.json differs from this sweep at 'max_epochs'" -- \
  "${other[@]}" --dts 0.02,0.01 --trials $SWEEP_TRIALS --max-epochs 7
bash "$expect" 2 "--resume: .*sweep.json differs from this sweep at 'dts\[1\]'" -- \
  "${other[@]}" --dts 0.02,0.011 --trials $SWEEP_TRIALS --max-epochs $SWEEP_MAX_EPOCHS
# A --set changes every algorithm's effective configuration: named down to the key.
bash "$expect" 2 "--resume: .*sweep.json differs from this sweep at 'configs.cac.task.a_max' \(stored 10.0, requested 9.0\)" -- \
  "${other[@]}" --dts 0.02,0.01 --trials $SWEEP_TRIALS --max-epochs $SWEEP_MAX_EPOCHS --set task.a_max=9
# Refusals leave the sweep untouched.
same_results "$work/full" "$work/cut"

# 4. --resume with more --trials grows the sweep: the same as running the larger one at once.
more=("${SWEEP_COMMON[@]}" --dts 0.02,0.01 --trials 3 --max-epochs $SWEEP_MAX_EPOCHS)
"$bin" sweep "${more[@]}" --threads 2 --out "$work/cut" --resume >/dev/null
"$bin" sweep "${more[@]}" --threads 1 --out "$work/three" >/dev/null
same_results "$work/three" "$work/cut"
echo "resume ok"
