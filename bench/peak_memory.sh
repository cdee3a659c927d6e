#!/usr/bin/env bash
# Peak resident memory of `bifurc run`, `sweep`, `dataset` and `suite`, each at two
# sizes, so that what grows with the number of frames, configurations, anatomies or runs shows:
#   run      the default scenario, 73 and 289 frames (scan.length_mm 120 and 480)
#   sweep    1 000 and 10 000 configurations: a delta_td_mm x delta_bd_mm grid on one anatomy,
#            oracle backend, --cache (the scan simulated once)
#   dataset  10 and 50 anatomies (seeds), 20 mm sweeps (13 frames each)
#   suite    8 and 32 runs of the default scenario (seeds), oracle
# Peak RSS is /usr/bin/time -v's "Maximum resident set size" of the whole process. Prints one
# table row per command and size (Markdown).
#   bench/peak_memory.sh [build/bin/bifurc]
set -euo pipefail
cd "$(dirname "$0")/.."
bifurc="$(realpath "${1:-build/bin/bifurc}")"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

measure() {  # label, size, command...: prints "| label | size | peak MiB | wall s |"
  local label=$1 size=$2
  shift 2
  /usr/bin/time -v -o "$tmp/time.txt" "$@" > /dev/null 2> "$tmp/err.txt" || {
    echo "peak_memory: $label ($size) failed:" >&2; cat "$tmp/err.txt" >&2; exit 1; }
  local kb wall
  kb=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$tmp/time.txt")
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$tmp/time.txt")
  printf '| %s | %s | %.0f | %s |\n' "$label" "$size" "$(echo "$kb / 1024" | bc -l)" "$wall"
}

suite_file() {  # N: a suite of N default-scenario runs, seeds 1..N
  cat > "$tmp/suite$1.yaml" <<SUITE
name: peak$1
runs:
  - {scenario: $PWD/scenarios/default.yaml, seeds: 1..$1, label: human-oracle}
SUITE
  echo "$tmp/suite$1.yaml"
}

echo "| command | size | peak RSS (MiB) | wall (h:mm:ss) |"
echo "|---|---|---|---|"
measure "bifurc run scenarios/default.yaml" "73 frames" \
  "$bifurc" run scenarios/default.yaml --quiet --out "$tmp/run1"
measure "bifurc run scenarios/default.yaml" "289 frames" \
  "$bifurc" run scenarios/default.yaml --set scan.length_mm=480 --quiet --out "$tmp/run4"
measure "bifurc sweep (delta_td_mm x delta_bd_mm, 1 anatomy)" "1000 configurations" \
  "$bifurc" sweep scenarios/default.yaml --param pipeline.delta_td_mm=10:100:10 \
  --param pipeline.delta_bd_mm=0.1:10:0.1 --cache "$tmp/cache" --no-figures --quiet --out "$tmp/sw1"
measure "bifurc sweep (delta_td_mm x delta_bd_mm, 1 anatomy)" "10000 configurations" \
  "$bifurc" sweep scenarios/default.yaml --param pipeline.delta_td_mm=1:100:1 \
  --param pipeline.delta_bd_mm=0.1:10:0.1 --cache "$tmp/cache" --no-figures --quiet --out "$tmp/sw10"
measure "bifurc dataset (20 mm sweeps)" "10 anatomies" \
  "$bifurc" dataset scenarios/default.yaml --seeds 1..10 --set scan.length_mm=20 --quiet --out "$tmp/ds10"
measure "bifurc dataset (20 mm sweeps)" "50 anatomies" \
  "$bifurc" dataset scenarios/default.yaml --seeds 1..50 --set scan.length_mm=20 --quiet --out "$tmp/ds50"
measure "bifurc suite (default scenario)" "8 runs" \
  "$bifurc" suite "$(suite_file 8)" --quiet --out "$tmp/su8"
measure "bifurc suite (default scenario)" "32 runs" \
  "$bifurc" suite "$(suite_file 32)" --quiet --out "$tmp/su32"
