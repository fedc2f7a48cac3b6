#!/usr/bin/env bash
# Reproduces the figures of BENCHMARKS.md: the bench/ programs (with repetitions), the ratios
# measured side by side, the Python module and the vector env against Gymnasium
# (bench/python_bench.py, bench/vector_bench.py), the start-up and x264 costs
# (bench/startup.sh), the cost of a one-epoch trial (bench/trial_cost.sh), tiny-trial sweeps
# on 2 threads against 2 MPI ranks (bench/sweep_scaling.sh), the paper sweep on 1 and 2 threads
# and 1 and 2 MPI ranks, the video path, instruction counts per control step
# (bench/callgrind_step.sh) and a perf profile of the learning loop. Writes
# OUT/summary.md (the tables, the load at every stage) and the raw data beside it. Needs a
# Release build in build/ (scripts/build.sh).
# Knobs (environment): BENCH_OUT (out/bench), BENCH_REPS (5), BENCH_MIN_TIME (0.5 s per
# repetition), BENCH_SWEEP_TRIALS (20: the paper sweep, 200 trials, ~11 min on 2 threads;
# smaller is quicker but noisier), BENCH_REF_BIN (a second `cac` binary, e.g. the previous
# release's, timed alternately for the trial-cost, MPI and vector-env ratios; the vector env's
# from the Python module in that binary's build folder), BENCH_GYMNASIUM (a folder
# holding Gymnasium's source; default build/third_party/gymnasium-*, which the python.gymnasium
# test extracts), BENCH_SKIP_SWEEP=1, BENCH_SKIP_VIDEO=1, BENCH_SKIP_PROFILE=1.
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
gbench sim sim_bench 'BM_Bullet(Force|AccelInverseDynamics|AccelJointMotor)$|BM_AnalyticForce/SemiImplicit|BM_AnalyticAccelSemiImplicit|BM_BulletBuild'
gbench core core_bench 'BM_(CacAgentStep|CacAgentStepLinearCritic|PgAgentStep|TwoCueCriticStep)$'
gbench trial train_bench 'BM_OneEpochTrial'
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

# The Python module (bench/python_bench.py): its steps against Gymnasium's (or, without
# Gymnasium's source, a pure-Python anchor), alternating; the vector env against Gymnasium's
# numpy vector env, and its memory per environment (bench/vector_bench.py).
GYM=${BENCH_GYMNASIUM:-$(ls -d "$B"/third_party/gymnasium-* 2>/dev/null | head -1 || true)}
if [ -d "$B/python/cac" ]; then
  pypath="$B/python${GYM:+:$GYM}"
  log "Python module, $REPS alternating rounds${GYM:+ (with Gymnasium from $GYM)}"
  PYTHONPATH="$pypath" "$PY" bench/python_bench.py --rounds "$REPS" >"$OUT/python.md"
  echo "python $(load)" >>"$OUT/load.txt"
  log "vector env, $REPS alternating rounds"
  PYTHONPATH="$pypath" "$PY" bench/vector_bench.py --rounds "$REPS" \
    --sim-bench "$B/bench/sim_bench" >"$OUT/vector.md"
  PYTHONPATH="$pypath" "$PY" bench/vector_bench.py --memory >>"$OUT/vector.md"
  # Against the reference build's own module (BENCH_REF_BIN's build folder), if it has one.
  ref_py=${BENCH_REF_BIN:+$(dirname "$(dirname "$BENCH_REF_BIN")")/python}
  if [ -n "$ref_py" ] && [ -d "$ref_py/cac" ]; then
    PYTHONPATH="$pypath" "$PY" bench/vector_bench.py --rounds "$REPS" --ref "$ref_py" \
      >>"$OUT/vector.md"
  fi
  echo "vector $(load)" >>"$OUT/load.txt"
fi

log "start-up, a short train, x264"
bench/startup.sh "$B/apps/cac" 3 >"$OUT/startup.txt"
log "the cost of a one-epoch trial (one thread)"
REF_BIN=${BENCH_REF_BIN:-} bench/trial_cost.sh "$B/apps/cac" 3 >"$OUT/trial_cost.txt"
echo "trials $(load)" >>"$OUT/load.txt"
if command -v mpirun >/dev/null; then
  log "tiny-trial sweeps: 2 threads against mpirun -np 2 (2,000 and 16,000 trials)"
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 REF_BIN=${BENCH_REF_BIN:-} \
    bench/sweep_scaling.sh "$B/apps/cac" 3 1 2000 16000 64000 >"$OUT/sweep_scaling.txt"
  echo "scaling $(load)" >>"$OUT/load.txt"
fi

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

if [ "${BENCH_SKIP_PROFILE:-0}" != 1 ] && command -v valgrind >/dev/null; then
  # Instruction counts per control step (exact, whatever the load): the default learner and the
  # paper's cac.
  log "callgrind: instructions per control step"
  bench/callgrind_step.sh "$B/apps/cac" cac-rbf-ct 150 >"$OUT/callgrind.txt"
  { echo; bench/callgrind_step.sh "$B/apps/cac" cac 400; } >>"$OUT/callgrind.txt"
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
section() {  # section TITLE FILE: appends FILE's text under a heading, if it exists
  [ -s "$OUT/$2" ] || return 0
  { echo; echo "## $1"; echo; cat "$OUT/$2"; } >>"$OUT/summary.md"
}
section "Python module" python.md
section "Vector env" vector.md
section "Start-up, a short train, x264 (bench/startup.sh)" startup.txt
section "A one-epoch trial (bench/trial_cost.sh)" trial_cost.txt
section "Tiny-trial sweeps, 2 threads against 2 ranks (bench/sweep_scaling.sh)" sweep_scaling.txt
section "Instructions per control step (bench/callgrind_step.sh)" callgrind.txt
log "wrote $OUT/summary.md"
