#!/usr/bin/env bash
# Same bytes before and after a change that should not change results (a refactor, a faster
# kernel): writes the regression suite, the Table I analog (scenarios/suites/table1_sim.yaml) and
# `bifurc export` of every shipped scenario into a folder, and compares two such folders file by
# file, leaving out only what differs between two runs of one build (wall times, stage keys,
# which stages came from a cache, absolute paths): tools/scripts/same_bytes.py says which.
#
#   tools/scripts/same_bytes.sh write DIR [BIFURC]     outputs of BIFURC (default build/bin/bifurc)
#   tools/scripts/same_bytes.sh compare [--tree A=B] DIR_A DIR_B
#                                   exit 1 naming every file that differs (--tree: the builds were
#                                   made in two checkouts, A and B, which the files name)
#
# Takes about 10 minutes on 2 cores (the suites mesh 20 anatomies, the exports 15 scans).
set -euo pipefail
cd "$(dirname "$0")/../.."
case "${1:-}" in
  write)
    out="$2"; b="${3:-build/bin/bifurc}"
    mkdir -p "$out"
    [ -f "$out/regression/result.json" ] || "$b" suite scenarios/suites/regression.yaml --out "$out/regression" --quiet
    [ -f "$out/table1/result.json" ] || "$b" suite scenarios/suites/table1_sim.yaml --out "$out/table1" --quiet
    for f in scenarios/*.yaml; do
      n=$(basename "$f" .yaml)
      [ -f "$out/export/$n/result.json" ] || "$b" export "$f" --out "$out/export/$n" > /dev/null
    done
    echo "same_bytes: wrote $out"
    ;;
  compare)
    shift
    exec python3 tools/scripts/same_bytes.py "$@"
    ;;
  *)
    echo "usage: same_bytes.sh write DIR [BIFURC] | compare DIR_A DIR_B" >&2; exit 2 ;;
esac
