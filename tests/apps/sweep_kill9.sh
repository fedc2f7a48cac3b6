#!/usr/bin/env bash
# kill -9 at random moments (seeded, so a failure replays): the threaded sweep, and rank 0 of
# `mpirun -np 2 cac sweep` (mpirun then ends rank 1). After each kill no trial that was on disk
# before it is lost, trials.csv is whole, and `--resume` reads the folder; resumed and killed
# again until done, the sweep equals a clean run (trials.csv but for wall_s, summaries exactly).
# Usage: sweep_kill9.sh CAC_BIN WORK_DIR MODE [MPIRUN]   (MODE: threads | mpi)
set -uo pipefail
bin=$1; work=$2; mode=$3; mpirun=${4:-}
source "$(dirname "$0")/sweep_lib.sh"
rm -rf "$work"; mkdir -p "$work"
RANDOM=22  # the kill moments
kills=5
# Many short trials: rewrites of trials.csv, journal appends and hand-outs all under way.
args=(--algos cac,pg --seed 5 --quiet --dts 0.02,0.01 --trials 100 --max-epochs 40)
"$bin" sweep "${args[@]}" --threads 2 --out "$work/clean" >/dev/null || exit 1
total=$(data_rows "$work/clean/trials.csv")
out="$work/killed"

resume=()
for k in $(seq 1 $kills); do
  [ -e "$out/sweep.json" ] && resume=(--resume)
  if [ "$mode" = mpi ]; then
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "$mpirun" --oversubscribe -np 2 \
      "$bin" sweep "${args[@]}" "${resume[@]}" --out "$out" >/dev/null 2>&1 &
  else
    "$bin" sweep "${args[@]}" "${resume[@]}" --threads 2 --out "$out" >/dev/null 2>&1 &
  fi
  waitpid=$!
  # Under way (a trial more on disk than before), then 0.00 .. 0.49 s more.
  base=$(finished_rows "$out")
  for _ in $(seq 1 2000); do
    [ "$(finished_rows "$out")" -gt "$base" ] && break
    kill -0 $waitpid 2>/dev/null || break
    sleep 0.005
  done
  sleep "0.$(printf '%02d' $(( RANDOM % 50 )))"
  victim=$waitpid
  if [ "$mode" = mpi ]; then  # rank 0: the oldest of mpirun's children
    victim=$(pgrep -o -P "$waitpid") || { wait $waitpid; echo "kill $k: the sweep had finished (exit $?)"; break; }
  fi
  before=$(finished_rows "$out")
  if ! kill -9 "$victim" 2>/dev/null; then wait $waitpid; echo "kill $k: the sweep had finished (exit $?)"; break; fi
  wait $waitpid 2>/dev/null
  after=$(finished_rows "$out")
  echo "kill $k: $before of $total trials on disk before, $after after"
  [ "$after" -ge "$before" ] || { echo "kill -9 lost trials"; exit 1; }
  if [ -e "$out/trials.csv" ]; then
    [ "$(tail -c 1 "$out/trials.csv" | od -An -tx1 | tr -d ' ')" = "0a" ] || { echo "trials.csv cut"; exit 1; }
  fi
done
[ -e "$out/sweep.json" ] || { echo "the sweep never started"; exit 1; }
"$bin" sweep --quiet --threads 2 --out "$out" --resume >/dev/null || { echo "resume failed"; exit 1; }
same_results "$work/clean" "$out" || exit 1
! ls "$out" | grep -q -e '\.tmp\.' -e journal || { echo "temp files or journal left"; exit 1; }
echo "$mode: $kills kills at random moments, nothing lost"
