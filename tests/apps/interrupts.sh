#!/usr/bin/env bash
# SIGINT and SIGTERM during a long command: it stops within a second, exits 130 or 143 with one
# stderr line, keeps what finished, and leaves no temporary or half-written file; an
# interrupted sweep finished with --resume equals an uninterrupted one (but for wall_s).
# Usage: interrupts.sh CAC_BIN WORK_DIR CASE   (CASE: train | sweep | cues | render)
set -u
bin=$1; work=$2; case=$3
here=$(dirname "$0")
source "$here/sweep_lib.sh"
rm -rf "$work"; mkdir -p "$work"
max_ms=1000  # the promise: stopped within a second of the signal

# interrupt SIGNAL CODE WAIT_FOR -- CMD...: starts CMD, waits until the file WAIT_FOR exists
# (the command is under way) and 0.3 s more, sends SIGNAL and checks the exit code, the time
# and stderr. With READY_ROWS=N set, it waits instead until the CSV WAIT_FOR has N data rows,
# and signals at once: a cut at a known point, however fast the machine.
interrupt() {
  local sig=$1 want=$2 ready=$3; shift 4
  "$@" >"$work/stdout" 2>"$work/stderr" &
  local pid=$!
  local rows=${READY_ROWS:-0}
  under_way() { [ -e "$ready" ] && [ "$(data_rows "$ready")" -ge "$rows" ]; }
  for _ in $(seq 1 6000); do under_way && break; kill -0 $pid 2>/dev/null || break; sleep 0.01; done
  under_way || { echo "never got under way ($ready, $rows rows)"; cat "$work/stderr"; return 1; }
  [ "$rows" -gt 0 ] || sleep 0.3
  kill -0 $pid 2>/dev/null || { echo "finished before the signal: make the case longer"; return 1; }
  local t0; t0=$(date +%s%N)
  kill "-$sig" $pid
  wait $pid
  local code=$?
  local ms=$(( ($(date +%s%N) - t0) / 1000000 ))
  echo "$case: SIG$sig -> exit $code after $ms ms"
  [ $code -eq "$want" ] || { echo "expected exit $want"; cat "$work/stderr"; return 1; }
  [ $ms -le $max_ms ] || { echo "took $ms ms to stop (limit $max_ms)"; return 1; }
  [ "$(wc -l <"$work/stderr")" -eq 1 ] || { echo "expected one stderr line:"; cat "$work/stderr"; return 1; }
  grep -q "interrupted by SIG$sig" "$work/stderr" || { cat "$work/stderr"; return 1; }
}
no_temps() {
  if find "$1" -name '*.tmp.*' | grep -q .; then echo "temp files left:"; find "$1" -name '*.tmp.*'; return 1; fi
}
whole_csv() {  # header and rows, each line complete
  [ -s "$1" ] && [ "$(tail -c 1 "$1" | od -An -tx1 | tr -d ' ')" = "0a" ] || { echo "$1 missing or cut"; return 1; }
}

case $case in
  train)
    # A learner that never learns (zero step size): epochs fail quickly, forever.
    interrupt INT 130 "$work/train/config.json" -- "$bin" train --algo pg --max-epochs 100000000 \
      --set agent.actor.learning_rate=0 --quiet --out "$work/train" || exit 1
    whole_csv "$work/train/epochs.csv" || exit 1
    [ "$(head -1 "$work/train/epochs.csv")" = "epoch,steps,balanced_s,outcome,return,failure" ] || exit 1
    [ ! -e "$work/train/result.json" ] || { echo "an interrupted trial has no result"; exit 1; }
    no_temps "$work/train" ;;
  sweep)
    # Learners that never learn (zero actor step) run every trial to its epoch cap: eight
    # trials of equal length. The signal comes as the first row is written, so on any machine
    # six or more trials are still to run: the cut is mid-sweep, and --resume must finish it.
    long=("${SWEEP_COMMON[@]}" --dts 0.01 --trials 4 --max-epochs 1000
          --set agent.actor.learning_rate=0)
    "$bin" sweep "${long[@]}" --threads 2 --out "$work/full" >/dev/null || exit 1
    READY_ROWS=1 interrupt TERM 143 "$work/cut/trials.csv" -- \
      "$bin" sweep "${long[@]}" --threads 2 --out "$work/cut" || exit 1
    whole_csv "$work/cut/trials.csv" || exit 1
    cut_rows=$(data_rows "$work/cut/trials.csv"); all_rows=$(data_rows "$work/full/trials.csv")
    echo "interrupted with $cut_rows of $all_rows trials written"
    [ "$cut_rows" -lt "$all_rows" ] || { echo "the signal came after the last trial"; exit 1; }
    no_temps "$work/cut" || exit 1
    "$bin" sweep --quiet --threads 2 --out "$work/cut" --resume >/dev/null || exit 1
    same_results "$work/full" "$work/cut" ;;
  cues)
    interrupt INT 130 "$work/cues/config.json" -- \
      "$bin" cues --critic cascade --nets 100000 --quiet --out "$work/cues" || exit 1
    [ ! -e "$work/cues/td.csv" ] || { echo "td.csv of unfinished nets written"; exit 1; }
    no_temps "$work/cues" ;;
  render)
    interrupt TERM 143 "$work/render/frame_00002.png" -- \
      "$bin" render --policy "$here/../data/cartpole_policy.json" --seconds 5000 --fps 10 \
      --width 64 --height 48 --msaa 0 --quiet --out "$work/render" || exit 1
    no_temps "$work/render" || exit 1
    # Frames are written in order: a cut one would be among the last.
    for f in $(find "$work/render" -name 'frame_*.png' | sort | tail -3); do
      tail -c 12 "$f" | od -An -tx1 | tr -d ' \n' | grep -q '0000000049454e44ae426082$' \
        || { echo "cut frame $f"; exit 1; }
    done ;;
  *) echo "unknown case $case"; exit 2 ;;
esac
