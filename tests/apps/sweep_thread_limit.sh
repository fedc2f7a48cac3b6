#!/usr/bin/env bash
# A sweep whose worker threads cannot all start (a process limit): exit 1 with one line naming
# --threads, how many started and the reason, before any trial ran; the readable files then
# hold what the folder held (here nothing), never an empty sweep beside a full journal.
# Usage: sweep_thread_limit.sh CAC_BIN WORK_DIR. Skipped (77) where no process limit binds: root
# ignores RLIMIT_NPROC, so root runs it as nobody (setpriv), if it can.
set -u
bin=$1; work=$2
rm -rf "$work"; mkdir -p "$work"; chmod 777 "$work"
run=(prlimit --nproc=40)
if [ "$(id -u)" -eq 0 ]; then
  command -v setpriv >/dev/null || { echo "skipped: no setpriv"; exit 77; }
  run=(setpriv --reuid 65534 --regid 65534 --clear-groups "${run[@]}")
fi
command -v prlimit >/dev/null || { echo "skipped: no prlimit"; exit 77; }
# nobody's other processes count against the limit too: skip if it cannot even start cac.
"${run[@]}" "$bin" --version >/dev/null 2>&1 || { echo "skipped: cac cannot run limited"; exit 77; }
"${run[@]}" "$bin" sweep --algos cac --dts 0.02 --trials 300 --max-epochs 1 --threads 1000 \
  --quiet --out "$work/s" >/dev/null 2>"$work/err"
code=$?
[ $code -eq 1 ] || { echo "expected exit 1, got $code"; cat "$work/err"; exit 1; }
[ "$(wc -l <"$work/err")" -eq 1 ] || { echo "expected one stderr line:"; cat "$work/err"; exit 1; }
grep -Eq '^cac: failure: --threads 1000: only [0-9]+ of the 300 worker threads needed could be started \(.*\); no trial was run \(give --threads [0-9]+ or fewer\)$' \
  "$work/err" || { echo "unexpected message:"; cat "$work/err"; exit 1; }
[ ! -e "$work/s/trials.journal.csv" ] || { echo "journal left beside the readable files"; exit 1; }
[ "$(wc -l <"$work/s/trials.csv")" -eq 1 ] || { echo "trials.csv holds trials"; exit 1; }
# The count it names works.
n=$(sed -E 's/.*give --threads ([0-9]+) or fewer.*/\1/' "$work/err")
"${run[@]}" "$bin" sweep --resume --threads "$n" --quiet --out "$work/s" >/dev/null \
  || { echo "--threads $n failed too"; exit 1; }
[ "$(wc -l <"$work/s/trials.csv")" -eq 301 ] || { echo "the resumed sweep is incomplete"; exit 1; }
echo "sweep_thread_limit: ok"
