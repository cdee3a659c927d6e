#!/usr/bin/env python3
"""Compares two folders written by tools/scripts/same_bytes.sh write, file by file.

  same_bytes.py [--tree /old/checkout=/new/checkout]... DIR_A DIR_B


Every file must exist in both and be the same bytes, except for what differs between two runs
of one build: in JSON, the wall times (`timing_s`, `seconds`, `*_seconds`, `timings_ms`,
`total_seconds`, `ms_per_frame_by_stage`, a robot scan's `wall_time_s` and `real_time_factor`), which stages came from a cache (`cached_stages`), the stage keys
(`stage_keys`: they name the code's version and its cache layout, not a result) and the
program's version; in CSV, the `seconds` column; in summary.txt, the `time:` line and the
"... s" timings; in report.html, the page's embedded copy of those. JSON files are compared as
data with those fields removed (their text is also the same when nothing else differs);
everything else byte for byte. Prints one line per differing file and the counts; exit 1 when
any differ.
"""
import json
import os
import re
import sys

VOLATILE_KEYS = {"timing_s", "seconds", "timings_ms", "total_seconds", "cached_stages", "stage_keys",
                 "bifurc_version", "ms_per_frame_by_stage", "wall_time_s", "real_time_factor"}
# Paths of the source tree the build names (the shipped model): two builds in two checkouts
# name their own; --tree A=B says that A in the first folder's files is B in the second's.
TREES = []


def strip(value):
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items()
                if k not in VOLATILE_KEYS and not k.endswith("_seconds")}
    if isinstance(value, list):
        return [strip(v) for v in value]
    return value


def csv_without_seconds(text):
    lines = text.splitlines()
    if not lines:
        return lines
    header = lines[0].split(",")
    drop = [i for i, h in enumerate(header) if h in ("seconds", "time_s_wall")]
    if not drop:
        return lines
    out = []
    for line in lines:
        cells = line.split(",")
        out.append(",".join(c for i, c in enumerate(cells) if i not in drop))
    return out


def summary_without_times(text):
    out = []
    for line in text.splitlines():
        if line.strip().startswith("time:"):
            continue
        out.append(re.sub(r"\b\d+\.\d+ s\b", "T s", line))
    return out


def strip_tables(value):
    # Column-wise tables ({"columns": [...], "data": [[...], ...]}) without their time columns.
    if isinstance(value, dict):
        value = {k: strip_tables(v) for k, v in value.items()}
        cols, data = value.get("columns"), value.get("data")
        if isinstance(cols, list) and isinstance(data, list) and len(cols) == len(data):
            keep = [i for i, c in enumerate(cols) if c not in ("seconds",)]
            value["columns"] = [cols[i] for i in keep]
            value["data"] = [data[i] for i in keep]
        return value
    if isinstance(value, list):
        return [strip_tables(v) for v in value]
    return value


def page_without_times(text):
    # The page embeds its data (result.json, summary.txt, the tables, the file list) as one JSON
    # document: compared as data without the times, the rest of the page as text.
    m = re.search(r'(<script type="application/json" id="bifurc-data">)(.*?)(</script>)', text, re.S)
    if not m:
        return text
    data = strip_tables(strip(json.loads(m.group(2))))
    data = json.loads(summaries_without_times(json.dumps(data, sort_keys=True)))
    for f in data.get("files", []) if isinstance(data.get("files"), list) else []:
        if isinstance(f, dict) and re.search(r"(result\.json|summary\.txt|suite\.json|results\.csv)$", f.get("path", "")):
            f["bytes"] = "N"
    return text[:m.start(2)] + json.dumps(data, sort_keys=True) + text[m.end(2):]


def summaries_without_times(text):
    text = re.sub(r"\b\d+\.\d+ s\b", "T s", text)
    return re.sub(r"time:[^\\\n\"]*", "time:", text)


def same(path_a, path_b):
    with open(path_a, "rb") as f:
        a = f.read()
    with open(path_b, "rb") as f:
        b = f.read()
    for old, new in TREES:
        a = a.replace(old.encode(), new.encode())
    if a == b:
        return True
    name = os.path.basename(path_a)
    if name.endswith(".json"):
        try:
            return strip(json.loads(a)) == strip(json.loads(b))
        except ValueError:
            return False
    if name.endswith(".csv"):
        return csv_without_seconds(a.decode()) == csv_without_seconds(b.decode())
    if name == "summary.txt":
        return summary_without_times(a.decode()) == summary_without_times(b.decode())
    if name.endswith(".html") or name.endswith(".js"):
        return page_without_times(a.decode()) == page_without_times(b.decode())
    return False


def files(root):
    out = set()
    for d, _, names in os.walk(root):
        for n in names:
            out.add(os.path.relpath(os.path.join(d, n), root))
    return out


def main():
    args = sys.argv[1:]
    while args and args[0] == "--tree":
        old, _, new = args[1].partition("=")
        TREES.append((old, new))
        args = args[2:]
    if len(args) != 2:
        print("usage: same_bytes.py [--tree A=B]... DIR_A DIR_B", file=sys.stderr)
        return 2
    a_root, b_root = args
    a, b = files(a_root), files(b_root)
    differ = 0
    for rel in sorted(a - b):
        print("only in " + a_root + ": " + rel)
    for rel in sorted(b - a):
        print("only in " + b_root + ": " + rel)
    identical = 0
    for rel in sorted(a & b):
        pa, pb = os.path.join(a_root, rel), os.path.join(b_root, rel)
        with open(pa, "rb") as f, open(pb, "rb") as g:
            if f.read() == g.read():
                identical += 1
                continue
        if same(pa, pb):
            continue
        differ += 1
        print("differs: " + rel)
    both = len(a & b)
    print(f"same_bytes: {both} files in both, {identical} byte for byte, {both - identical - differ} the same "
          f"but for wall times, cache flags and stage keys, {differ} different, "
          f"{len(a ^ b)} in one folder only")
    return 1 if differ or (a ^ b) else 0


if __name__ == "__main__":
    sys.exit(main())
