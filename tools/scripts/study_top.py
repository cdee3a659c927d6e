#!/usr/bin/env python3
"""A suite of a sweep's K best configurations (by match_chi2) on other seeds (tools/scripts/study.sh).

    tools/scripts/study_top.py AGGREGATE_CSV K SCENARIO SEEDS
    tools/scripts/study_top.py --score SUITE_DIR

Prints a suite YAML: one entry per configuration (label cN, N its index in the sweep), each with
the swept keys as `set` (and the sweep's --set keys from its sweep.json), over SEEDS (A..B).

--score: that suite's runs scored per label against the paper's Table I, as the fits were (the
same targets and scales as tools/scripts/study.sh's PAPER_MATCH): a Markdown table of found, success,
false positives per scan, error mean and sd, IoU and the chi-square. Only the standard library.
"""
import csv
import json
import os
import statistics
import sys

# tools/scripts/study.sh PAPER_MATCH: target and scale per metric.
PAPER = {"success": (0.857, 0.13), "fp": (0.143, 0.14), "err_mean": (7.66, 1.86),
         "err_sd": (4.91, 1.42), "iou": (0.659, 0.023)}


def score(folder):
    path = os.path.join(folder, "results.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"study_top: {path}: no runs")
    labels = {}
    for r in rows:
        labels.setdefault(r["label"], []).append(r)
    print("| configuration | runs | found | success | FP/scan | error mean (mm) | error sd (mm) | IoU | chi2 |")
    print("|---|---|---|---|---|---|---|---|---|")
    for label, rs in labels.items():
        n = len(rs)
        errs = [float(r["target_bifurcation_error_mm"]) for r in rs if r["target_bifurcation_error_mm"]]
        v = {"success": sum(r["success"] == "1" for r in rs) / n,
             "fp": sum(float(r["false_positives"]) for r in rs) / n,
             "err_mean": statistics.mean(errs) if errs else float("nan"),
             "err_sd": statistics.stdev(errs) if len(errs) > 1 else float("nan"),
             "iou": statistics.mean(float(r["mean_iou"]) for r in rs)}
        chi2 = sum(((v[k] - t) / s) ** 2 for k, (t, s) in PAPER.items())
        found = sum(r["target_found"] == "1" for r in rs) / n
        print(f"| {label} | {n} | {found:.2f} | {v['success']:.2f} | {v['fp']:.2f} | {v['err_mean']:.2f} | "
              f"{v['err_sd']:.2f} | {v['iou']:.3f} | {chi2:.2f} |")


def main(argv):
    if len(argv) == 3 and argv[1] == "--score":
        score(argv[2])
        return
    if len(argv) != 5:
        sys.exit(__doc__.strip())
    path, k, scenario, seeds = argv[1], int(argv[2]), argv[3], argv[4]
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("match_chi2")]
    rows.sort(key=lambda r: float(r["match_chi2"]))
    meta = json.load(open(os.path.join(os.path.dirname(path), "sweep.json")))
    fixed = list(meta["definition"].get("set", []))
    keys = [c for c in rows[0] if "." in c and c != "match_chi2"]
    print(f"name: top{k}")
    print(f"description: the {k} best configurations of {path} (match_chi2) on seeds {seeds}")
    print("runs:")
    for r in rows[:k]:
        sets = [o.split("=", 1) for o in fixed] + [[c, r[c]] for c in keys]
        body = ", ".join(f"{a}: {b}" for a, b in sets)
        print(f"  - {{scenario: {os.path.abspath(scenario)}, seeds: {seeds}, label: c{r['config']}, set: {{{body}}}}}")


if __name__ == "__main__":
    main(sys.argv)
