#!/usr/bin/env bash
# Builds every fuzz target (tests/fuzz/) with clang-14 and libFuzzer + ASan + UBSan into
# build-fuzz/ (base, core, sim, tasks and the plot scripts: no renderer, tests or benchmarks),
# then runs each for its share of SECONDS (default 60 in total) on a copy of its seed corpus
# tests/fuzz/<t>/.
# CAC_FUZZ_TARGETS="preset plot_text" runs only those (a long one-off run: SECONDS is then
# shared among them).
# Prints executions, exec/s, coverage (cov) and features (ft) per target; a crash stops the
# script with exit 1 and leaves the input in build-fuzz/crashes/<t>/ (add it to tests/fuzz/<t>/:
# the corpus replay test then keeps it fixed). CAC_FUZZ_JOBS sets the build's -j (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
total=${1:-60}
build=build-fuzz
command -v clang++-14 >/dev/null || { echo "fuzz.sh: clang++-14 not found (apt-get install clang-14 libclang-rt-14-dev)"; exit 2; }
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -gline-tables-only"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCAC_BUILD_FUZZ=ON -DCAC_BUILD_TESTS=OFF -DCAC_BUILD_BENCH=OFF -DCAC_WITH_RENDER=OFF \
  -DCAC_WITH_MPI=OFF >/dev/null
cmake --build "$build" -j "${CAC_FUZZ_JOBS:-2}" --target fuzz_all >/dev/null
read -r -a targets <<<"${CAC_FUZZ_TARGETS:-policy config forces trajectory trials_csv sweep_json preset plot_text}"
per=$(( total / ${#targets[@]} )); [ "$per" -ge 1 ] || per=1
status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"; crashes="$build/crashes/$t"
  mkdir -p "$corpus" "$crashes"
  cp -n "tests/fuzz/$t"/* "$corpus/" 2>/dev/null || true
  log="$build/fuzz_$t.log"
  # -rss_limit_mb: an input that makes the parser allocate gigabytes is a finding too.
  if ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     "$build/tests/fuzz/fuzz_$t" -max_total_time="$per" -rss_limit_mb=2048 -max_len=65536 \
       -timeout=10 -print_final_stats=1 -artifact_prefix="$crashes/" "$corpus" >"$log" 2>&1; then
    result=ok
  else
    result=CRASH; status=1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(echo "$last" | grep -o 'cov: [0-9]*' | grep -o '[0-9]*' || echo ?)
  ft=$(echo "$last" | grep -o 'ft: [0-9]*' | grep -o '[0-9]*' || echo ?)
  printf 'fuzz %-11s %-5s %8s runs in %ss (%s exec/s), cov %s, ft %s\n' "$t" "$result" "$runs" \
    "$per" "$rate" "$cov" "$ft"
  if [ "$result" = CRASH ]; then
    grep -E 'ERROR|SUMMARY|terminate|what\(\)' "$log" | head -5
    echo "fuzz: $t crashed: stopped (the input is in $crashes/, the log in $log)"
    exit 1
  fi
done
exit $status
