#!/usr/bin/env bash
# Reproduces the figures of BENCHMARKS.md: the bench/ programs (with repetitions), the ratios
# measured side by side, the Python module (bench/python_bench.py), a `cac train` trial, the
# paper sweep on 1 and 2 threads and 1 and 2 MPI ranks, the MPI hand-out cost, and a perf
# profile of one trial. Writes OUT/summary.md
# (the tables) and the raw data beside it. Needs a Release build in build/ (scripts/build.sh).
# Knobs (environment): BENCH_OUT (out/bench), BENCH_REPS (5), BENCH_MIN_TIME (0.5 s per
# repetition), BENCH_SWEEP_TRIALS (20: the paper sweep, 200 trials, ~11 min on 2 threads;
# smaller is quicker but noisier), BENCH_SKIP_SWEEP=1, BENCH_SKIP_VIDEO=1, BENCH_SKIP_PROFILE=1.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${CAC_BUILD_DIR:-build}
OUT=${BENCH_OUT:-out/bench}
REPS=${BENCH_REPS:-5}
MIN_TIME=${BENCH_MIN_TIME:-0.5}
TRIALS=${BENCH_SWEEP_TRIALS:-20}
PY=/usr/bin/python3  # Debian's, whatever python3 is first on PATH
rm -rf "$OUT"; mkdir -p "$OUT"
log() { echo "bench: $*" >&2; }
load() { cut -d' ' -f1-3 /proc/loadavg; }
now() { date +%s.%N; }
{
  echo "date=$(date -u +%FT%TZ) commit=$(git rev-parse --short HEAD) nproc=$(nproc)"
  echo "cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
} >"$OUT/machine.txt"
echo "start $(load)" >"$OUT/load.txt"

gbench() {  # gbench NAME PROGRAM FILTER [extra args]: one JSON file per call
  local name=$1 prog=$2 filter=$3; shift 3
  "$B/bench/$prog" --benchmark_filter="$filter" --benchmark_repetitions="$REPS" \
    --benchmark_min_time="$MIN_TIME" --benchmark_enable_random_interleaving=true \
    --benchmark_format=json "$@" >"$OUT/$name.json" 2>/dev/null
}

log "microbenchmarks ($REPS repetitions, random interleaving)"
gbench sim sim_bench 'BM_Bullet(Force|AccelInverseDynamics|AccelJointMotor)$|BM_AnalyticForce/SemiImplicit|BM_AnalyticAccelSemiImplicit'
gbench core core_bench 'BM_(CacAgentStep|CacAgentStepLinearCritic|PgAgentStep|TwoCueCriticStep)$'
gbench cues cues_bench '.'
if [ -x "$B/bench/render_bench" ]; then
  gbench render render_bench 'BM_Render(Only|Png)'
fi
echo "micro $(load)" >>"$OUT/load.txt"

# A full control step against the bare Bullet step: the two programs alternate, one
# repetition each per round, so both see the same load.
log "control step vs bare Bullet step, $REPS alternating rounds"
for r in $(seq 1 "$REPS"); do
  "$B/bench/sim_bench" --benchmark_filter='BM_BulletForce$' --benchmark_min_time="$MIN_TIME" \
    --benchmark_format=json >"$OUT/pair_bullet_$r.json" 2>/dev/null
  "$B/bench/train_bench" --benchmark_filter='BM_(Train/cac_bullet|Train/pg_bullet|TaskBullet)$' \
    --benchmark_min_time="$MIN_TIME" --benchmark_format=json >"$OUT/pair_train_$r.json" 2>/dev/null
done
echo "pairs $(load)" >>"$OUT/load.txt"

# The Python module (bench/python_bench.py): its steps and a pure-Python anchor, alternating.
if [ -d "$B/python/cac" ]; then
  log "Python module, $REPS alternating rounds"
  PYTHONPATH="$B/python" "$PY" bench/python_bench.py --rounds "$REPS" >"$OUT/python.md"
  echo "python $(load)" >>"$OUT/load.txt"
fi

log "one cac train trial"
t0=$(now)
"$B/apps/cac" train --overwrite --algo cac --dt 0.01 --seed 1 --out "$OUT/train" >"$OUT/train.stdout"
echo "train_s=$(echo "$(now) - $t0" | bc)" >"$OUT/train_time.txt"

