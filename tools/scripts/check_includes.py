#!/usr/bin/env python3
"""The module graph of the source tree (docs/contributing.md, "Layers"): a module is a .h/.cc
pair (path without extension) outside tests/, an edge an #include "..." of another project
header. Prints every pair of modules that include each other and exits 1 if there is one.

  tools/scripts/check_includes.py [REPO]      (default: this repository)"""
import collections
import os
import re
import subprocess
import sys


def mutual_pairs(repo):
    listed = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], capture_output=True, text=True,
                            cwd=repo, check=True).stdout.split()
    edges = collections.defaultdict(set)
    for f in listed:
        if not f.endswith((".h", ".cc")) or f.startswith("tests/") or not os.path.exists(os.path.join(repo, f)):
            continue
        module = os.path.splitext(f)[0]
        with open(os.path.join(repo, f), encoding="utf-8", errors="replace") as text:
            for included in re.findall(r'#include "([^"]+)"', text.read()):
                other = os.path.splitext(included)[0]
                if other != module:
                    edges[module].add(other)
    return sorted({tuple(sorted((a, b))) for a in edges for b in edges[a] if a in edges.get(b, ())})


if __name__ == "__main__":
    repo = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    pairs = mutual_pairs(repo)
    for a, b in pairs:
        print(f"check_includes: {a} and {b} include each other")
    if not pairs:
        print("check_includes: no pair of modules includes each other")
    sys.exit(1 if pairs else 0)
