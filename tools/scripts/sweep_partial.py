#!/usr/bin/env python3
"""results.csv of the anatomies a stopped sweep finished, from its rows.journal.

    tools/scripts/sweep_partial.py SWEEP_DIR HEADER_CSV OUT_DIR

A sweep writes results.csv only when every row is done; its rows.journal holds the rows done so
far (`row<TAB>csv line<TAB>hash`, docs/sweeps.md). This writes OUT_DIR/results.csv with the rows
of every anatomy whose rows under *all* configurations are done (so that a paired comparison
between configurations stays paired), in row order, and prints how many anatomies that is.
HEADER_CSV: a finished results.csv of a sweep with the same swept keys (the journal has no
header). The output is marked as partial by its folder name; the study says which anatomies it
holds. Only the standard library.
"""
import csv
import json
import os
import sys


def main(argv):
    if len(argv) != 4:
        sys.exit(__doc__.strip())
    src, header_csv, out = argv[1:]
    meta = json.load(open(os.path.join(src, "sweep.json")))
    nc = len(meta["configs"])
    with open(header_csv, newline="") as f:
        header = next(csv.reader(f))
    keys = [k for k in header if "." in k]
    if keys != meta["param_keys"]:
        sys.exit(f"sweep_partial: {header_csv}: swept keys {keys}, the sweep's are {meta['param_keys']}")
    rows = {}
    with open(os.path.join(src, "rows.journal")) as f:
        for line in f:
            parts = line.rstrip("\n").split("\t")
            if len(parts) >= 2:
                rows[int(parts[0])] = parts[1]
    # Row r = config * members + member (sweep.cc Finish).
    members = len(meta["population"]) if isinstance(meta["population"], list) else None
    if members is None:
        sys.exit(f"sweep_partial: {src}/sweep.json: no population list")
    done = [k for k in range(members) if all(c * members + k in rows for c in range(nc))]
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "results.csv"), "w") as f:
        f.write(",".join(header) + "\n")
        for c in range(nc):
            for k in done:
                f.write(rows[c * members + k] + "\n")
    print(f"{out}: {len(done)} of {members} anatomies ({', '.join(meta['population'][k] for k in done)})")


if __name__ == "__main__":
    main(sys.argv)