mpirun_() { OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe "$@"; }
if [ "${BENCH_SKIP_SWEEP:-0}" != 1 ]; then
  : >"$OUT/sweeps.txt"
  sweep() {  # sweep NAME THREADS LAUNCHER...: wall time of the sweep, $TRIALS trials per cell
    local name=$1 threads=$2; shift 2
    log "sweep $name ($TRIALS trials per cell)"
    local t0; t0=$(now)
    "$@" "$B/apps/cac" sweep --algos cac,pg --trials "$TRIALS" --threads "$threads" --quiet \
      --out "$OUT/sweep_$name" >/dev/null
    echo "$name $(echo "$(now) - $t0" | bc) load=$(load)" >>"$OUT/sweeps.txt"
  }
  sweep threads1 1 env
  sweep threads2 2 env
  if command -v mpirun >/dev/null; then
    sweep ranks1 1 mpirun_ -np 1
    sweep ranks2 1 mpirun_ -np 2
    # The hand-out cost: 400 one-epoch trials on 2 ranks, wall time against the trials' own.
    log "MPI hand-out cost"
    t0=$(now)
    mpirun_ -np 2 "$B/apps/cac" sweep --algos cac --dts 0.04 --trials 400 --max-epochs 1 \
      --quiet --out "$OUT/handout" >/dev/null
    echo "handout $(echo "$(now) - $t0" | bc) load=$(load)" >>"$OUT/sweeps.txt"
    t0=$(now)
    "$B/apps/cac" sweep --algos cac --dts 0.04 --trials 400 --max-epochs 1 --threads 2 \
      --quiet --out "$OUT/handout_threads" >/dev/null
    echo "handout_threads $(echo "$(now) - $t0" | bc) load=$(load)" >>"$OUT/sweeps.txt"
  fi
fi

if [ "${BENCH_SKIP_VIDEO:-0}" != 1 ] && command -v ffmpeg >/dev/null; then
  # The video path: frames and video (the default), video only, and video only without MSAA,
  # one of each per round so that all three see the same load.
  log "video of a 10 s episode, $REPS alternating rounds"
  : >"$OUT/video.txt"
  for r in $(seq 1 "$REPS"); do
    for v in "frames+video" "video-only:--no-frames" "video-only-msaa1:--no-frames --msaa 1"; do
      name=${v%%:*}; extra=""; [ "$name" = "$v" ] || extra=${v#*:}
      rm -rf "$OUT/video"; t0=$(now)
      # shellcheck disable=SC2086
      "$B/apps/cac" render --overwrite --policy tests/data/cartpole_policy.json --seconds 10 --fps 50 \
        --out "$OUT/video" --video "$OUT/video/episode.mp4" $extra --quiet
      echo "$name $(echo "$(now) - $t0" | bc) load=$(load)" >>"$OUT/video.txt"
    done
  done
  rm -rf "$OUT/video"
  echo "video $(load)" >>"$OUT/load.txt"
fi

if [ "${BENCH_SKIP_PROFILE:-0}" != 1 ] && command -v perf >/dev/null; then
  # The learning loop, not one short trial: a single fast trial is mostly process start-up
  # (relocating OSMesa, LLVM and Bullet).
  log "perf profile of the learning loop (a 12-trial sweep)"
  perf record -q -F 500 -g -o "$OUT/perf.data" -- "$B/apps/cac" sweep --algos cac --dts 0.01 \
    --trials 12 --threads 1 --quiet --out "$OUT/sweep_perf" >/dev/null 2>&1
  perf report -i "$OUT/perf.data" --no-children --percent-limit 1.5 --stdio -g none \
    2>/dev/null | grep -E '^ +[0-9]' >"$OUT/profile.txt" || true
fi
echo "end $(load)" >>"$OUT/load.txt"
"$PY" scripts/bench_summary.py "$OUT" >"$OUT/summary.md"
if [ -f "$OUT/python.md" ]; then
  { echo; echo "## Python module"; echo; cat "$OUT/python.md"; } >>"$OUT/summary.md"
fi
log "wrote $OUT/summary.md"
