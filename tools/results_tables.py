#!/usr/bin/env python3
"""Markdown tables of docs/results.md from `bifurc sweep` output folders.

    tools/results_tables.py SWEEP_DIR [SWEEP_DIR ...]

For each folder, one table: a row per configuration of aggregate.csv (the swept values, then
runs, mean IoU, target error mean +- sd / median / p90, target found, success, false positives
per scan, insertion hits). With a cv.csv (--cv leave-one-out), the held-out summary below it.
Only the standard library: the numbers are copied, never recomputed.
"""
import csv
import os
import sys

METRICS = [
    ("runs", "runs", "{:.0f}"),
    ("mean_iou", "IoU", "{:.3f}"),
    ("target_error_mean_mm", "error mean", "{:.2f}"),
    ("target_error_sd_mm", "sd", "{:.2f}"),
    ("target_error_median_mm", "median", "{:.2f}"),
    ("target_error_p90_mm", "p90", "{:.2f}"),
    ("target_found_rate", "found", "{:.2f}"),
    ("success_rate", "success", "{:.2f}"),
    ("false_positives_per_scan", "FP/scan", "{:.2f}"),
    ("insertion_hit_rate", "insertion hits", "{:.2f}"),
]


def fmt(spec, value):
    try:
        return spec.format(float(value))
    except ValueError:
        return value or "-"


def table(folder):
    path = os.path.join(folder, "aggregate.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"results_tables: {path}: no configurations")
    known = {m[0] for m in METRICS} | {"config"}
    swept = [k for k in rows[0] if k not in known and "." in k]
    head = swept + [m[1] for m in METRICS]
    out = [f"`{folder}`", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        cells = [r[k] for k in swept] + [fmt(spec, r.get(key, "")) for key, _, spec in METRICS]
        out.append("| " + " | ".join(cells) + " |")
    cv = os.path.join(folder, "cv.csv")
    if os.path.exists(cv):
        with open(cv, newline="") as f:
            folds = list(csv.DictReader(f))
        if folds:
            ins = sum(float(x["in_sample_success_rate"]) for x in folds) / len(folds)
            held = sum(float(x["held_out_success"]) for x in folds) / len(folds)
            picks = {}
            for x in folds:
                key = " ".join(f"{k}={x[k]}" for k in swept)
                picks[key] = picks.get(key, 0) + 1
            chosen = ", ".join(f"{k} ({n} folds)" for k, n in sorted(picks.items(), key=lambda kv: -kv[1]))
            out += ["", f"Leave-one-out over {len(folds)} anatomies: mean in-sample success "
                    f"{ins:.2f}, held-out success {held:.2f}; chosen: {chosen}."]
    return "\n".join(out)


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__.strip())
    print("\n\n".join(table(d) for d in argv[1:]))


if __name__ == "__main__":
    main(sys.argv)
