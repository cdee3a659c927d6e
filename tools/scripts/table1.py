#!/usr/bin/env python3
"""The paper's Table I shaped from a `bifurc suite` folder (docs/results.md).

    tools/scripts/table1.py SUITE_OUT_DIR
    tools/scripts/table1.py --versus-paper SUITE_OUT_DIR

--versus-paper: the suite's runs pooled into one column beside the paper's pig row and its 95 %
intervals (success 6/7 Clopper-Pearson, false positives 1 in 7 Poisson, the mean error's t
interval): success, false positives per scan (and how many scans had 0, 1, 2 or more), target
found, error mean +- sd, median / p90 / range, insertion hits and empty ranges, mean IoU.

The suite's runs are grouped by the part of their label after the first '-' (e.g. `pig-learned`
and `phantom-learned` form the table of `learned`); within a group the pig runs come first, in
seed order, then the phantom run(s). Per subject: mean IoU, target error (mm; '-' when not
found), false positives, insertion hit, the needle's outcome (docs/needle.md: cannulated, low
or high stick, miss, not sent, with the puncture's distance from the carina), time: BIFURC after segmentation (result.json
timing_s: detection + pipeline) and segmentation itself. Then mean and sd over the subjects,
and the paper's rows beside them. Only the standard library.
"""
import csv
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results_tables import wilson  # noqa: E402  (Wilson 95 %, as the harness's aggregates)

PAPER = [  # subject, IoU, error (mm), false positives, time (s); paper Table I
    ("phantom", 0.731, 5.92, 0, 1.73), ("pig 1", 0.753, 1.73, 0, 0.82), ("pig 2", 0.610, 7.40, 1, 1.20),
    ("pig 3", 0.681, 7.40, 0, 1.09), ("pig 4", 0.610, 5.01, 0, 7.26), ("pig 5", 0.693, 17.72, 0, 1.99),
    ("pig 6", 0.606, 6.68, 0, 3.30)]


def needle_class(m):
    """The needle's outcome of one run (docs/needle.md) from its metrics."""
    if not m.get("needle_sent"):
        return "not sent"
    for key, name in (("cannulation_success", "cannulated"), ("low_stick", "low stick"),
                      ("high_stick", "high stick"), ("needle_miss", "miss")):
        if m.get(key):
            d = m.get("puncture_to_carina_mm")
            return name + (f" ({d:+.1f} mm)" if d is not None else "")
    return "not clean" + (" (vein)" if m.get("vein_crossed") else "") + (" (back wall)" if m.get("back_wall_crossed") else "")


def stats(values, digits):
    v = [x for x in values if x is not None]
    if not v:
        return "-", "-"
    sd = f"{statistics.stdev(v):.{digits}f}" if len(v) > 1 else "-"
    return f"{statistics.mean(v):.{digits}f}", sd


