#!/usr/bin/env bash
# A long fuzz campaign that survives interruptions: it fuzzes the target with the least time in
# the ledger for one chunk at a time (tools/scripts/fuzz.sh, one target at a time, the corpora
# kept in build-asan/fuzz-corpus/ between chunks), appends each chunk's row to the ledger and
# stops when every target has its goal or a chunk finds something. Run it again to go on.
# Two campaigns at once (one per core) fuzz different targets: each chunk holds a lock on its
# target (build-asan/fuzz-locks/<target>), and the other campaign takes the next one.
#
#   tools/scripts/fuzz_campaign.sh                    an hour per target, 20-minute chunks (the last one shorter)
#   tools/scripts/fuzz_campaign.sh --goal 7200 --chunk 600 --ledger FILE
#   tools/scripts/fuzz_campaign.sh --summary          the ledger's totals per target, then exit
#   tools/scripts/fuzz_campaign.sh --no-build         fuzz the targets as last built (the tree may be mid-edit)
#
# The ledger (default tests/fuzz/campaign.tsv, committed) holds one row per chunk: date, target,
# seconds, executions, final cov and ft, result, and the commit the targets were built from. A
# chunk that is killed writes no row.
set -euo pipefail
cd "$(dirname "$0")/../.."
goal=3600 chunk=1200 ledger=tests/fuzz/campaign.tsv summary=0 build_flag=()
while [ $# -gt 0 ]; do
  case "$1" in
    --goal) goal="$2"; shift ;;
    --chunk) chunk="$2"; shift ;;
    --ledger) ledger="$2"; shift ;;
    --summary) summary=1 ;;
    --no-build) build_flag=(--no-build) ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "fuzz_campaign: unknown argument '$1' (see --help)"; exit 2 ;;
  esac
  shift
done
all=(sweep_yaml frames_csv sweep_folder truth scenario scenario_parse suite baseline sweep_spec cli plus_sequence seq_nrrd png float_tiff)
[ -f "$ledger" ] || printf 'date\ttarget\tseconds\texecutions\tcov\tft\tresult\tcommit\n' > "$ledger"

totals() {  # target seconds executions max_cov max_ft findings, one line per target
  awk -F'\t' -v list="${all[*]}" 'NR > 1 { s[$2] += $3; e[$2] += $4; if ($5 > c[$2]) c[$2] = $5;
      if ($6 > f[$2]) f[$2] = $6; if ($7 !~ /^ok/) bad[$2]++ }
    END { n = split(list, t, " "); for (i = 1; i <= n; i++)
      printf "%s %d %d %d %d %d\n", t[i], s[t[i]], e[t[i]], c[t[i]], f[t[i]], bad[t[i]] }' "$ledger"
}
if [ "$summary" -eq 1 ]; then
  printf '%-15s %8s %14s %6s %7s %s\n' target hours executions cov ft findings
  totals | awk '{ printf "%-15s %8.2f %14d %6d %7d %d\n", $1, $2 / 3600, $3, $4, $5, $6 }'
  exit 0
fi
locks=build-asan/fuzz-locks held=
mkdir -p "$locks"
trap '[ -z "$held" ] || rm -rf "$locks/$held"' EXIT
while :; do
  next= pending=0
  for t in $(totals | awk -v goal="$goal" '$2 < goal' | sort -k2,2n | cut -d' ' -f1); do
    pending=1
    # A lock whose campaign is gone (killed) is taken over.
    if [ -d "$locks/$t" ] && ! kill -0 "$(cat "$locks/$t/pid" 2>/dev/null || echo 0)" 2>/dev/null; then
      rm -rf "$locks/$t"
    fi
    if mkdir "$locks/$t" 2>/dev/null; then echo $$ > "$locks/$t/pid"; next=$t; held=$t; break; fi
  done
  [ "$pending" -eq 1 ] || { echo "fuzz_campaign: every target has ${goal} s"; break; }
  [ -n "$next" ] || { echo "fuzz_campaign: every target under ${goal} s is being fuzzed by another campaign"; break; }
  # The last chunk of a target is only as long as its goal still needs (at least a minute).
  done_s=$(totals | awk -v t="$next" '$1 == t { print $2 }')
  this=$(( goal - done_s < chunk ? goal - done_s : chunk ))
  [ "$this" -ge 60 ] || this=60
  echo "fuzz_campaign: $(date -u +%H:%M:%S) $next for ${this} s"
  rc=0
  tools/scripts/fuzz.sh ${build_flag[@]+"${build_flag[@]}"} --seconds "$this" --jobs 1 --ledger "$ledger" "$next" || rc=$?
  rm -rf "$locks/$next"
  held=
  [ "$rc" -ne 3 ] || { echo "fuzz_campaign: the fuzz targets did not build; fix the build, run again"; exit 3; }
  [ "$rc" -eq 0 ] || { echo "fuzz_campaign: $next found something; fix it, put the input in its corpus, run again"; exit 1; }
done
