#!/usr/bin/env bash
# Setup (packages, build), then the whole test suite through ctest; optionally the same suite
# under AddressSanitizer + UndefinedBehaviorSanitizer and a smoke run of every fuzz target.
#
#   tools/test.sh [CTEST_ARGS...]    build/ and ctest (the default)
#   tools/test.sh --asan             also build-asan/ (clang-14, ASan + UBSan, RelWithDebInfo) and
#                                    the whole ctest there: any sanitizer report fails; slow tests
#                                    run a reduced size (tests/test_size.h); the full regression
#                                    suite, the browser pages and Python run in build/ only
#   tools/test.sh --fuzz SECONDS     also build-fuzz/ and every fuzz target for SECONDS each
#                                    (tools/scripts/fuzz.sh)
#   tools/test.sh --ci               --asan --fuzz 10: what CI (.ci/run) runs (the long campaign:
#                                    tools/scripts/fuzz_campaign.sh)
#   tools/test.sh --no-default       skip build/ + ctest (with --asan or --fuzz)
# Each phase prints its wall time.
set -euo pipefail
cd "$(dirname "$0")/.."

asan=0
fuzz_seconds=0
default=1
ctest_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --asan) asan=1 ;;
    --fuzz) fuzz_seconds="$2"; shift ;;
    --ci) asan=1; fuzz_seconds=10 ;;  # 14 targets, two at a time: about 70 s
    --no-default) default=0 ;;
    *) ctest_args+=("$1") ;;
  esac
  shift
done
jobs=$(nproc 2>/dev/null || echo 2)
phase_start=$(date +%s)
phase() {  # phase NAME: prints how long the previous phase took
  local now; now=$(date +%s)
  echo "test.sh: ${1} took $((now - phase_start)) s"
  phase_start=$now
}

if [ "$asan" -eq 1 ] || [ "$fuzz_seconds" -gt 0 ]; then
  tools/setup.sh --packages-only --sanitizers
  phase "packages (sanitizer toolchain)"
fi

if [ "$default" -eq 1 ]; then
  tools/setup.sh
  phase "setup and build (build/)"
  (cd build && ctest --output-on-failure -j "$jobs" ${ctest_args[@]+"${ctest_args[@]}"})
  phase "ctest (build/)"
fi

if [ "$asan" -eq 1 ]; then
  if [ ! -f build-asan/CMakeCache.txt ]; then
    mkdir -p build-asan
    # The project's -O2 (CMakeLists.txt), as in build/: at -O1 a clean clone's sanitizer build
    # took 556 s instead of 569 s and its ctest 439 s instead of 351 s (2026-12-21).
    CC=clang-14 CXX=clang++-14 cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DBIFURC_SANITIZE=ON -DBIFURC_BENCH=OFF > build-asan/configure.log 2>&1 || {
      cat build-asan/configure.log; rm -f build-asan/CMakeCache.txt; echo "test.sh: asan configure failed"; exit 1; }
  fi
  echo "test.sh: building into build-asan/ (log: build-asan/build.log)"
  if ! cmake --build build-asan -j "$jobs" > build-asan/build.log 2>&1; then
    grep -E -B2 -A6 'error|Error' build-asan/build.log | head -80
    echo "test.sh: asan build failed (full log: build-asan/build.log)"
    exit 1
  fi
  phase "build (build-asan/)"
  rm -rf build-asan/sanitizer-logs && mkdir -p build-asan/sanitizer-logs
  status=0
  # ASAN_OPTIONS (reports fatal, into sanitizer-logs/, suppressions) is each test's own
  # environment (cmake/BifurcSanitizers.cmake); UBSan's stack traces come from here.
  (cd build-asan && UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j "$jobs" ${ctest_args[@]+"${ctest_args[@]}"}) || status=$?
  # A report in a child process (the CLI a test runs) whose exit code the test ignores still
  # fails the run: every report is also a file here.
  # LeakSanitizer's own stop-the-world tracer sometimes crashes at a process's exit ("Tracer
  # caught signal 11 ... LeakSanitizer has encountered a fatal error": google/sanitizers#1353,
  # intermittent, no leak report). When every log is that and nothing else, the failed cases run
  # once more; a second crash, any other report or a real failure still fails the run.
  tracer_only() {
    local f
    compgen -G "build-asan/sanitizer-logs/*" > /dev/null || return 1
    for f in build-asan/sanitizer-logs/*; do
      grep -q "LeakSanitizer has encountered a fatal error" "$f" || return 1
      grep -q -E "ERROR: (AddressSanitizer|LeakSanitizer: detected)|runtime error:" "$f" && return 1
    done
    return 0
  }
  if tracer_only; then
    echo "test.sh: LeakSanitizer's tracer crashed (not a report); the failed cases run again:"
    for f in build-asan/sanitizer-logs/*; do echo "== $f"; head -5 "$f"; done
    mkdir -p build-asan/sanitizer-logs-tracer && mv build-asan/sanitizer-logs/* build-asan/sanitizer-logs-tracer/
    status=0
    (cd build-asan && UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure --rerun-failed -j "$jobs") || status=$?
  fi
  if compgen -G "build-asan/sanitizer-logs/*" > /dev/null; then
    echo "test.sh: sanitizer reports:"
    for f in build-asan/sanitizer-logs/*; do echo "== $f"; head -60 "$f"; done
    status=1
  fi
  phase "ctest (build-asan/, ASan + UBSan)"
  [ "$status" -eq 0 ] || { echo "test.sh: the sanitizer run failed"; exit 1; }
fi

if [ "$fuzz_seconds" -gt 0 ]; then
  tools/scripts/fuzz.sh --seconds "$fuzz_seconds"
  phase "fuzz (build-asan/fuzz/, ${fuzz_seconds} s per target)"
fi