def versus_paper(root):
    with open(os.path.join(root, "results.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"table1: {root}/results.csv: no runs")
    n = len(rows)
    success = sum(r["success"] == "1" for r in rows)
    fps = [int(float(r["false_positives"])) for r in rows]
    hist = ", ".join(f"{sum(f == k for f in fps)} scans {k}" for k in range(max(fps) + 1) if any(f == k for f in fps))
    found = sum(r["target_found"] == "1" for r in rows)
    errs = sorted(float(r["target_bifurcation_error_mm"]) for r in rows if r["target_bifurcation_error_mm"])
    inside = sum(1.73 <= e <= 17.72 for e in errs)
    p90 = errs[int(0.9 * (len(errs) - 1))] if errs else float("nan")
    empty = sum(r.get("insertion_range_empty", "0") == "1" for r in rows)
    scored = [r for r in rows if r["target_covered"] == "1" and r.get("insertion_range_empty", "0") != "1"]
    hits = sum(r["insertion_hit"] == "1" for r in scored)
    iou = statistics.mean(float(r["mean_iou"]) for r in rows)
    print(f"| | simulated ({n} runs) | paper (6 pigs + phantom) | paper's 95 % interval |")
    print("|---|---|---|---|")
    print(f"| success | {success / n:.2f} ({success}/{n}) | 0.857 (6/7) | [0.42, 0.996] |")
    print(f"| false positives per scan | {sum(fps) / n:.2f} ({hist}) | 0.143 (1 in 7) | [0.004, 0.80] |")
    print(f"| target found | {found}/{n} | 7/7 | |")
    if errs:
        print(f"| error mean +- sd (mm) | {statistics.mean(errs):.2f} +- {statistics.stdev(errs):.2f} | "
              "7.66 +- 4.91 | mean [3.1, 12.2] |")
        print(f"| error median / p90 / range (mm) | {statistics.median(errs):.2f} / {p90:.2f} / "
              f"{errs[0]:.2f}-{errs[-1]:.2f} ({inside} of {len(errs)} inside the paper's 1.73-17.72) | "
              "6.68 / - / 1.73-17.72 | |")
    print(f"| insertion hits | {hits / len(scored) if scored else float('nan'):.2f} ({hits}/{len(scored)}; "
          f"{empty} empty ranges) | every point inside the experts' range | |")
    print(f"| mean IoU | {iou:.3f} | 0.659 | |")
    sent = [r for r in rows if r.get("needle_sent") == "1"]
    if sent:
        k = sum(r["cannulation_success"] == "1" for r in sent)
        lo, hi = wilson(k, len(sent))
        low = sum(r["low_stick"] == "1" for r in sent)
        print(f"| needle: CFA cannulated (docs/needle.md) | {k / len(sent):.2f} ({k}/{len(sent)} sent; 95 % "
              f"{lo:.2f}-{hi:.2f}; {low} low sticks; {n - len(sent)} runs sent none) | not reported | |")


def main(argv):
    if len(argv) == 3 and argv[1] == "--versus-paper":
        versus_paper(argv[2])
        return
    if len(argv) != 2:
        sys.exit(__doc__.strip())
    root = argv[1]
    with open(os.path.join(root, "results.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    groups = {}
    for r in rows:
        kind, _, backend = r["label"].partition("-")
        groups.setdefault(backend or kind, []).append((0 if kind.startswith("pig") else 1, int(r["seed"]), kind, r))
    out = []
    for backend, members in groups.items():
        members.sort(key=lambda m: (m[0], m[1]))
        out += [f"**{backend}** (`{root}`)", "",
                "| subject | IoU | error (mm) | false positives | insertion hit | needle (to the carina) | BIFURC time (s) | "
                "segmentation time (s) |",
                "|---|---|---|---|---|---|---|---|"]
        cols = {k: [] for k in ("iou", "err", "fp", "hit", "t", "seg")}
        pig = 0
        needles = []
        for _, seed, kind, r in members:
            j = json.load(open(os.path.join(root, "runs", r["label"], f"seed{seed}", "result.json")))
            m, t = j["metrics"], j["timing_s"]
            iou = m["mean_iou"]
            err = m["target_bifurcation_error_mm"]
            fp = m["false_positives"]
            hit = None if m["insertion_range_empty"] else (1 if m["insertion_hit"] else 0)
            bt = t["detection"] + t["pipeline"]
            seg = t["segmentation"]
            for k, v in zip(cols, (iou, err, fp, hit, bt, seg)):
                cols[k].append(v)
            if kind.startswith("pig"):
                pig += 1
                name = f"pig {pig} (seed {seed})"
            else:
                name = f"phantom (seed {seed})"
            needles.append(needle_class(m))
            out.append(f"| {name} | {iou:.3f} | {'-' if err is None else f'{err:.2f}'} | {fp} | "
                       f"{'empty range' if hit is None else ('yes' if hit else 'no')} | {needles[-1]} | {bt:.3f} | "
                       f"{seg:.2f} |")
        found = sum(1 for e in cols["err"] if e is not None)
        success = sum(1 for (e, fp) in zip(cols["err"], cols["fp"]) if e is not None and fp == 0)
        means = [stats(cols[k], d) for k, d in zip(cols, (3, 2, 2, 2, 3, 2))]
        out.append("| mean | " + " | ".join(m for m, _ in means[:4]) + " | " +
                   f"{sum(x.startswith('cannulated') for x in needles)}/{sum(x != 'not sent' for x in needles)} "
                   "cannulated | " + " | ".join(m for m, _ in means[4:]) + " |")
        out.append("| sd | " + " | ".join(s for _, s in means[:4]) + " | | " + " | ".join(s for _, s in means[4:]) + " |")
        hits = [h for h in cols["hit"] if h is not None]
        out += ["", f"{len(members)} subjects: target found in {found}, success (found, no false positive) "
                f"{success}/{len(members)} = {100 * success / len(members):.1f} %, insertion hits "
                f"{sum(hits)}/{len(hits)} scored (empty ranges: {len(cols['hit']) - len(hits)}).", ""]
    out += ["**Paper** (Table I)", "", "| subject | IoU | error (mm) | false positives | time (s) |", "|---|---|---|---|---|"]
    for s, iou, err, fp, t in PAPER:
        out.append(f"| {s} | {iou:.3f} | {err:.2f} | {fp} | {t:.2f} |")
    out.append("| mean | 0.659 | 7.66 | 1 in 7 | 2.61 |")
    out.append("| sd | 0.060 | 4.91 | | 2.45 |")
    out += ["", "85.7 % success, every insertion point inside the experts' range (paper)."]
    print("\n".join(out))


if __name__ == "__main__":
    main(sys.argv)
