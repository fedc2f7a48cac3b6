#!/usr/bin/env bash
# ctest install.deb: `cpack -G DEB` in the build folder, then the package's control fields and,
# unpacked into a scratch root (dpkg -x: no change to the machine), its `cac` (version, a short
# `cac train`, data folder) and its Python module, run from outside the source and build trees.
# With MPIRUN (a build with MPI): the cac-mpi package too, that cac needs no Open MPI, that an
# MPI sweep without the plugin fails in one line, and with it gives the threaded run's trials.
# Usage: deb_test.sh BUILD_DIR VERSION PYTHON [MPIRUN]
set -euo pipefail
build=$1; version=$2; python=${3:-}; mpirun=${4:-}
command -v dpkg-deb > /dev/null || { echo "install.deb: skipped: no dpkg-deb (not Debian)"; exit 0; }
work=$(mktemp -d /tmp/cac_deb_test.XXXXXX)
trap 'rm -rf "$work"' EXIT
(cd "$build" && cpack -G DEB > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; exit 1; }
arch=$(dpkg --print-architecture)
deb=$build/cac_${version}_${arch}.deb
[ -f "$deb" ] || { echo "cpack made no $deb"; ls "$build"/*.deb 2>/dev/null; exit 1; }

# Control fields: the version, and the run-time dependencies dpkg-shlibdeps found plus ours.
dpkg-deb -f "$deb" Package Version Depends > "$work/control"
grep -qx "Package: cac" "$work/control" || { cat "$work/control"; echo "bad Package"; exit 1; }
grep -qx "Version: $version" "$work/control" || { cat "$work/control"; echo "bad Version"; exit 1; }
for dep in libbullet python3-numpy libc6; do
  grep -q "$dep" "$work/control" || { cat "$work/control"; echo "Depends lacks $dep"; exit 1; }
done
# Open MPI is the cac-mpi package's alone: a laptop installs cac without it.
if grep -qiE "libopenmpi|libmpi" "$work/control"; then cat "$work/control"; echo "cac Depends on MPI"; exit 1; fi
mpi_deb=$build/cac-mpi_${version}_${arch}.deb
if [ -n "$mpirun" ]; then
  [ -f "$mpi_deb" ] || { echo "cpack made no $mpi_deb"; ls "$build"/*.deb; exit 1; }
  dpkg-deb -f "$deb" Suggests | grep -q "cac-mpi (= $version)" \
    || { echo "cac does not suggest cac-mpi (= $version)"; exit 1; }
  dpkg-deb -f "$mpi_deb" Package Depends > "$work/mpi_control"
  for dep in "Package: cac-mpi" libopenmpi3 "cac (= $version)"; do
    grep -qF "$dep" "$work/mpi_control" || { cat "$work/mpi_control"; echo "cac-mpi lacks $dep"; exit 1; }
  done
fi

# The maintainer is CITATION.cff's first author, the name and address of the commits; no
# invented Homepage.
src=$(cd "$(dirname "$0")/../.." && pwd)
name=$(sed -n 's/^  - name: "\(.*\)"$/\1/p' "$src/CITATION.cff" | head -1)
email=$(sed -n 's/^    email: "\(.*\)"$/\1/p' "$src/CITATION.cff" | head -1)
got=$(dpkg-deb -f "$deb" Maintainer)
[ "$got" = "$name <$email>" ] || { echo "Maintainer '$got' is not CITATION.cff's '$name <$email>'"; exit 1; }
[ -z "$(dpkg-deb -f "$deb" Homepage)" ] || { echo "the package has a Homepage field"; exit 1; }
# `apt-get install ./cac_VERSION_ARCH.deb`, as the README gives it, resolves on this machine
# (simulated: -s changes nothing).
if command -v apt-get > /dev/null; then
  debs=("$deb")
  [ -z "$mpirun" ] || debs+=("$mpi_deb")
  apt-get install -s "${debs[@]}" > "$work/apt.log" 2>&1 || { cat "$work/apt.log"; echo "apt-get install of the .deb fails"; exit 1; }
  grep -q "^Inst cac " "$work/apt.log" || { cat "$work/apt.log"; echo "apt-get would not install cac"; exit 1; }
  if [ -n "$mpirun" ]; then
    grep -q "^Inst cac-mpi " "$work/apt.log" || { cat "$work/apt.log"; echo "apt-get would not install cac-mpi"; exit 1; }
  fi
fi

root=$work/root
dpkg -x "$deb" "$root"
# ldd of the binary: no MPI library (it is loaded from the plugin, under a launcher only).
if ldd "$root/usr/bin/cac" | grep -q libmpi; then
  ldd "$root/usr/bin/cac"; echo "the packaged cac links libmpi"; exit 1
fi
for f in usr/bin/cac usr/include/cac/core/agent.h usr/lib/cmake/cac/cacConfig.cmake \
         usr/share/doc/cac/LICENSE usr/lib/python3/dist-packages/cac/__init__.py; do
  [ -e "$root/$f" ] || { echo "package lacks /$f"; exit 1; }
done
cd "$work"
got=$("$root/usr/bin/cac" --version)
[ "$got" = "cac $version" ] || { echo "packaged cac --version says '$got'"; exit 1; }
"$root/usr/bin/cac" train --seed 4 --max-epochs 3 --out "$work/train" --quiet
[ -s "$work/train/epochs.csv" ] || { echo "packaged cac train wrote no epochs.csv"; exit 1; }
if [ -n "$python" ]; then
  got=$(PYTHONPATH=$root/usr/lib/python3/dist-packages "$python" -c \
        "import cac; e = cac.CartPoleEnv(); e.reset(seed=1); e.step([0.0]); print(cac.__version__, cac.__file__)")
  case "$got" in
    "$version $root/usr/lib/python3/dist-packages/cac/"*) ;;
    *) echo "import cac from the package says '$got'"; exit 1 ;;
  esac
fi
# The packaged headers as a consumer includes them, <cac/core/agent.h> (the consumer project's
# main.cpp), with the package's pkg-config flags; the old <core/agent.h> does not resolve.
pc=$(find "$root/usr" -name cac.pc | head -1)
[ -n "$pc" ] || { echo "package lacks cac.pc"; exit 1; }
cflags=$(PKG_CONFIG_PATH=$(dirname "$pc") pkg-config --cflags cac)
# shellcheck disable=SC2086 # the flags are words
c++ -std=c++20 -fsyntax-only $cflags -DCAC_PACKAGE_VERSION='""' \
  "$src/tests/install/consumer/main.cpp" 2> "$work/headers.log" \
  || { cat "$work/headers.log"; echo "the packaged headers do not compile the consumer"; exit 1; }
echo '#include <core/agent.h>' > "$work/old.cpp"
# shellcheck disable=SC2086 # the flags are words
if c++ -std=c++20 -fsyntax-only $cflags "$work/old.cpp" > /dev/null 2>&1; then
  echo "<core/agent.h> resolves with the package's flags"; exit 1
fi
if [ -n "$mpirun" ]; then
  source "$src/tests/apps/sweep_lib.sh"
  "$root/usr/bin/cac" sweep "${SWEEP_ARGS[@]}" --threads 2 --out "$work/threads" > /dev/null
  # cac alone: the MPI sweep exits 1 with one line naming the plugin and the package to install.
  set +e
  mpi_run 2 "$root/usr/bin/cac" sweep "${SWEEP_ARGS[@]}" --out "$work/noplugin" \
    > /dev/null 2> "$work/noplugin.err"
  rc=$?
  set -e
  [ "$rc" -eq 1 ] || { cat "$work/noplugin.err"; echo "MPI sweep without cac-mpi: exit $rc"; exit 1; }
  line=$(grep -m1 "^cac: " "$work/noplugin.err" || true)
  case "$line" in
    "cac: failure: an MPI sweep needs the plugin $root/usr/lib/cac/libcac_mpi.so, which does not load"*"apt-get install cac-mpi"*) ;;
    *) cat "$work/noplugin.err"; echo "no one-line message naming the plugin"; exit 1 ;;
  esac
  # With cac-mpi unpacked into the same root: the MPI sweep gives the threaded run's files.
  dpkg -x "$mpi_deb" "$root"
  mpi_run 2 "$root/usr/bin/cac" sweep "${SWEEP_ARGS[@]}" --out "$work/ranks" > /dev/null
  same_results "$work/threads" "$work/ranks"
fi
echo "install.deb: ok ($(basename "$deb"), $(du -h "$deb" | cut -f1))"
