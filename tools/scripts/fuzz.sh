#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/README.md) into build-asan/ (clang-14, ASan + UBSan;
# the same folder as tools/test.sh --asan) and fuzzes each for a bounded time, starting from its
# seed corpus in tests/fuzz/corpus/<target>/. New inputs go to build-asan/fuzz-corpus/<target>/,
# crashes, leaks and hangs to build-asan/fuzz-artifacts/<target>/ (and fail the run).
#
#   tools/scripts/fuzz.sh                        every target for 30 s (the CI smoke run)
#   tools/scripts/fuzz.sh --seconds 3600         every target for an hour
#   tools/scripts/fuzz.sh --seconds 600 scenario cli    some targets
#   tools/scripts/fuzz.sh --jobs 1 ...           targets at a time (default: the number of cores)
#   tools/scripts/fuzz.sh --ledger FILE ...      also append one tab-separated row per target to FILE
#                                                (date, target, seconds, executions, cov, ft, result, commit)
#   tools/scripts/fuzz.sh --no-build ...         fuzz the targets as last built (build-asan/fuzz/BUILT_FROM)
#
# Prints one line per target: seconds, coverage (libFuzzer's cov: and ft:), executions, corpus
# size, and the result. Exit 1: a target found something; 3: the targets did not build.
set -euo pipefail
cd "$(dirname "$0")/../.."

seconds=30
jobs=$(nproc 2>/dev/null || echo 2)
targets=()
ledger=
build_targets=1
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift ;;
    --jobs) jobs="$2"; shift ;;
    --ledger) ledger="$2"; shift ;;
    --no-build) build_targets=0 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) targets+=("$1") ;;
  esac
  shift
done
all=(sweep_yaml frames_csv sweep_folder truth scenario scenario_parse suite baseline sweep_spec cli plus_sequence seq_nrrd png float_tiff)
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")

build=build-asan
if [ "$build_targets" -eq 1 ]; then
tools/setup.sh --packages-only --sanitizers
if [ ! -f $build/CMakeCache.txt ]; then
  mkdir -p $build
  CC=clang-14 CXX=clang++-14 cmake -S . -B $build -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DBIFURC_SANITIZE=ON -DBIFURC_BENCH=OFF > $build/configure.log 2>&1 || {
    cat $build/configure.log; rm -f $build/CMakeCache.txt; echo "fuzz: configure failed"; exit 3; }
fi
grep -q '^BIFURC_FUZZ:BOOL=ON' $build/CMakeCache.txt || { echo "fuzz: $build is not a clang BIFURC_FUZZ build"; exit 3; }
echo "fuzz: building the fuzz targets into $build/fuzz/ (log: $build/fuzz-build.log)"
# What the targets are built from: the commit, "+changes" when the tree differs from it.
built_from=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
[ -z "$(git status --porcelain --untracked-files=no 2>/dev/null)" ] || built_from="$built_from+changes"
if ! cmake --build $build -j "$jobs" --target bifurc_fuzzers > $build/fuzz-build.log 2>&1; then
  grep -E -B2 -A6 'error|Error' $build/fuzz-build.log | head -60
  echo "fuzz: build failed (full log: $build/fuzz-build.log)"
  exit 3
fi
echo "$built_from" > $build/fuzz/BUILT_FROM
fi
[ -f $build/fuzz/BUILT_FROM ] || { echo "fuzz: no fuzz targets in $build/fuzz/ (run without --no-build)"; exit 3; }
built_from=$(cat $build/fuzz/BUILT_FROM)

