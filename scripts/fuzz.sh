#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz and
# runs each for SECONDS seconds (default 5) from the seed corpus.
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-5}"
command -v clang++ >/dev/null || { echo "fuzz: clang++ is not installed (scripts/setup.sh installs it)"; exit 1; }
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DREFSPLAT_FUZZ=ON -DREFSPLAT_BUILD_TESTS=OFF -DREFSPLAT_BUILD_BENCH=OFF -DREFSPLAT_GL=OFF > build-fuzz.log
cmake --build build-fuzz --target fuzz_vtk fuzz_nrrd fuzz_raw_json fuzz_netcdf >> build-fuzz.log
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for r in vtk nrrd raw_json netcdf; do
  mkdir -p "$work/$r"
  cp tests/fuzz/corpus/$r/* "$work/$r/" 2>/dev/null || true
  if [ "$r" = netcdf ] && command -v ncgen >/dev/null; then
    ncgen -o "$work/$r/seed.nc" tests/fuzz/corpus/netcdf/seed.cdl && rm -f "$work/$r/seed.cdl"
  fi
  echo "fuzz: $r for ${seconds}s"
  status=0
  # libnetcdf itself mallocs from unchecked header counts (a 6 GB malloc from
  # a 100-byte file, never touched): allow large single mallocs there and
  # let the RSS limit catch real blow-ups.
  extra=""
  [ "$r" = netcdf ] && extra="-malloc_limit_mb=65536 -rss_limit_mb=4096"
  REFSPLAT_MAX_VOLUME_VALUES=4000000 ./build-fuzz/tests/fuzz/fuzz_$r -max_total_time="$seconds" -rss_limit_mb=2048 \
    $extra -max_len=65536 -artifact_prefix="$work/" "$work/$r" > "$work/$r.log" 2>&1 || status=$?
  grep -E "^#[0-9]+.*DONE|ERROR|SUMMARY" "$work/$r.log" || true
  if [ "$status" -ne 0 ]; then
    echo "fuzz: $r found a problem (exit $status); inputs kept in build-fuzz/artifacts"
    mkdir -p build-fuzz/artifacts && cp "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-* build-fuzz/artifacts/ 2>/dev/null || true
    tail -30 "$work/$r.log"
    exit 1
  fi
done
echo "fuzz: no crashes"
