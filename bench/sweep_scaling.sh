#!/usr/bin/env bash
# Tiny-trial sweeps (pg, dt 0.04, 1 epoch each: the sweep's own overhead dominates) on 2 threads
# and on `mpirun -np 2`, alternating in rounds, each MPI run's trials.csv checked against the
# threads run (but for wall_s); with --stats lines (rank 0's cost per trial, hand-out waits).
# Usage: bench/sweep_scaling.sh CAC_BIN [ROUNDS] [TRIALS...]   (default: 3 rounds of 16000)
# A second binary (REF_BIN=...) runs alongside for a before/after ratio. First, with mpicc,
# the launcher's floor: bench/mpi_hello.c (start, barrier, end) under `mpirun -np 2`, with
# Open MPI's default point-to-point layer and with the shared-memory one cac asks for.
set -uo pipefail
bin=$1; rounds=${2:-3}; shift 2 2>/dev/null || shift $#
sizes=("$@"); [ ${#sizes[@]} -gt 0 ] || sizes=(16000)
work=${WORK:-/tmp/cac_sweep_scaling}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
args=(--algos pg --dts 0.04 --max-epochs 1 --quiet)
strip() { cut -d, -f1-8,10- "$1"; }
now() { date +%s.%N; }
if command -v mpicc >/dev/null 2>&1; then
  hello=$(mktemp -d)
  mpicc -O2 -o "$hello/hello" "$(dirname "$0")/mpi_hello.c"
  for r in $(seq 1 "$rounds"); do
    for pml in default ob1; do
      opt=(); [ "$pml" = ob1 ] && opt=(--mca pml ob1)
      t0=$(now); out=$(mpirun --oversubscribe -np 2 "${opt[@]}" "$hello/hello"); t1=$(now)
      printf 'launcher floor, pml %s, round %s: mpirun -np 2 hello %.2f s, load %s\n' "$pml" "$r" \
        "$(echo "$t1 - $t0" | bc)" "$(cut -d' ' -f1 /proc/loadavg)"
      sed 's/^/    /' <<<"$out"
    done
  done
  rm -rf "$hello"
fi
for n in "${sizes[@]}"; do
  for r in $(seq 1 "$rounds"); do
    for b in "$bin" ${REF_BIN:-}; do
      tag=$([ "$b" = "$bin" ] && echo new || echo ref)
      stats=(); [ "$tag" = new ] && stats=(--stats)
      rm -rf "$work"; mkdir -p "$work"
      t0=$(now); "$b" sweep "${args[@]}" --trials "$n" --threads 2 --out "$work/t" "${stats[@]}" >/dev/null 2>"$work/t.err"; t1=$(now)
      mpirun --oversubscribe -np 2 "$b" sweep "${args[@]}" --trials "$n" --out "$work/m" "${stats[@]}" >/dev/null 2>"$work/m.err"; t2=$(now)
      same=$(diff -q <(strip "$work/t/trials.csv") <(strip "$work/m/trials.csv") >/dev/null && echo identical || echo DIFFERENT)
      printf '%s n=%s round %s: threads %.2f s, mpirun -np 2 %.2f s, ratio %.2f, trials.csv %s, load %s\n' \
        "$tag" "$n" "$r" "$(echo "$t1 - $t0" | bc)" "$(echo "$t2 - $t1" | bc)" \
        "$(echo "($t2 - $t1) / ($t1 - $t0)" | bc -l)" "$same" "$(cut -d' ' -f1 /proc/loadavg)"
      if [ "$tag" = new ]; then
        sed 's/^/    threads: /' "$work/t.err"
        sed 's/^/    mpi: /' "$work/m.err"
      fi
    done
  done
done
