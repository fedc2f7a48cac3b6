#!/usr/bin/env bash
# The README's demo command: install what is missing, build, run the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
BUILD_DIR=${CAC_BUILD_DIR:-build}
OUT=${CAC_DEMO_OUT:-out/demo}
mkdir -p "$OUT"
"$BUILD_DIR/apps/cac" validate --out "$OUT"
echo "demo: results in $OUT"