export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
run_one() {
  local t=$1
  local work=$build/fuzz-corpus/$t art=$build/fuzz-artifacts/$t log=$build/fuzz-logs/$t.log
  mkdir -p "$work" "$art" "$(dirname "$log")"
  local dict=()
  [ -f tests/fuzz/$t.dict ] && dict=(-dict=tests/fuzz/$t.dict)
  # scenario_parse starts from scenario's seed corpus (the same inputs).
  local seed=tests/fuzz/corpus/$t
  [ -d "$seed" ] || seed=tests/fuzz/corpus/${t%_parse}
  local rc=0 started
  started=$(date +%s)
  # -timeout: an input that takes more than 10 s is a hang; -rss_limit_mb: memory is a finding too.
  $build/fuzz/fuzz_$t -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2560 -max_len=16384 \
    -print_final_stats=1 -artifact_prefix="$art/" ${dict[@]+"${dict[@]}"} "$work" "$seed" \
    > "$log" 2>&1 || rc=$?
  # The seconds actually fuzzed (a finding ends the chunk early): what the ledger records.
  local ran=$(( $(date +%s) - started ))
  [ "$ran" -le "$seconds" ] || ran=$seconds
  # A timeout on a loaded machine (the campaign runs at low priority beside other work) is a
  # finding only if its input is slow again on its own: rerun each timeout/slow-unit input
  # twice in a fresh process (the second run excludes start-up); if both finish, the chunk
  # passes and the inputs move to fuzz-artifacts/<target>/not-reproduced/.
  local note=""
  rm -f "$log.rerun"
  if [ "$rc" -ne 0 ] && grep -q 'ERROR: libFuzzer: timeout' "$log" &&
     ! ls "$art" | grep -qvE '^(timeout|slow-unit)-|^not-reproduced$'; then
    local again=0 f
    for f in "$art"/timeout-* "$art"/slow-unit-*; do
      [ -f "$f" ] || continue
      $build/fuzz/fuzz_$t -timeout=10 -rss_limit_mb=2560 "$f" "$f" >> "$log.rerun" 2>&1 || again=1
    done
    if [ "$again" -eq 0 ]; then
      mkdir -p "$art/not-reproduced"
      mv "$art"/timeout-* "$art"/slow-unit-* "$art/not-reproduced/" 2>/dev/null || true
      note=" (a timeout under load, not reproduced alone: $(grep -E '^Executed' "$log.rerun" | tail -1 | sed -E 's/.* in //'))"
      rc=0
    fi
  fi
  local stats execs
  stats=$(grep -E '^#[0-9]+.*cov:' "$log" | tail -1 | sed -E 's/^#[0-9]+[[:space:]]+[A-Z]+[[:space:]]+//')
  execs=$(grep -E '^stat::number_of_executed_units:' "$log" | awk '{print $2}' | tail -n 1)  # a crash can print it twice
  # Interrupted from outside (a signal, not a finding): no ledger row, the campaign retries.
  if [ "$rc" -ne 0 ] && grep -q 'libFuzzer: run interrupted' "$log"; then
    printf 'fuzz: %-11s interrupted from outside after %s executions (no ledger row)\n' "$t" \
      "$(grep -E '^stat::number_of_executed_units:' "$log" | awk '{print $2}')"
    return "$rc"
  fi
  if [ -n "$ledger" ]; then
    local cov ft result=ok
    cov=$(sed -nE 's/.*cov: ([0-9]+).*/\1/p' <<< "$stats")
    ft=$(sed -nE 's/.*ft: ([0-9]+).*/\1/p' <<< "$stats")
    [ "$rc" -eq 0 ] || result="FAILED exit $rc: $(ls "$art" | grep -v not-reproduced | head -3 | tr '\n' ' ')"
    result="$result$note"
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%Y-%m-%dT%H:%M:%SZ)" "$t" "$ran" \
      "${execs:-0}" "${cov:-0}" "${ft:-0}" "$result" "$built_from" >> "$ledger"
  fi
  if [ "$rc" -eq 0 ]; then
    printf 'fuzz: %-11s %5s s  %s  execs %s  ok%s\n' "$t" "$seconds" "$stats" "${execs:-?}" "$note"
  else
    printf 'fuzz: %-11s %5s s  %s  FAILED (exit %s): %s\n' "$t" "$seconds" "$stats" "$rc" \
      "$(ls "$art" | head -3 | tr '\n' ' ')"
    grep -E 'ERROR|SUMMARY|FUZZ_CHECK|terminate|what\(\)' "$log" | head -8 | sed 's/^/fuzz:   /'
    echo "fuzz:   log: $log"
  fi
  return "$rc"
}
export -f run_one
export build seconds ledger built_from
failed=0
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}' || failed=1
[ "$failed" -eq 0 ] || { echo "fuzz: a target failed (inputs in $build/fuzz-artifacts/)"; exit 1; }
echo "fuzz: ${#targets[@]} targets, ${seconds} s each: no crash, leak or hang"
