#!/usr/bin/env bash
# A rank that dies mid-sweep (rank 1 kills itself with SIGKILL when handed its 2nd trial, via
# a test hook) ends the MPI run with a non-zero exit and mpirun's message naming the rank;
# every trial that reached rank 0 is on disk (trials.csv or the journal), and `--resume` without
# MPI then completes the sweep with the same results as a clean run (but for wall_s).
# Usage: sweep_mpi_die.sh CAC_BIN MPIRUN WORK_DIR
set -euo pipefail
bin=$1; mpirun=$2; work=$3
source "$(dirname "$0")/sweep_lib.sh"
rm -rf "$work"; mkdir -p "$work"
kill_after=1  # early: rank 0 alone must not finish the sweep before rank 1 gets its 2nd trial

"$bin" sweep "${SWEEP_LONG_ARGS[@]}" --threads 2 --out "$work/clean" >/dev/null
set +e
CAC_TEST_MPI_KILL_RANK1_AFTER=$kill_after \
  mpi_run 2 "$bin" sweep "${SWEEP_LONG_ARGS[@]}" --out "$work/died" >/dev/null 2>"$work/died.stderr"
rc=$?
set -e
[ "$rc" -ne 0 ] || { echo "the run with a dead rank exited 0"; exit 1; }
grep -q "rank 1" "$work/died.stderr" || { echo "no message naming rank 1:"; cat "$work/died.stderr"; exit 1; }
# Rank 1 got its 2nd trial only after rank 0 had written its 1st result.
rows=$(finished_rows "$work/died")
[ "$rows" -ge "$kill_after" ] || { echo "only $rows trials kept, expected >= $kill_after"; exit 1; }
echo "rank 1 died (exit $rc) with $rows of $(data_rows "$work/clean/trials.csv") trials written"

"$bin" sweep --quiet --threads 2 --out "$work/died" --resume >/dev/null
same_results "$work/clean" "$work/died"
