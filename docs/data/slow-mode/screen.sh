#!/usr/bin/env bash
# One setting of the slow-mode screen (docs/tuning.md, "The slow mode: the local-code presets"):
# ALGO at dt $DT, $TRIALS trials on root seed $SEED, capped at $CAP epochs (a capped trial
# counts as a failure), extra args passed to `cac sweep` (e.g. --set ...). Writes the sweep
# into $OUT/NAME and appends its trials, tagged with NAME, to $LOG; records the wall time.
# Usage: CAC=build/apps/cac OUT=/tmp/slow screen.sh NAME ALGO [--set k=v ...]
set -euo pipefail
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/slow-screen}
LOG=${LOG:-$(dirname "$0")/screen/screen-trials.csv}
SEED=${SEED:-11}
TRIALS=${TRIALS:-40}
CAP=${CAP:-2000}
DT=${DT:-0.01}
name=$1 algo=$2
shift 2
mkdir -p "$OUT"
start=$(date +%s)
nice -n 10 "$CAC" sweep --algos "$algo" --dts "$DT" --trials "$TRIALS" --seed "$SEED" \
  --max-epochs "$CAP" --threads 2 --quiet --out "$OUT/$name" "$@" >/dev/null
wall=$(($(date +%s) - start))
[ -f "$LOG" ] || echo "setting,wall_total_s,$(head -1 "$OUT/$name/trials.csv")" >"$LOG"
tail -n +2 "$OUT/$name/trials.csv" | sed "s|^|$name,$wall,|" >>"$LOG"
echo "$name ($algo $*): ${wall}s"
