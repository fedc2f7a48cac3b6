#!/usr/bin/env bash
# ctest python.gymnasium: extracts Gymnasium's source from ../shared/third_party into the build
# folder (once) and runs python/tests/with_gymnasium (the example's CI run included), then the
# Python benchmarks of scripts/bench.sh against Gymnasium at a tiny size, so that their commands
# keep running (their figures are measured in bench/, never here). Without
# ../shared the test is skipped (exit 77) and says so. CAC_THIRD_PARTY_DIR names another folder
# holding the tarball (a worktree whose ../shared is elsewhere).
# Usage: python_gymnasium.sh SOURCE_DIR BUILD_DIR PYTHON
set -euo pipefail
src=$1; build=$2; python=$3
third_party=${CAC_THIRD_PARTY_DIR:-$src/../shared/third_party}
tarball=$(ls "$third_party"/gymnasium-*.tar.gz 2>/dev/null | head -1 || true)
if [ -z "$tarball" ]; then
  echo "python.gymnasium: skipped: no gymnasium-*.tar.gz in $third_party"
  exit 77
fi
dest=$build/third_party/$(basename "$tarball" .tar.gz)
if [ ! -f "$dest/gymnasium/__init__.py" ]; then
  rm -rf "$dest" && mkdir -p "$dest"
  tar xzf "$tarball" -C "$dest"
fi
export PYTHONPATH=$build/python:$dest PYTHONDONTWRITEBYTECODE=1
"$python" -c "import gymnasium, cloudpickle" || {
  echo "python.gymnasium: Gymnasium needs python3-cloudpickle and python3-typing-extensions" \
       "(scripts/install-deps.sh)"; exit 1; }
"$python" -m pytest -q -p no:cacheprovider "$src/python/tests/with_gymnasium"
bench=$src/bench
sim=()
[ -x "$build/bench/sim_bench" ] && sim=(--sim-bench "$build/bench/sim_bench")
"$python" "$bench/python_bench.py" --rounds 1 --steps 200 >/dev/null
"$python" "$bench/vector_bench.py" --rounds 1 --sizes 1,16 --steps 2000 "${sim[@]}" >/dev/null
"$python" "$bench/vector_bench.py" --memory >/dev/null
