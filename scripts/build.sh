#!/usr/bin/env bash
# Configures and builds cac into build/ (or $CAC_BUILD_DIR). Extra args go to cmake configure.
# CAC_TARGET builds one target only (the demo builds just the `cac` binary); CAC_JOBS sets -j.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${CAC_BUILD_DIR:-build}
JOBS=${CAC_JOBS:-$(nproc)}
extra=()
# ccache, when installed (scripts/install-deps.sh installs it), caches the compiles: a rebuild
# after a branch switch, and the recipe test's copy of the tree (tests/docs/recipe_test.py),
# whose compiles hit the cache because ccache sees paths relative to CCACHE_BASEDIR (the source
# folder unless set). CAC_CCACHE=0 leaves it out. Read by the first configure of a build folder.
if [ "${CAC_CCACHE:-1}" = "1" ] && [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ] &&
  command -v ccache > /dev/null 2>&1; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache
fi
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
[ "${CI:-}" = "true" ] && extra+=(-DCAC_WERROR=ON)
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "${extra[@]}" "$@" >/dev/null
target=()
[ -n "${CAC_TARGET:-}" ] && target=(--target "$CAC_TARGET")
cmake --build "$BUILD_DIR" -j "$JOBS" "${target[@]}"
