#!/usr/bin/env bash
# Setup (packages, build), then the main job end to end on the shipped default input, then the
# summary and where the report is. Idempotent.
#
# Until the simulator chain (phantom -> scan -> B-mode -> masks) is wired into one command,
# the default input is an analytic sweep: a femoral-like Y bifurcation next to a parallel vein,
# with exact masks of known centrelines (bifurc tubes), detected with the pigs preset.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
out=out/demo
rm -rf "$out"
build/bin/bifurc tubes --scene y_vein --out "$out/sweep"
build/bin/bifurc detect "$out/sweep" --preset pigs --out "$out/result"
echo
echo "ground truth: $out/sweep/ground_truth.json"
echo "report:       $out/result/result.json (intermediates: detections.csv, tracks.csv, merges.csv, bifurcations.csv)"
