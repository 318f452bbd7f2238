#!/usr/bin/env bash
# The same bytes across compilers, -march levels and architectures
# (docs/raster.md): builds the core and tests/arch/arch_hashes.cpp with GCC
# for -march=x86-64 (the baseline), with GCC for -march=native (AVX-512 on
# machines that have it), with clang, and with Debian's aarch64 cross
# toolchain (run under qemu-user), and compares every golden case's hash
# (all techniques, every raster tier, float and 8-bit). Exit 77 (skipped)
# when the cross tools are absent; scripts/setup.sh installs them.
# Usage: arch_test.sh SOURCE_DIR WORK_DIR [BASELINE]
# BASELINE: a driver already built with GCC for -march=x86-64 (the main
# tree's, tests/CMakeLists.txt); without it the baseline is built here too.
set -euo pipefail
src=$1 work=$2 baseline=${3:-}
missing=""
command -v aarch64-linux-gnu-g++ >/dev/null || missing+=" g++-aarch64-linux-gnu"
command -v qemu-aarch64 >/dev/null || missing+=" qemu-user"
[ -e /usr/lib/aarch64-linux-gnu/libtbb.so ] || missing+=" libtbb-dev:arm64"
if [ -n "$missing" ]; then
  echo "arch: skipped: no${missing} (scripts/setup.sh installs them)"
  exit 77
fi
build() {  # build DIR [cmake args]: configure and build the driver
  local dir=$1
  shift
  cmake -S "$src/tests/arch" -B "$dir" -G Ninja "$@" >"$dir.log" 2>&1 && cmake --build "$dir" >>"$dir.log" 2>&1 ||
    { tail -30 "$dir.log"; echo "arch: FAIL: building $dir"; exit 1; }
}
mkdir -p "$work"
if [ -n "$baseline" ]; then
  [ -x "$baseline" ] || { echo "arch: FAIL: the baseline driver $baseline is not built"; exit 1; }
else
  build "$work/x86_64" -DCMAKE_CXX_COMPILER=g++ -DCMAKE_CXX_FLAGS=-march=x86-64
  baseline="$work/x86_64/arch_hashes"
fi
build "$work/x86_64-native" -DCMAKE_CXX_COMPILER=g++ -DCMAKE_CXX_FLAGS=-march=native
command -v clang++ >/dev/null && build "$work/x86_64-clang" -DCMAKE_CXX_COMPILER=clang++
build "$work/aarch64" -DCMAKE_TOOLCHAIN_FILE="$src/cmake/aarch64-linux-gnu.cmake"
file "$work/aarch64/arch_hashes" | grep -q "ARM aarch64" || { echo "arch: FAIL: the cross build is not aarch64"; exit 1; }
"$baseline" >"$work/x86_64.txt"
qemu-aarch64 -L /usr/aarch64-linux-gnu "$work/aarch64/arch_hashes" >"$work/aarch64.txt"
cases=$(wc -l <"$work/x86_64.txt")
[ "$cases" -gt 50 ] || { echo "arch: FAIL: only $cases cases"; exit 1; }
if ! diff -u "$work/x86_64.txt" "$work/aarch64.txt"; then
  echo "arch: FAIL: the hashes above differ between x86-64 and aarch64"
  exit 1
fi
variants="aarch64"
for v in x86_64-native x86_64-clang; do
  [ -x "$work/$v/arch_hashes" ] || continue
  "$work/$v/arch_hashes" >"$work/$v.txt"
  if ! diff -u "$work/x86_64.txt" "$work/$v.txt"; then
    echo "arch: FAIL: the hashes above differ between GCC -march=x86-64 and $v"
    exit 1
  fi
  variants+=", $v"
done
# Every tier agrees within each architecture too.
if awk '{k = $1 " " $3; if (k in h && h[k] != $4) bad = 1; h[k] = $4} END {exit !bad}' "$work/x86_64.txt"; then
  echo "arch: FAIL: the tiers disagree"
  exit 1
fi
native=$(grep -o -m1 'avx512f' /proc/cpuinfo || echo "no AVX-512")
echo "arch: $cases cases, identical bytes for GCC -march=x86-64 and $variants (this CPU: $native), every tier"
