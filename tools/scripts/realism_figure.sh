#!/usr/bin/env bash
# Regenerates docs/figures/realism_before_after.png (docs/ultrasound.md, "Realism"): frames of
# the default scenario from `bifurc export` without (top row) and with (bottom row)
# ultrasound.realism, side by side, combined with gnuplot. Needs a build (tools/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
build/bin/bifurc export scenarios/default.yaml --out "$out/before" --set ultrasound.realism.enabled=false > /dev/null
build/bin/bifurc export scenarios/default.yaml --out "$out/after" > /dev/null
frames="${FRAMES:-00004 00024 00030 00060}"
mkdir -p docs/figures
gnuplot <<GP
set terminal png size 1040,560 font ",10"
set output 'docs/figures/realism_before_after.png'
set multiplot layout 2,4 margins 0.01,0.99,0.01,0.95 spacing 0.005,0.05
unset border; unset tics; unset key; unset colorbox
set size ratio -1
do for [f in "$frames"] {
  set title sprintf("frame %s, realism off", f) offset 0,-0.8
  plot '$out/before/images/'.f.'.png' binary filetype=png with rgbimage
}
do for [f in "$frames"] {
  set title sprintf("frame %s, realism on (default)", f) offset 0,-0.8
  plot '$out/after/images/'.f.'.png' binary filetype=png with rgbimage
}
unset multiplot
GP
echo "wrote docs/figures/realism_before_after.png"
