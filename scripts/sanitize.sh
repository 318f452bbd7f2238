#!/usr/bin/env bash
# Builds refsplat with clang and a sanitizer in its own folder and runs the
# test suite there; any sanitizer report fails (docs/reliability.md).
#
# Usage: scripts/sanitize.sh address   ASan + UBSan (build-asan): the whole
#                                      suite, then the fuzzers' fixed-seed pass
#                                      (the fuzzers are built in the same tree)
#        scripts/sanitize.sh thread    TSan (build-tsan): the GoogleTest suite,
#                                      against a oneTBB built from Debian's own
#                                      source with -fsanitize=thread, so TBB's
#                                      synchronisation is visible to TSan and
#                                      every report is about refsplat
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:-}
case "$kind" in
  address) dir=build-asan ;;
  thread) dir=build-tsan ;;
  *) echo "usage: scripts/sanitize.sh address|thread" >&2; exit 2 ;;
esac
command -v clang++ >/dev/null || { echo "sanitize: clang++ is not installed (scripts/setup.sh installs it)"; exit 1; }
mkdir -p "$dir"
log="$dir/sanitize.log"
: >"$log"
say() { echo "sanitize $kind: $*"; }
fail() { tail -40 "$log"; say "FAIL: $*"; exit 1; }
start=$SECONDS

extra=()
if [ "$kind" = thread ]; then
  # oneTBB from the archive's source package, the same version as libtbb-dev,
  # fetched through apt (the archive's signature covers it) with a private
  # sources list and package lists, so the machine's apt state is untouched.
  tbb="$PWD/$dir/tbb"
  if [ ! -e "$tbb/install/lib/cmake/TBB/TBBConfig.cmake" ]; then
    say "building oneTBB with -fsanitize=thread"
    version=$(dpkg-query -W -f '${source:Version}' libtbb-dev:"$(dpkg --print-architecture)" 2>/dev/null ||
              dpkg-query -W -f '${source:Version}' libtbb-dev)
    rm -rf "$tbb" && mkdir -p "$tbb/lists/partial"
    cp tests/sanitizers/debian-source.sources "$tbb/source.sources"
    apt_opts=(-o Dir::Etc::SourceList="$tbb/source.sources" -o Dir::Etc::SourceParts=/dev/null
              -o Dir::State::Lists="$tbb/lists" -o APT::Sandbox::User="$(id -un)")
    (cd "$tbb" && apt-get "${apt_opts[@]}" update -qq && apt-get "${apt_opts[@]}" source -qq --download-only "onetbb=$version") \
      >>"$log" 2>&1 || fail "could not fetch Debian's onetbb $version source (network, or the archive no longer has it)"
    (cd "$tbb" && dpkg-source -x onetbb_*.dsc src) >>"$log" 2>&1 ||
      fail "could not unpack the onetbb source"
    cmake -S "$tbb/src" -B "$tbb/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DTBB_TEST=OFF -DTBBMALLOC_BUILD=OFF -DTBB_SANITIZE=thread -DCMAKE_INSTALL_PREFIX="$tbb/install" >>"$log" 2>&1 &&
      cmake --build "$tbb/build" >>"$log" 2>&1 && cmake --install "$tbb/build" >>"$log" 2>&1 ||
      fail "building oneTBB with TSan"
  fi
  # No OpenGL replayer: its tests are not run under TSan (below), so
  # building it and them would only lengthen the job.
  extra+=(-DTBB_DIR="$tbb/install/lib/cmake/TBB" -DREFSPLAT_GL=OFF)
else
  extra+=(-DREFSPLAT_FUZZ=ON)
fi

say "building in $dir"
# Line tables only: the reports' stacks keep their functions, files and
# lines (inlined frames too), and the build takes about a fifth less time
# (the ASan compile of the wide triangle kernels: 79 s with -g, 60 s).
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DREFSPLAT_SANITIZE="$kind" -DREFSPLAT_SANITIZER_JOBS=OFF -DREFSPLAT_BUILD_BENCH=OFF -DREFSPLAT_PYTHON=OFF \
  -DREFSPLAT_MPI=OFF \
  "${extra[@]}" >>"$log" 2>&1 || fail "configuring"
cmake --build "$dir" >>"$log" 2>&1 || fail "building"
say "built in $((SECONDS - start)) s"

# Reports stop the program with a non-zero exit; the suppressions name
# libraries outside refsplat only, each with its reason.
export ASAN_OPTIONS=detect_leaks=1:intercept_tls_get_addr=0:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1
# intercept_tls_get_addr=0: with LeakSanitizer's __tls_get_addr
# interceptor on, clang 14's exit-time leak scan crashed ("Tracer caught
# signal 11", the dynamic-TLS walk) in 11 of 16 EXR renders here, and in
# none of 16 with it off. Dynamic TLS is then not scanned for pointers, which
# can only add leak reports, never hide one.
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0:intercept_tls_get_addr=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# (TSan sleeps a second at exit by default: the interruption test times exits.)
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:atexit_sleep_ms=0:suppressions=$PWD/tests/sanitizers/tsan.supp"
t0=$SECONDS
if [ "$kind" = address ]; then
  # Everything but what builds its own trees (the architecture and install
  # checks) or needs an instrumented Python, the interruption test (its
  # reference renders took 196 s under ASan; TSan runs it) and the
  # conformance kit's end-to-end run (231 Mesa replays in child processes;
  # the kit's own code runs here in the ConformanceSuite unit tests), and
  # the frame jobs' kill-and-resume runs (some 50 frames; the bricks'
  # exchange and fold run here in the Bricks unit tests, whose ranks are
  # threads). MPI itself is not instrumented: these builds are without it.
  ctest --test-dir "$dir" --output-on-failure -j2 --timeout 900 \
    -E '^(arch|install|python|interrupt|conformance_kit|frame_jobs)$' \
    >>"$log" 2>&1 || fail "the suite under ASan + UBSan"
  say "suite in $((SECONDS - t0)) s"
  t0=$SECONDS
  REFSPLAT_FUZZ_BUILD="$dir" scripts/fuzz.sh --ci >>"$log" 2>&1 || fail "the fuzzers' fixed-seed pass"
  say "fuzz pass in $((SECONDS - t0)) s"
else
  # The GoogleTest suite: every threaded path (raster tiles, generators,
  # traversal, noise tables) runs there at several thread counts. The
  # OpenGL replays (and the conformance kit's, end to end) are left out:
  # Mesa's own threads are not instrumented. So are the kit's unit tests:
  # they write and read some hundred EXRs, whose OpenEXR locks made TSan's
  # deadlock detector fail its own check and hang in its report; the kit
  # has no threads of its own, and the raster it calls is covered here.
  # A test that hangs fails after 15 minutes rather than holding CI.
  ctest --test-dir "$dir" --output-on-failure -j2 --timeout 900 \
    -E '^(arch|install|python|layering|pinned_math|cli_outputs|conformance_kit|frame_jobs|gl_.*|.*GlConformance.*|ConformanceSuite\..*)$' \
    >>"$log" 2>&1 || fail "the suite under TSan"
  say "suite in $((SECONDS - t0)) s"
fi
grep -E "tests passed|tests failed" "$log" | tail -1
say "passed in $((SECONDS - start)) s"
