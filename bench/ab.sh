#!/usr/bin/env bash
# Two builds side by side: the training loop (train_bench BM_Agent, BM_Train) and the two-cue
# nets (cues_bench BM_CueNet) of build A and build B, run in turn A B A B ... so that the
# machine's drift falls on both, then each benchmark's median time per build and the median of
# the round-by-round ratios B/A. Use it for "no slower beyond noise" between two commits.
# Usage: bench/ab.sh BUILD_A BUILD_B [ROUNDS]   (default 5 rounds; BUILD = a build folder)
# Benchmarks that exist in only one of the builds are left out.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: bench/ab.sh BUILD_A BUILD_B [ROUNDS]" >&2; exit 2; }
a=$1; b=$2; rounds=${3:-5}
filter_train='BM_Agent|BM_Train'
filter_cues='BM_CueNet'
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
for exe in train_bench cues_bench; do
  for side in a b; do
    dir=$a; [ "$side" = b ] && dir=$b
    [ -x "$dir/bench/$exe" ] || { echo "ab: $dir/bench/$exe missing (build with benchmarks)" >&2; exit 2; }
  done
done
echo "ab: A=$a B=$b, $rounds rounds, load $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq 1 "$rounds"); do
  for side in a b; do
    dir=$a; [ "$side" = b ] && dir=$b
    "$dir/bench/train_bench" --benchmark_filter="$filter_train" --benchmark_min_time=0.3 \
      --benchmark_format=csv 2>/dev/null | grep '^"BM_' >>"$work/$side.csv"
    "$dir/bench/cues_bench" --benchmark_filter="$filter_cues" --benchmark_min_time=0.3 \
      --benchmark_format=csv 2>/dev/null | grep '^"BM_' >>"$work/$side.csv"
  done
done
/usr/bin/python3 - "$work/a.csv" "$work/b.csv" "$rounds" <<'PY'
import csv, statistics, sys
def read(path):
    rows = {}
    for name, _it, real, cpu, unit, *rest in csv.reader(open(path)):
        scale = {"ns": 1, "us": 1e3, "ms": 1e6, "s": 1e9}[unit]
        rows.setdefault(name, []).append(float(cpu) * scale)
    return rows
a, b = read(sys.argv[1]), read(sys.argv[2])
print(f"{'benchmark':34s} {'A median':>12s} {'B median':>12s} {'B/A (rounds)':>30s}")
for name in a:
    if name not in b:
        continue
    n = min(len(a[name]), len(b[name]))
    ratios = sorted(b[name][i] / a[name][i] for i in range(n))
    fmt = lambda ns: f"{ns / 1e6:.3f} ms" if ns >= 1e5 else f"{ns:.1f} ns"
    print(f"{name:34s} {fmt(statistics.median(a[name])):>12s} {fmt(statistics.median(b[name])):>12s}"
          f"   median {statistics.median(ratios):.3f} [{ratios[0]:.3f}, {ratios[-1]:.3f}]")
PY
echo "ab: load at the end $(cut -d' ' -f1-3 /proc/loadavg)"
