#!/usr/bin/env bash
# ctest install.wheel: `python3 -m build --no-isolation --wheel` of the source tree, installed
# into a `venv --system-site-packages` (numpy from Debian), then `pip install
# --no-build-isolation` of the tree into a second venv (an incremental rebuild: setup.py keeps
# its CMake build in build-py/); in both, from outside the trees: `import cac` from the venv,
# its version, a step of the env and the gymnasium.envs entry point. The module is configured as
# scripts/build.sh configures the suite's build (warnings are errors in CI), so with ccache its
# compiles are the suite's own and hit (setup.py says how): 360 s of compiling without.
# Usage: wheel_test.sh SOURCE_DIR VERSION PYTHON
set -euo pipefail
src=$1; version=$2; python=$3
"$python" -c "import build, setuptools, wheel" 2> /dev/null || {
  echo "install.wheel: needs python3-build, python3-setuptools, python3-wheel (scripts/install-deps.sh)"
  exit 1; }
work=$(mktemp -d /tmp/cac_wheel_test.XXXXXX)
trap 'rm -rf "$work"' EXIT
[ "${CI:-}" = "true" ] && export CMAKE_ARGS="-DCAC_WERROR=ON ${CMAKE_ARGS:-}"
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}
"$python" -m build --no-isolation --wheel --outdir "$work/dist" "$src" > "$work/build.log" 2>&1 \
  || { tail -40 "$work/build.log"; exit 1; }
whl=$(ls "$work"/dist/cac-"$version"-*.whl 2> /dev/null | head -1)
[ -n "$whl" ] || { ls "$work/dist"; echo "no cac-$version wheel"; exit 1; }

check() {  # check VENV: import cac from the venv, outside the trees
  (cd "$work" && "$1/bin/python" - "$version" "$1" <<'PY'
import sys, importlib.metadata as md
import cac
version, venv = sys.argv[1], sys.argv[2]
assert cac.__version__ == version, cac.__version__
assert cac.__file__.startswith(venv), cac.__file__
assert md.version("cac") == version
env = cac.CartPoleEnv()
env.reset(seed=1)
env.step([0.0])
eps = [e for e in md.entry_points(group="gymnasium.envs") if e.name == "cac"]
assert eps and eps[0].value == "cac.registration:register_envs", eps
print("ok", cac.__file__)
PY
  )
}
"$python" -m venv --system-site-packages "$work/venv"
"$work/venv/bin/pip" install -q --no-index --no-deps "$whl"
check "$work/venv"
"$python" -m venv --system-site-packages "$work/venv2"
(cd "$src" && "$work/venv2/bin/pip" install -q --no-build-isolation --no-index --no-deps .) \
  > "$work/pip.log" 2>&1 || { tail -40 "$work/pip.log"; exit 1; }
check "$work/venv2"
echo "install.wheel: ok ($(basename "$whl"))"
