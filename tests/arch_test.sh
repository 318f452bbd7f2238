#!/usr/bin/env bash
# The same bytes on x86-64 and aarch64 (docs/raster.md): builds the core and
# tests/arch/arch_hashes.cpp natively and with Debian's aarch64 cross
# toolchain, runs the second under qemu-user, and compares every golden
# case's hash (all techniques, every raster tier, float and 8-bit). Exit 77
# (skipped) when the cross tools are absent; scripts/setup.sh installs them.
# Usage: arch_test.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1 work=$2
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
build "$work/x86_64"
build "$work/aarch64" -DCMAKE_TOOLCHAIN_FILE="$src/cmake/aarch64-linux-gnu.cmake"
file "$work/aarch64/arch_hashes" | grep -q "ARM aarch64" || { echo "arch: FAIL: the cross build is not aarch64"; exit 1; }
"$work/x86_64/arch_hashes" >"$work/x86_64.txt"
qemu-aarch64 -L /usr/aarch64-linux-gnu "$work/aarch64/arch_hashes" >"$work/aarch64.txt"
cases=$(wc -l <"$work/x86_64.txt")
[ "$cases" -gt 50 ] || { echo "arch: FAIL: only $cases cases"; exit 1; }
if ! diff -u "$work/x86_64.txt" "$work/aarch64.txt"; then
  echo "arch: FAIL: the hashes above differ between x86-64 and aarch64"
  exit 1
fi
# Every tier agrees within each architecture too.
if awk '{k = $1 " " $3; if (k in h && h[k] != $4) bad = 1; h[k] = $4} END {exit !bad}' "$work/x86_64.txt"; then
  echo "arch: FAIL: the tiers disagree"
  exit 1
fi
echo "arch: $cases cases, identical bytes on x86-64 and aarch64 (qemu), every tier"
