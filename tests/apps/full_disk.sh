#!/usr/bin/env bash
# A full disk or an unwritable output: exit 1, one stderr line naming the file, and no corrupt
# or temporary file left. The disk is a small tmpfs in a private mount namespace (unshare -rm);
# without one the test is skipped (exit 77).
# Usage: full_disk.sh CAC_BIN WORK_DIR CASE   (CASE: results | train_plot | sweep_plot | cues_plot
#        | replay_stdout)
set -u
bin=$1; work=$2; case=$3
expect=$(dirname "$0")/expect_exit.sh
rm -rf "$work"; mkdir -p "$work"
if [ "$case" = replay_stdout ]; then
  # /dev/full as stdout: the trajectory cannot be written.
  printf '1\n2\n' >"$work/forces.txt"
  err=$("$bin" replay --state 0,0,0,0 --forces "$work/forces.txt" --step 0.01 2>&1 >/dev/full)
  code=$?
  [ $code -eq 1 ] || { echo "expected exit 1 writing to /dev/full, got $code: $err"; exit 1; }
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || { echo "expected one line: $err"; exit 1; }
  printf '%s\n' "$err" | grep -q "stdout" || { echo "message does not name stdout: $err"; exit 1; }
  exit 0
fi
if ! unshare -rm true 2>/dev/null; then echo "no unshare -rm: skipped"; exit 77; fi
# Runs CMD with its output folder on a tmpfs of SIZE inside a private mount namespace.
on_small_disk() {
  local size=$1; shift
  unshare -rm bash -c 'mount -t tmpfs -o size="$1" tmpfs "$2" || exit 99; shift 2; "$@"' _ \
    "$size" "$work/disk" "$@"
}
mkdir -p "$work/disk"
check_clean() {  # no temporary file and no empty or partial PNG left in $1
  if find "$1" -name '*.tmp.*' | grep -q .; then echo "temp files left:"; find "$1" -name '*.tmp.*'; return 1; fi
  for f in "$1"/*.png; do
    [ -e "$f" ] || continue
    tail -c 12 "$f" | od -An -tx1 | tr -d ' \n' | grep -q '0000000049454e44ae426082$' \
      || { echo "corrupt $f left"; return 1; }
  done
}
# Inside the namespace: run, then list what the disk holds (the mount vanishes with it).
run_case() {  # size pattern files_that_must_exist... -- command...
  local size=$1 pattern=$2; shift 2
  local must=()
  while [ "$1" != "--" ]; do must+=("$1"); shift; done
  shift
  cat >"$work/inner.sh" <<INNER
set -u
bash "$expect" 1 "$pattern" -- "\$@" || exit 1
$(declare -f check_clean)
check_clean "$work/disk/out" || exit 1
for f in ${must[*]:-}; do [ -s "$work/disk/out/\$f" ] || { echo "missing \$f"; exit 1; }; done
exit 0
INNER
  on_small_disk "$size" bash "$work/inner.sh" "$@"
}
case $case in
  results)  # nothing fits: the first file written (config.json) fails, named
    run_case 4k "write failed for .*/disk/out/(config.json|epochs.csv)$" -- "$bin" train --max-epochs 2 --quiet --out "$work/disk/out" ;;
  train_plot)  # the results fit (5 pages of 4k), the plot (about 14k) does not
    command -v gnuplot >/dev/null || { echo "no gnuplot: skipped"; exit 77; }
    run_case 28k "learning_curve.png" result.json policy.json epochs.csv -- \
      "$bin" train --max-epochs 2 --quiet --out "$work/disk/out" ;;
  sweep_plot)
    command -v gnuplot >/dev/null || { echo "no gnuplot: skipped"; exit 77; }
    run_case 36k "fig2.png" trials.csv summary.csv sweep.json -- \
      "$bin" sweep --algos cac --dts 0.02 --trials 1 --max-epochs 2 --threads 1 --quiet \
      --out "$work/disk/out" ;;
  cues_plot)
    command -v gnuplot >/dev/null || { echo "no gnuplot: skipped"; exit 77; }
    run_case 40k "fig3.png" td.csv result.json -- \
      "$bin" cues --critic cascade --nets 1 --early 1 --late 2 --quiet --out "$work/disk/out" ;;
  *) echo "unknown case $case"; exit 2 ;;
esac
