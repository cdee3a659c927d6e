#!/usr/bin/env bash
# Setup (packages, build), then the main job end to end on the default scenario, then the
# summary and where the report is. Idempotent.
#
# The chain: scenarios/default.yaml (a human right-leg femoral scene) -> phantom (CGAL vessel
# trees) -> a straight transverse sweep at 0.05 m/s, 30 fps -> B-mode images + exact label
# masks (bifurc export) -> BIFURC on the masks, i.e. with an oracle segmentation (bifurc detect)
# -> the detections scored against the phantom's carina and junction.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
out=out/demo
rm -rf "$out"
build/bin/bifurc export scenarios/default.yaml --out "$out/sweep"
build/bin/bifurc detect "$out/sweep" --preset pigs --truth "$out/sweep/ground_truth.json" \
  --out "$out/result"
echo
echo "sweep (B-mode images, masks, poses): $out/sweep"
echo "ground truth:                        $out/sweep/ground_truth.json"
echo "report:                              $out/result/result.json"
echo "  (intermediates: detections.csv, tracks.csv, merges.csv, bifurcations.csv)"
