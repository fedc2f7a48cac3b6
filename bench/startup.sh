#!/usr/bin/env bash
# The fixed costs BENCHMARKS.md states, each printed with the load: the process start-up
# (`cac --help`, median wall time of 10), the preset store (`cac presets`, which reads and checks
# every preset file, beside `cac --version`, which reads none; medians of 10), one short `cac
# train` with its figure and without it (gnuplot hidden from PATH: the difference is the gnuplot
# child), and x264 alone on the demo episode's 501 frames (ffmpeg with cac's own encoding
# options on the PNG frames of `cac render`, CPU and wall time).
# Usage: bench/startup.sh CAC_BIN [ROUNDS]   (default 3 rounds)
set -uo pipefail
bin=$(readlink -f "$1"); rounds=${2:-3}
root=$(cd "$(dirname "$0")/.." && pwd)
work=${WORK:-/tmp/cac_startup}
rm -rf "$work"; mkdir -p "$work"
load() { cut -d' ' -f1 /proc/loadavg; }
wall() {  # wall SECONDS-FILE COMMAND...: runs it, appends its wall time
  local t0 t1; t0=$(date +%s.%N); "${@:2}" >/dev/null 2>&1; t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc >>"$1"
}
median() { sort -g "$1" | awk '{a[NR]=$1} END {print a[int((NR + 1) / 2)]}'; }
for r in $(seq 1 "$rounds"); do
  : >"$work/help"; : >"$work/version"; : >"$work/presets"
  for _ in $(seq 1 10); do
    wall "$work/help" "$bin" --help
    wall "$work/version" "$bin" --version
    wall "$work/presets" "$bin" presets
  done
  printf 'round %s: cac --version %.3f s, cac presets %.3f s (medians of 10); load %s\n' \
    "$r" "$(median "$work/version")" "$(median "$work/presets")" "$(load)"
  : >"$work/train"; : >"$work/train_nofig"
  rm -rf "$work/t"; wall "$work/train" "$bin" train --algo cac --dt 0.01 --seed 1 --out "$work/t" --quiet
  rm -rf "$work/t"; wall "$work/train_nofig" env PATH=/nonexistent "$bin" train --algo cac --dt 0.01 \
    --seed 1 --out "$work/t" --quiet
  printf 'round %s: cac --help %.3f s (median of 10); cac train --algo cac --dt 0.01 --seed 1: %.3f s, without gnuplot %.3f s; load %s\n' \
    "$r" "$(median "$work/help")" "$(cat "$work/train")" "$(cat "$work/train_nofig")" "$(load)"
done
if command -v ffmpeg >/dev/null && "$bin" render --help >/dev/null 2>&1; then
  "$bin" render --policy "$root/tests/data/cartpole_policy.json" --seconds 10 --fps 50 \
    --out "$work/frames" --quiet >/dev/null 2>&1
  for r in $(seq 1 "$rounds"); do
    rm -f "$work/v.mp4"
    /usr/bin/time -f "%e %U %S" -o "$work/x264.time" ffmpeg -hide_banner -loglevel error -nostdin -y \
      -framerate 50 -i "$work/frames/frame_%05d.png" -c:v libx264 -pix_fmt yuv420p -crf 20 \
      -movflags +faststart -f mp4 "$work/v.mp4"
    read -r e u s <"$work/x264.time"
    printf 'round %s: x264 on %s PNG frames (640x480, crf 20, preset medium): %.2f s wall, %.2f s CPU; load %s\n' \
      "$r" "$(ls "$work/frames" | grep -c '^frame_')" "$e" "$(echo "$u + $s" | bc)" "$(load)"
  done
fi
