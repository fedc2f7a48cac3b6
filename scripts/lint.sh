#!/usr/bin/env bash
# The lint gate: clang-format-14 over every tracked .h/.cpp, then clang-tidy-14 (the checks in
# .clang-tidy) over every project .cpp in the build's compile_commands.json. Any format diff or
# tidy finding fails (exit 1); a missing tool or compile database is exit 2.
#
#   scripts/lint.sh                  both passes (needs a configured build/, see scripts/build.sh)
#   scripts/lint.sh --fix            rewrite the files clang-format-14 would change, then tidy
#   scripts/lint.sh --format-only    only the clang-format pass (no build needed)
#   scripts/lint.sh --tidy-only [REGEX...]   only clang-tidy, on the .cpp files matching a REGEX
#
# CAC_BUILD_DIR picks the build (default build/); CAC_LINT_JOBS the parallel clang-tidy runs
# (default nproc). Tidy logs stay in $CAC_BUILD_DIR/lint-tidy/ for the notes behind a finding.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

fix=0 do_format=1 do_tidy=1 filters=()
for arg in "$@"; do
  case "$arg" in
    --fix) fix=1 ;;
    --format-only) do_tidy=0 ;;
    --tidy-only) do_format=0 ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "lint: unknown option $arg (see scripts/lint.sh --help)" >&2; exit 2 ;;
    *) filters+=("$arg") ;;
  esac
done

need() {
  command -v "$1" >/dev/null 2>&1 && return
  echo "lint: $1 not found; scripts/install-deps.sh installs it" >&2
  exit 2
}

failed=0

format_pass() {
  need clang-format-14
  local start files bad
  start=$(date +%s)
  mapfile -t files < <(git ls-files -- '*.h' '*.cpp')
  if [ "$fix" = 1 ]; then
    mapfile -t bad < <(format_diffs "${files[@]}")
    [ ${#bad[@]} -gt 0 ] && clang-format-14 -i -- "${bad[@]}"
    echo "lint: clang-format-14 rewrote ${#bad[@]} of ${#files[@]} files"
  fi
  mapfile -t bad < <(format_diffs "${files[@]}")
  if [ ${#bad[@]} -gt 0 ]; then
    printf '  %s\n' "${bad[@]}"
    echo "lint: ${#bad[@]} of ${#files[@]} files differ from clang-format-14;" \
      "scripts/lint.sh --fix rewrites them"
    failed=1
  else
    echo "lint: clang-format-14 clean on ${#files[@]} files"
  fi
  echo "lint: format pass took $(( $(date +%s) - start )) s"
}

# Files clang-format-14 would change: it names each one in a "file:line:col: error:" line.
format_diffs() {
  { clang-format-14 --dry-run --Werror -- "$@" 2>&1 || true; } |
    sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: .*/\1/p' | sort -u
}

tidy_pass() {
  need clang-tidy-14
  local build=${CAC_BUILD_DIR:-build} start jobs logs files findings
  local db=$build/compile_commands.json
  if [ ! -f "$db" ]; then
    echo "lint: $db missing; run scripts/build.sh first (it exports the compile commands)" >&2
    exit 2
  fi
  start=$(date +%s)
  jobs=${CAC_LINT_JOBS:-$(nproc)}
  logs=$build/lint-tidy
  rm -rf "$logs" && mkdir -p "$logs"
  # Tracked .cpp files only: this skips third-party and generated sources. A file compiled
  # into several targets (render/lsan_suppressions.cpp) is checked once.
  mapfile -t files < <(
    comm -12 <(sed -n 's/^ *"file": "\(.*\)",\{0,1\}$/\1/p' "$db" | sort -u) \
      <(git ls-files -- '*.cpp' | sed "s|^|$root/|" | sort) |
      if [ ${#filters[@]} -gt 0 ]; then grep -E "$(IFS='|'; echo "${filters[*]}")" || true
      else cat; fi)
  if [ ${#files[@]} -eq 0 ]; then
    echo "lint: no project .cpp in $db matches ${filters[*]:-anything}" >&2
    exit 2
  fi
  # -Wno-error: a CI build compiles with -Werror, which would turn clang's own warnings
  # (clang-diagnostic-*, left off in .clang-tidy) into errors here.
  printf '%s\n' "${files[@]}" | LOGS=$logs BUILD=$build xargs -d '\n' -P "$jobs" -n 1 \
    bash -c 'log=$LOGS/$(echo "${1#'"$root"'/}" | tr / _).log
             clang-tidy-14 -p "$BUILD" --quiet --extra-arg=-Wno-error "$1" >"$log" 2>&1 ||
               echo "exit $?" >>"$log"' tidy
  # A header included by many files reports each finding once per file: keep one. Headers are
  # included through the build's links include/cac/<module> -> <module>/ (CMakeLists.txt):
  # a finding there is named by its file in the tree.
  local links
  links=$(cd "$build" && pwd)/include/cac/
  findings=$(cat "$logs"/*.log | sed "s|^$links|$root/|" |
    grep -E "^$root/[^ ]+:[0-9]+:[0-9]+: (warning|error): " |
    grep -v "^$root/$build/" | sort -u || true)
  local broken
  broken=$(grep -l '^exit ' "$logs"/*.log || true)
  if [ -n "$findings" ]; then
    echo "$findings"
    echo "lint: clang-tidy-14 findings per check:"
    echo "$findings" | sed -n 's/.*\[\([^]]*\)\]$/\1/p' | sort | uniq -c | sort -rn
    echo "lint: $(echo "$findings" | wc -l) clang-tidy-14 findings in ${#files[@]} files" \
      "(notes in $logs/)"
    failed=1
  elif [ -n "$broken" ]; then
    echo "lint: clang-tidy-14 failed without a finding on:" && echo "$broken"
    failed=1
  else
    echo "lint: clang-tidy-14 clean on ${#files[@]} files"
  fi
  echo "lint: tidy pass took $(( $(date +%s) - start )) s with $jobs jobs"
}

[ "$do_format" = 1 ] && format_pass
[ "$do_tidy" = 1 ] && tidy_pass
exit "$failed"
