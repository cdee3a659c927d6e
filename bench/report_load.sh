#!/usr/bin/env bash
# Weight and load time of the report pages, measured in headless Chromium:
#   bench/report_load.sh [BIFURC] [WORK_DIR]
# Writes a 120-frame run (the default scenario at 30 mm/s over 119 mm, with its frames saved),
# the CI regression suite (17 runs) and a 2000-row sweep (20 anatomies x 100 values of
# pipeline.delta_bd_mm), then opens each report.html five times in a fresh tab
# (tests/tools/report/report_pages_test.mjs measure) and prints per page: bytes of report.html,
# the files it loaded, the milliseconds from navigation start until the page was ready (its
# first screen drawn: data-ready) as first / median / min / max, and its own marks (first
# contentful paint, script start, DOM built). Numbers go into the docs, never into tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bifurc=${1:-build/bin/bifurc}
work=${2:-$(mktemp -d)}
[ -n "${2:-}" ] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work"

t0=$(date +%s)
"$bifurc" run scenarios/default.yaml --set scan.speed_mm_s=30 --set scan.length_mm=119 \
  --save images,masks,segmentation --quiet --out "$work/run"
"$bifurc" suite scenarios/suites/regression.yaml --quiet --out "$work/suite" \
  --baseline scenarios/suites/regression.baseline.json
"$bifurc" sweep scenarios/default.yaml --param seed=1..20 --param pipeline.delta_bd_mm=1:100:1 \
  --no-figures --quiet --out "$work/sweep" > /dev/null
echo "report_load.sh: outputs written in $(($(date +%s) - t0)) s (load $(cut -d' ' -f1-3 /proc/loadavg))"
frames=$(python3 -c "import json; print(json.load(open('$work/run/result.json'))['frames'])")
rows=$(python3 -c "import json; print(json.load(open('$work/sweep/result.json'))['rows'])")
jpeg=$(du -cb "$work"/run/report_data/frames/*.jpg | tail -1 | cut -f1)
echo "report_load.sh: run of $frames frames (frame images: $jpeg bytes), suite of $(($(wc -l < "$work/suite/results.csv") - 1)) runs, sweep of $rows rows"
node tests/tools/report/report_pages_test.mjs measure "$work/run/report.html" "$work/suite/report.html" \
  "$work/sweep/report.html"
echo "report_load.sh: load $(cut -d' ' -f1-3 /proc/loadavg)"
