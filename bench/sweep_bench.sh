#!/usr/bin/env bash
# Pipeline-only sweep throughput: evaluations per minute of `bifurc sweep` on one
# 120-frame scan of the default scenario, with 2 jobs, when only a post-detection key varies
# (delta_bd_mm: every row reuses the erosion and detection) and when delta_s_px varies (every
# row erodes and detects again). The one-time simulation and process start are removed by
# subtracting a one-row sweep: rate = (N - 1) / (T_N - T_1).
#   bench/sweep_bench.sh [build/bin/bifurc]
set -euo pipefail
cd "$(dirname "$0")/.."
bifurc="${1:-build/bin/bifurc}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
scan=(--set scan.speed_mm_s=30 --set scan.length_mm=119)   # 120 frames at 30 fps
run() {  # name, param spec; prints seconds
  local t0 t1
  t0=$(date +%s.%N)
  "$bifurc" sweep scenarios/default.yaml "${scan[@]}" --param "$2" --jobs 2 --no-figures --quiet --out "$tmp/$1"
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
t1=$(run one "pipeline.delta_bd_mm=10")
rows=$(( $(tail -n +2 "$tmp/one/results.csv" | wc -l) ))
[ "$rows" -eq 1 ] || { echo "sweep_bench: expected one row"; exit 1; }
tbd=$(run bd "pipeline.delta_bd_mm=1:30:0.005")
nbd=$(( $(tail -n +2 "$tmp/bd/results.csv" | wc -l) ))
tds=$(run ds "pipeline.delta_s_px=4:12:0.01")
nds=$(( $(tail -n +2 "$tmp/ds/results.csv" | wc -l) ))
printf 'one row (simulation + start): %.2f s\n' "$t1"
printf 'post-detection key (delta_bd_mm), %d rows: %.2f s -> %.0f evaluations/min\n' "$nbd" "$tbd" \
  "$(echo "($nbd - 1) / ($tbd - $t1) * 60" | bc -l)"
printf 'erosion key (delta_s_px), %d rows: %.2f s -> %.0f evaluations/min\n' "$nds" "$tds" \
  "$(echo "($nds - 1) / ($tds - $t1) * 60" | bc -l)"
