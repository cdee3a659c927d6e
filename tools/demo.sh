#!/usr/bin/env bash
# Setup (packages, build), then the main job end to end on the default scenario, then the
# summary and where the report is. Idempotent.
#
# The chain (bifurc run, tools/runner/runner.h): scenarios/default.yaml (a human right-leg femoral
# scene) -> phantom (CGAL vessel trees) and ground truth -> a straight transverse sweep at
# 0.05 m/s, 30 fps -> B-mode images + exact label masks -> the oracle segmentation -> BIFURC ->
# the detections scored against the carina and the insertion range.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
out=out/demo
rm -rf "$out"
build/bin/bifurc run scenarios/default.yaml --out "$out"
echo
echo "report:  $out/result.json   (summary: $out/summary.txt)"
echo "figures: $out/fig_tracks.png (tracks before/after merging, bifurcations, insertion point and range)"
echo "         $out/fig_frames.png (B-mode frames around the bifurcation, segmentation and truth outlined)"
echo "next:    build/bin/bifurc run scenarios/pig.yaml --set segmentation.backend=degraded --out out/pig"
echo "         build/bin/bifurc suite scenarios/suites/regression.yaml --out out/regression"
