#!/usr/bin/env bash
# A full disk: `bifurc run` and `bifurc dataset` with --out on a small tmpfs that
# fills up must print one line on stderr naming the file that could not be written, exit 2,
# and leave no result.json. The tmpfs is mounted in a user + mount namespace (unshare -rm), so
# no root is needed; where the kernel forbids user namespaces the test is skipped (exit 77,
# ctest SKIP_RETURN_CODE) with the reason. Sizes: 64 KiB (full at the first outputs) and
# 1 MiB (full later, at the figures or the page), so that different files fail.
#   tests/tools/cli/full_disk_test.sh build/bin/bifurc
set -uo pipefail
cd "$(dirname "$0")/../../.."
bifurc="$(realpath "$1")"
if ! unshare -rm sh -c 'd=$(mktemp -d) && mount -t tmpfs -o size=64k tmpfs "$d"' 2>/dev/null; then
  echo "SKIP: cannot mount a tmpfs in a user namespace here (unshare -rm; kernel.unprivileged_userns_clone?)"
  exit 77
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
failures=0
check() {  # name, size, bifurc arguments (with OUT for the output folder)
  local name=$1 size=$2
  shift 2
  local args=("${@//OUT/$tmp/mnt/out}")
  mkdir -p "$tmp/mnt"
  # In the namespace: mount, run, then record what is left in the folder (the mount goes with it).
  unshare -rm bash -c '
    mount -t tmpfs -o size='"$size"' tmpfs "$1/mnt" || exit 99
    shift
    dir=$1; shift
    "$@" > "$dir/stdout" 2> "$dir/stderr"
    echo $? > "$dir/rc"
    [ -e "$dir/mnt/out/result.json" ] && echo yes > "$dir/result" || echo no > "$dir/result"
  ' _ "$tmp" "$tmp" "$bifurc" "${args[@]}"
  local rc lines err
  rc=$(cat "$tmp/rc"); err=$(cat "$tmp/stderr"); lines=$(wc -l < "$tmp/stderr")
  local ok=1
  [ "$rc" = 2 ] || { echo "FAIL $name ($size): exit $rc, expected 2"; ok=0; }
  [ "$lines" = 1 ] || { echo "FAIL $name ($size): $lines lines on stderr, expected 1"; ok=0; }
  # The line names a file under --out and says why.
  echo "$err" | grep -q "^bifurc: $tmp/mnt/out/[^ ]*: .*No space left on device" ||
    { echo "FAIL $name ($size): the line does not name a file under --out with ENOSPC"; ok=0; }
  [ "$(cat "$tmp/result")" = no ] || { echo "FAIL $name ($size): result.json was written"; ok=0; }
  if [ $ok = 1 ]; then echo "ok   $name ($size): $err"; else echo "     stderr: $err"; failures=$((failures + 1)); fi
}
short=(--set scan.length_mm=20)
check run 64k run scenarios/default.yaml "${short[@]}" --out OUT
check run 1m run scenarios/default.yaml "${short[@]}" --out OUT
check "run --save images" 1m run scenarios/default.yaml "${short[@]}" --save images,masks --out OUT
check dataset 64k dataset scenarios/default.yaml --seeds 1..2 "${short[@]}" --quiet --out OUT
exit $((failures > 0))
