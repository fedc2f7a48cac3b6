#!/usr/bin/env bash
# Installs the Debian 12 packages cac needs, only those missing (apt-get update at most once).
# Works as root, or as a normal user through sudo.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git ccache
  libeigen3-dev libbullet-dev libcli11-dev nlohmann-json3-dev
  libosmesa6-dev libpng-dev
  libopenmpi-dev openmpi-bin
  libgtest-dev googletest libbenchmark-dev
  ffmpeg gnuplot-nox fonts-dejavu-core
  clang-format-14 clang-tidy-14
  pybind11-dev python3-dev python3-numpy python3-pytest
  # the wheel and pip install tests (no network: --no-isolation), cpack's dpkg-shlibdeps
  python3-setuptools python3-wheel python3-build python3-venv python3-pip dpkg-dev
  # what Gymnasium's source (../shared/third_party, the python.gymnasium tests) imports
  python3-cloudpickle python3-typing-extensions
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1
  fi
fi
echo "install-deps: installing ${missing[*]}"
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
