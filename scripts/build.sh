#!/usr/bin/env bash
# Configures and builds cac into build/ (or $CAC_BUILD_DIR). Extra args go to cmake configure.
# CAC_TARGET builds one target only (the demo builds just the `cac` binary); CAC_JOBS sets -j.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${CAC_BUILD_DIR:-build}
JOBS=${CAC_JOBS:-$(nproc)}
extra=()
[ "${CI:-}" = "true" ] && extra+=(-DCAC_WERROR=ON)
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "${extra[@]}" "$@" >/dev/null
target=()
[ -n "${CAC_TARGET:-}" ] && target=(--target "$CAC_TARGET")
cmake --build "$BUILD_DIR" -j "$JOBS" "${target[@]}"
