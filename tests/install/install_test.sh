#!/usr/bin/env bash
# ctest install.consumer: `cmake --install` into a scratch prefix, then, from outside the source
# and build trees, the installed `cac` (version, a short `cac train`, `cac render` of its
# policy), `import cac` from the installed module, and a consumer project built with
# find_package(cac) against that prefix.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR VERSION PYTHON
set -euo pipefail
build=$1; src=$2; version=$3; python=${4:-}
work=$(mktemp -d /tmp/cac_install_test.XXXXXX)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; exit 1; }
cd "$work"

for f in bin/cac include/cac/core/agent.h include/cac/sim/cartpole_engine.h \
         lib/cmake/cac/cacConfig.cmake lib/cmake/cac/cacConfigVersion.cmake lib/pkgconfig/cac.pc \
         share/doc/cac/LICENSE share/doc/cac/CHANGELOG.md; do
  [ -e "$prefix/$f" ] || { echo "install lacks $f"; exit 1; }
done
if [ -d "$src/presets" ]; then
  [ -d "$prefix/share/cac/presets" ] || { echo "install lacks share/cac/presets"; exit 1; }
fi
# The MPI plugin, where the binary looks for it (../lib/cac/), when the build has one; the binary
# itself links no MPI library.
if [ -e "$build/lib/cac/libcac_mpi.so" ]; then
  [ -e "$prefix/lib/cac/libcac_mpi.so" ] || { echo "install lacks lib/cac/libcac_mpi.so"; exit 1; }
fi
if ldd "$prefix/bin/cac" | grep -q libmpi; then echo "the installed cac links libmpi"; exit 1; fi
got=$("$prefix/bin/cac" --version)
[ "$got" = "cac $version" ] || { echo "cac --version says '$got', expected 'cac $version'"; exit 1; }
"$prefix/bin/cac" train --seed 2 --max-epochs 3 --out "$work/train" --quiet
grep -q "\"version\": \"$version\"" "$work/train/config.json" || { echo "config.json lacks version $version"; exit 1; }
if "$prefix/bin/cac" render --help > /dev/null 2>&1; then  # built with the renderer
  "$prefix/bin/cac" render --policy "$work/train/policy.json" --seconds 0.1 --fps 20 \
    --width 160 --height 120 --out "$work/render" --quiet
  ls "$work"/render/*.png > /dev/null || { echo "installed cac render wrote no frame"; exit 1; }
fi

if [ -n "$python" ]; then
  module=$(find "$prefix" -name '_cac*.so' | head -1)
  [ -n "$module" ] || { echo "install lacks the Python module"; exit 1; }
  got=$(PYTHONPATH=$(dirname "$(dirname "$module")") "$python" -c "import cac; print(cac.__version__, cac.__file__)")
  case "$got" in
    "$version $prefix"/*) ;;
    *) echo "import cac from the install says '$got'"; exit 1 ;;
  esac
fi

launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$src/tests/install/consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" "${launcher[@]}" > "$work/configure.log" \
  || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer" > "$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
out=$("$work/consumer/consumer")
echo "$out" | tail -2
echo "$out" | grep -qx "cac package $version" || { echo "consumer saw another version"; exit 1; }

# The same consumer without CMake: pkg-config's flags alone (cac.pc) compile and link it.
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
flags=$(pkg-config --cflags --libs cac) || { echo "pkg-config does not find cac.pc"; exit 1; }
[ "$(pkg-config --modversion cac)" = "$version" ] || { echo "cac.pc has another version"; exit 1; }
cxx=(c++)
command -v ccache > /dev/null && cxx=(ccache c++)
# The headers are <cac/M/...> only: the old top-level <core/agent.h> is not on the path, and
# no installed header includes another without cac/.
echo '#include <core/agent.h>' > "$work/old.cpp"
# shellcheck disable=SC2086 # the flags are words
if "${cxx[@]}" -std=c++20 -fsyntax-only $(pkg-config --cflags cac) "$work/old.cpp" > /dev/null 2>&1; then
  echo "<core/agent.h> resolves with cac.pc's flags (only <cac/core/agent.h> may)"; exit 1
fi
old=$(grep -rlE '^ *# *include *["<](base|core|sim|tasks|render|apps)/' "$prefix/include" || true)
[ -z "$old" ] || { echo "installed headers include without cac/: $old"; exit 1; }
# shellcheck disable=SC2086 # the flags are words
"${cxx[@]}" -std=c++20 -O1 -DCAC_PACKAGE_VERSION="\"$version\"" "$src/tests/install/consumer/main.cpp" \
  $flags -o "$work/consumer_pc" > "$work/pc_build.log" 2>&1 || { cat "$work/pc_build.log"; echo "$flags"; exit 1; }
"$work/consumer_pc" | grep -qx "cac package $version" || { echo "the pkg-config consumer failed"; exit 1; }
echo "install.consumer: ok (CMake package and pkg-config)"
