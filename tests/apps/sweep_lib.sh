# Helpers sourced by the sweep_*.sh tests: the small sweeps they run and file comparisons.
# Test sweeps stay tiny (2 cores shared by everything): 2 algos x 2 dts x a few trials.
SWEEP_COMMON=(--algos cac,pg --seed 3 --quiet)
SWEEP_TRIALS=2
SWEEP_MAX_EPOCHS=5
SWEEP_ARGS=("${SWEEP_COMMON[@]}" --dts 0.02,0.01 --trials $SWEEP_TRIALS --max-epochs $SWEEP_MAX_EPOCHS)
# A longer sweep, so that a kill -9 lands while trials are still running.
SWEEP_LONG_ARGS=("${SWEEP_COMMON[@]}" --dts 0.02,0.01 --trials 8 --max-epochs 200)

# trials.csv without its 9th column, wall_s: the only one allowed to differ between runs.
strip_wall() { cut -d, -f1-8,10- "$1"; }

# same_results DIR_A DIR_B: trials.csv equal but for wall_s; summary.csv, summary.md,
# comparison.csv and sweep.json byte-identical.
same_results() {
  local a=$1 b=$2 f
  if ! diff <(strip_wall "$a/trials.csv") <(strip_wall "$b/trials.csv"); then
    echo "trials.csv differs between $a and $b (wall_s ignored)"; return 1
  fi
  for f in summary.csv summary.md comparison.csv sweep.json; do
    cmp -s "$a/$f" "$b/$f" || { echo "$f differs between $a and $b"; diff "$a/$f" "$b/$f"; return 1; }
  done
}

# data_rows FILE: rows of a CSV after its header.
data_rows() { if [ -f "$1" ]; then echo $(( $(wc -l <"$1") - 1 )); else echo 0; fi; }

# mpi_run N CMD...: CMD on N local ranks with $mpirun, as root too (CI runs as root) and on a
# machine with fewer cores than N.
mpi_run() {
  local n=$1; shift
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
    "$mpirun" --oversubscribe -np "$n" "$@"
}

# finished_rows DIR: trials DIR holds as finished, as --resume reads them: the rows of trials.csv
# and of the journal (trials.journal.csv, appended as each trial finishes), each trial once; a
# journal's last line without its newline (an append cut short) does not count.
finished_rows() {
  local f
  for f in "$1/trials.csv" "$1/trials.journal.csv"; do
    [ -s "$f" ] || continue
    if [ "$(tail -c 1 "$f" | od -An -tx1 | tr -d ' ')" = "0a" ]; then tail -n +2 "$f"
    else tail -n +2 "$f" | sed '$d'; fi
  done | cut -d, -f1-3 | sort -u | grep -c . || true
}
