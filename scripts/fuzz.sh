#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-asan and runs
# each from its corpus (tests/fuzz/corpus/TARGET: seeds and every input a
# fuzzer once crashed on, kept as regressions). The targets: the four volume
# readers (vtk nrrd raw_json netcdf), the scene parser (scene), the .rsdl
# reader (drawlist), diff's image reader (image) and the argument vector
# (command_line); REFSPLAT_FUZZ_TARGETS picks some.
#
# Usage: scripts/fuzz.sh --ci       the test suite's run: the corpus, then a
#                                   fixed number of mutations from seed 1, so
#                                   every machine runs the same inputs and CI
#                                   cannot fail on a chance find
#        scripts/fuzz.sh [SECONDS]  exploration: a random seed, SECONDS per
#                                   target (default 60), or REFSPLAT_FUZZ_RUNS
#                                   executions; findings are kept in
#                                   build-asan/artifacts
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
# The fuzzers live in the ASan + UBSan tree (scripts/sanitize.sh address
# builds them with the suite; REFSPLAT_FUZZ_BUILD names a tree built so).
fuzz_build=${REFSPLAT_FUZZ_BUILD:-build-asan}
if [ -z "${REFSPLAT_FUZZ_BUILD:-}" ]; then
  cmake -S . -B "$fuzz_build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DREFSPLAT_SANITIZE=address -DREFSPLAT_FUZZ=ON -DREFSPLAT_SANITIZER_JOBS=OFF -DREFSPLAT_BUILD_BENCH=OFF \
    -DREFSPLAT_PYTHON=OFF -DREFSPLAT_MPI=OFF > "$fuzz_build.log"
fi
cmake --build "$fuzz_build" --target fuzzers >> "$fuzz_build.log"
# Leaks inside libraries outside refsplat, each with its reason.
# (intercept_tls_get_addr=0: see scripts/sanitize.sh.)
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0:intercept_tls_get_addr=0"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Mutations per target in CI (a few seconds each on one core; the image
# reader runs at about 20 a second under ASan, OpenImageIO allocating a
# large fresh buffer for every read).
declare -A ci_runs=([vtk]=60000 [nrrd]=60000 [raw_json]=60000 [netcdf]=20000 [scene]=60000 [drawlist]=30000
                    [image]=500 [command_line]=30000)
targets=${REFSPLAT_FUZZ_TARGETS:-"vtk nrrd raw_json netcdf scene drawlist image command_line"}
for r in $targets; do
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
    [ -n "${REFSPLAT_FUZZ_RUNS:-}" ] && budget="-runs=$REFSPLAT_FUZZ_RUNS"
    echo "fuzz: $r for ${REFSPLAT_FUZZ_RUNS:-${seconds}s}${REFSPLAT_FUZZ_RUNS:+ runs}"
  fi
  # libnetcdf mallocs large buffers it may never touch: allow large single
  # mallocs there and let the RSS limit catch real blow-ups.
  extra="" max_len=65536
  [ "$r" = netcdf ] && extra="-malloc_limit_mb=65536 -rss_limit_mb=4096"
  # Argument vectors of tens of KiB found nothing new and slowed the
  # parser's fuzzing from 8,000 to a few hundred inputs a second.
  [ "$r" = command_line ] && max_len=4096
  status=0
  # An input that takes over 10 s is a hang worth reporting (libFuzzer's own
  # default waits 20 minutes).
  # The image target writes its inputs to files, in the work folder; the
  # memory limit keeps any one allocation under the RSS limit below.
  TMPDIR="$work" REFSPLAT_MEMORY_LIMIT=64M REFSPLAT_MAX_VOLUME_VALUES=4000000 ./"$fuzz_build"/tests/fuzz/fuzz_$r $budget -rss_limit_mb=2048 -timeout=10 \
    $extra -max_len=$max_len -artifact_prefix="$work/" "$work/$r" > "$work/$r.log" 2>&1 || status=$?
  grep -E "^#[0-9]+.*DONE|ERROR|SUMMARY" "$work/$r.log" || true
  if [ "$status" -ne 0 ]; then
    echo "fuzz: $r found a problem (exit $status); inputs kept in ${fuzz_build}/artifacts"
    mkdir -p "$fuzz_build"/artifacts && cp "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-* "$fuzz_build"/artifacts/ 2>/dev/null || true
    tail -30 "$work/$r.log"
    exit 1
  fi
done
echo "fuzz: no crashes"
