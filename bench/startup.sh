#!/usr/bin/env bash
# Whole-process timings of short bifurc commands (start-up included), as a user runs them:
#   bench/startup.sh [BIFURC] [RUNS]
# BIFURC defaults to build/bin/bifurc, RUNS to 20. Prints min / median / max wall milliseconds
# of `bifurc --help`, `bifurc keys`, `bifurc detect` on a 120-frame 256 x 256 tube sweep
# (written first with `bifurc tubes`), `bifurc phantom scenarios/default.yaml` (5 runs, on one
# processor with taskset when available) and `bifurc run scenarios/default.yaml` (5 runs, on two
# processors when available), each without the anatomy cache (cold) and from it (warm). Numbers
# go into the docs, never into tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bifurc=${1:-build/bin/bifurc}
runs=${2:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$bifurc" tubes --scene y --frames 120 --out "$work/sweep" > /dev/null
frames=$(ls "$work/sweep/masks" | wc -l)
[ "$frames" -eq 120 ] || { echo "startup.sh: expected 120 masks, got $frames" >&2; exit 1; }

# time_ms RUNS LABEL COMMAND...: one warm-up run, then RUNS timed runs.
time_ms() {
  local n=$1 label=$2
  shift 2
  "$@" > /dev/null 2>&1
  local t=()
  for ((i = 0; i < n; i++)); do
    local a b
    a=$(date +%s%N)
    "$@" > /dev/null 2>&1
    b=$(date +%s%N)
    t+=($(( (b - a) / 1000 )))
  done
  printf '%s\n' "${t[@]}" | sort -n | awk -v label="$label" '
    { v[NR] = $1 }
    END { m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2;
          printf "%-36s min %8.1f  median %8.1f  max %8.1f ms  (%d runs)\n",
                 label, v[1] / 1000, m / 1000, v[NR] / 1000, NR }'
}

pin=()
pin2=()
command -v taskset > /dev/null && pin=(taskset -c 0)
command -v taskset > /dev/null && [ "$(nproc)" -ge 2 ] && pin2=(taskset -c 0,1)
time_ms "$runs" "bifurc --help" "$bifurc" --help
time_ms "$runs" "bifurc keys" "$bifurc" keys
time_ms "$runs" "bifurc detect (120 frames, 256x256)" "$bifurc" detect "$work/sweep" --out "$work/detect"
# Cold: without the anatomy cache (every process meshes); warm: from a cache in the work folder
# that the warm-up run fills (never the user's cache).
BIFURC_CACHE=off time_ms 5 "bifurc phantom default.yaml (1 cpu)" "${pin[@]}" "$bifurc" phantom scenarios/default.yaml --out "$work/phantom"
BIFURC_CACHE=off time_ms 5 "bifurc run default.yaml (2 cpus)" "${pin2[@]}" "$bifurc" run scenarios/default.yaml --quiet --out "$work/run"
BIFURC_CACHE_DIR="$work/cache" time_ms 5 "bifurc phantom (anatomy cache warm)" "${pin[@]}" "$bifurc" phantom scenarios/default.yaml --out "$work/phantom"
BIFURC_CACHE_DIR="$work/cache" time_ms 5 "bifurc run (anatomy cache warm)" "${pin2[@]}" "$bifurc" run scenarios/default.yaml --quiet --out "$work/run"
