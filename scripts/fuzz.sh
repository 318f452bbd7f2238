#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz and runs
# each reader's target from its corpus (tests/fuzz/corpus/READER: seeds and
# every input a fuzzer once crashed on, kept as regressions).
#
# Usage: scripts/fuzz.sh --ci       the test suite's run: the corpus, then a
#                                   fixed number of mutations from seed 1, so
#                                   every machine runs the same inputs and CI
#                                   cannot fail on a chance find
#        scripts/fuzz.sh [SECONDS]  exploration: a random seed, SECONDS per
#                                   reader (default 60); findings are kept in
#                                   build-fuzz/artifacts
set -euo pipefail
cd "$(dirname "$0")/.."
mode=explore
seconds=60
case "${1:-}" in
  --ci) mode=ci ;;
  "") ;;
  *) seconds="$1" ;;
esac
command -v clang++ >/dev/null || { echo "fuzz: clang++ is not installed (scripts/setup.sh installs it)"; exit 1; }
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DREFSPLAT_FUZZ=ON -DREFSPLAT_BUILD_TESTS=OFF -DREFSPLAT_BUILD_BENCH=OFF -DREFSPLAT_GL=OFF > build-fuzz.log
cmake --build build-fuzz --target fuzz_vtk fuzz_nrrd fuzz_raw_json fuzz_netcdf >> build-fuzz.log
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Mutations per reader in CI (a few seconds each on one core).
declare -A ci_runs=([vtk]=60000 [nrrd]=60000 [raw_json]=60000 [netcdf]=20000)
for r in vtk nrrd raw_json netcdf; do
  mkdir -p "$work/$r"
  cp tests/fuzz/corpus/$r/* "$work/$r/"
  if [ "$r" = netcdf ]; then
    command -v ncgen >/dev/null || { echo "fuzz: ncgen is not installed (scripts/setup.sh installs netcdf-bin)"; exit 1; }
    ncgen -o "$work/$r/seed.nc" tests/fuzz/corpus/netcdf/seed.cdl && rm -f "$work/$r/seed.cdl"
  fi
  if [ "$mode" = ci ]; then
    budget="-seed=1 -runs=${ci_runs[$r]} -max_total_time=60"
    echo "fuzz: $r, corpus and ${ci_runs[$r]} mutations from seed 1"
  else
    budget="-max_total_time=$seconds"
    echo "fuzz: $r for ${seconds}s"
  fi
  # libnetcdf mallocs large buffers it may never touch: allow large single
  # mallocs there and let the RSS limit catch real blow-ups.
  extra=""
  [ "$r" = netcdf ] && extra="-malloc_limit_mb=65536 -rss_limit_mb=4096"
  status=0
  # An input that takes over 10 s is a hang worth reporting (libFuzzer's own
  # default waits 20 minutes).
  REFSPLAT_MAX_VOLUME_VALUES=4000000 ./build-fuzz/tests/fuzz/fuzz_$r $budget -rss_limit_mb=2048 -timeout=10 \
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
