#!/usr/bin/env bash
# SIGTERM mid-run to `mpirun -np 2 cac sweep`, as a batch system sends it at a time limit.
# (a) To every rank, as Slurm does to each task of a job step: the job exits 143 (128 + 15)
#     with rank 0's one line. (b) To mpirun alone (kill, timeout): Open MPI's mpirun then
#     aborts the job and exits 1 whatever the ranks return (its fixed code for a signalled
#     mpirun). Either way every trial finished before the signal is kept, no journal or temp file
#     is left, and `--resume` completes a trials.csv identical to a clean run's (but for wall_s).
# Usage: sweep_mpi_term.sh CAC_BIN MPIRUN WORK_DIR
set -uo pipefail
bin=$1; mpirun=$2; work=$3
source "$(dirname "$0")/sweep_lib.sh"
rm -rf "$work"; mkdir -p "$work"
# Learners that never learn: 16 trials of equal length, each a few tenths of a second.
long=("${SWEEP_COMMON[@]}" --dts 0.01 --trials 8 --max-epochs 1000 --set agent.actor.learning_rate=0)
"$bin" sweep "${long[@]}" --threads 2 --out "$work/clean" >/dev/null || exit 1
total=$(data_rows "$work/clean/trials.csv")

# term TARGET WANT_CODE: runs the MPI sweep into $work/TARGET, signals TARGET (ranks | mpirun)
# once 3 trials are on disk, and checks the exit code, the kept trials and the resume.
term() {
  local target=$1 want=$2 out="$work/$1"
  mpi_run 2 "$bin" sweep "${long[@]}" --out "$out" >/dev/null 2>"$work/$target.stderr" &
  local pid=$!
  for _ in $(seq 1 3000); do
    [ "$(finished_rows "$out")" -ge 3 ] && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.01
  done
  local before; before=$(finished_rows "$out")
  [ "$before" -ge 3 ] && [ "$before" -lt "$total" ] || { echo "$target: no cut mid-run ($before of $total)"; return 1; }
  # $pid is the subshell of mpi_run; mpirun is its child, the ranks are mpirun's children.
  local launcher; launcher=$(pgrep -P $pid)
  if [ "$target" = ranks ]; then kill -TERM $(pgrep -P "$launcher"); else kill -TERM "$launcher"; fi
  wait $pid
  local code=$?
  local after; after=$(finished_rows "$out")
  echo "SIGTERM to $target with $before of $total trials on disk: exit $code, $after kept"
  [ "$code" -eq "$want" ] || { echo "expected exit $want"; cat "$work/$target.stderr"; return 1; }
  [ "$after" -ge "$before" ] || { echo "trials lost: $before on disk before the signal, $after after"; return 1; }
  [ "$(data_rows "$out/trials.csv")" -eq "$after" ] || { echo "trials.csv lacks trials of the journal"; return 1; }
  [ ! -e "$out/trials.journal.csv" ] || { echo "journal left after a clean stop"; return 1; }
  ! ls "$out" | grep -q '\.tmp\.' || { echo "temp files left"; return 1; }
  "$bin" sweep --quiet --threads 2 --out "$out" --resume >/dev/null || return 1
  same_results "$work/clean" "$out"
}
term ranks 143 || exit 1
grep -q "cac: interrupted by SIGTERM; finished results are written" "$work/ranks.stderr" \
  || { echo "no interrupt line from rank 0:"; cat "$work/ranks.stderr"; exit 1; }
[ "$(grep -c '^cac:' "$work/ranks.stderr")" -eq 1 ] || { echo "more than rank 0's line"; cat "$work/ranks.stderr"; exit 1; }
term mpirun 1 || exit 1
