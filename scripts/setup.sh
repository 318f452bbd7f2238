#!/usr/bin/env bash
# Installs every Debian package the build needs (Debian 12; run as root or with
# sudo available) and configures + builds refsplat in ./build.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config
  libopenimageio-dev openimageio-tools libglm-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libtbb-dev libhwy-dev libcli11-dev nlohmann-json3-dev libfmt-dev libpcg-cpp-dev
  fonts-dejavu-core chromium
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libosmesa6
  libnetcdf-dev netcdf-bin zlib1g-dev libncarg-data clang libclang-rt-14-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  libopenmpi-dev openmpi-bin
  g++-aarch64-linux-gnu qemu-user libtbb-dev:arm64
)
# The architecture check (tests/arch_test.sh) cross-builds for aarch64 with
# arm64 libraries from Debian's multiarch.
if ! dpkg --print-foreign-architectures | grep -qx arm64; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO dpkg --add-architecture arm64
fi

missing=()
for p in "${packages[@]}"; do
  # With arm64 added, a name installed for both architectures is ambiguous
  # to dpkg -s: ask for the native one too.
  dpkg -s "$p" >/dev/null 2>&1 || dpkg -s "$p:$(dpkg --print-architecture)" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "setup: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
