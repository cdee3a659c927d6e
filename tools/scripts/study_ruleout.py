#!/usr/bin/env python3
"""Which segmentation error kinds the paper's Table I rules out (docs/results.md).

    tools/scripts/study_ruleout.py SWEEP_DIR [SWEEP_DIR ...]

Reads the aggregate.csv of the fit sweeps (random mixes of the degraded backend's error kinds,
each scored on the same calibration pigs) and, for each error kind, bins the mixes by its value
and prints per bin: how many mixes, their mean false positives per scan, target-found rate and
success rate, and the share of mixes that are inconsistent with the paper: more false positives
per scan than the one-sided 95 % Poisson upper bound of 1 event in 7 subjects (4.74 / 7 = 0.68),
or a success rate below the two-sided 95 % Clopper-Pearson lower bound of 6 / 7 (0.42).
Bins are fixed edges per key (EDGES); a key swept in only some folders is binned over the mixes
that swept it. Only the standard library; the numbers come from aggregate.csv as written.
"""
import csv
import os
import sys

FP_UPPER = 4.74 / 7   # Poisson, 1 event, one-sided 95 %
SUCCESS_LOWER = 0.421  # Clopper-Pearson 6/7, two-sided 95 %

PREFIX = "segmentation.degraded."
EDGES = {
    "boundary_noise_px": [0.5, 1.5, 2.5, 4.0],
    "boundary_noise_scale_px": [3, 6, 8, 10, 13, 16],
    "bias_px": [-2, -1.5, -1, -0.5, 0.5],
    "temporal_correlation": [0.5, 0.7, 0.8, 0.9, 0.95],
    "merge_probability": [0, 0.001, 0.05, 0.1, 0.3],
    "spurious_rate": [0, 0.003, 0.01, 0.03, 0.1, 0.3],
    "spurious_lifetime_frames": [3, 6, 10, 15, 21],
    "miss_vessel_probability": [0, 0.001, 0.02, 0.05, 0.1],
    "miss_frame_probability": [0, 0.001, 0.01, 0.02, 0.05],
    "split_lag_mm": [0, 0.5, 2, 5, 8, 12],
}


def load(folders):
    mixes = []
    for d in folders:
        path = os.path.join(d, "aggregate.csv")
        try:
            with open(path, newline="") as f:
                mixes += list(csv.DictReader(f))
        except OSError as e:
            sys.exit(f"study_ruleout: {path}: {e.strerror}")
    if not mixes:
        sys.exit("study_ruleout: no configurations in " + " ".join(folders))
    return mixes


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__.strip())
    mixes = load(argv[1:])
    print(f"{len(mixes)} mixes from {', '.join(argv[1:])}; paper bounds: FP/scan > {FP_UPPER:.2f} "
          f"or success < {SUCCESS_LOWER:.2f} is inconsistent with Table I.\n")
    print("| error kind | range | mixes | FP/scan | found | success | FP above bound | success below bound |")
    print("|---|---|---|---|---|---|---|---|")
    for key, edges in EDGES.items():
        col = PREFIX + key
        have = [m for m in mixes if m.get(col, "") != ""]
        for lo, hi in zip(edges, edges[1:]):
            last = hi == edges[-1]
            sel = [m for m in have if lo <= float(m[col]) < hi or (last and float(m[col]) == hi)]
            if not sel:
                continue
            n = len(sel)
            fp = sum(float(m["false_positives_per_scan"]) for m in sel) / n
            found = sum(float(m["target_found_rate"]) for m in sel) / n
            success = sum(float(m["success_rate"]) for m in sel) / n
            fp_out = sum(float(m["false_positives_per_scan"]) > FP_UPPER for m in sel) / n
            su_out = sum(float(m["success_rate"]) < SUCCESS_LOWER for m in sel) / n
            rng = f"[{lo:g}, {hi:g}{']' if last else ')'}"
            print(f"| {key} | {rng} | {n} | {fp:.2f} | {found:.2f} | {success:.2f} | "
                  f"{100 * fp_out:.0f} % | {100 * su_out:.0f} % |")


if __name__ == "__main__":
    main(sys.argv)
