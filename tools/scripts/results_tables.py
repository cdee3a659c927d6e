#!/usr/bin/env python3
"""Markdown tables of docs/results.md from `bifurc sweep` output folders.

    tools/scripts/results_tables.py [--bootstrap] SWEEP_DIR [SWEEP_DIR ...]
    tools/scripts/results_tables.py --brief SWEEP_DIR@KEY=V[,KEY=V...] [...]
    tools/scripts/results_tables.py --paired KEY=A,B[;KEY=A,B...] [--metric=COLUMN] SWEEP_DIR [...]
    tools/scripts/results_tables.py --needle [--one] SWEEP_DIR [...]
    tools/scripts/results_tables.py --causes SWEEP_DIR [...]

For each folder, one table: a row per configuration of aggregate.csv (the swept values, then
runs, mean IoU, target error mean +- sd / median / p90, target found, success, false positives
per scan, insertion hits). With a cv.csv (--cv leave-one-out), the held-out summary below it.
The numbers are copied from aggregate.csv, never recomputed.

--paired KEY=A,B: the same anatomies under two values of KEY, per value of the other swept keys:
successes under each, anatomies that succeed under one only, the exact two-sided sign test over
those, false positives per scan under each (a paired comparison, for a default's choice), and
the causes (failure_cause, docs/diagnosis.md) of the runs each value loses: the anatomies that
succeed under the other value only, with the cause of their failure under this one. Several
KEY=A,B joined by `;` compare the configuration of all the A values against that of all the B
values; --metric=COLUMN counts another 0/1 column of results.csv (e.g. cannulation_success).

--causes: why runs failed, from results.csv's failure_cause (docs/diagnosis.md): one row per
folder and configuration: runs, failed runs, then each cause that occurs in any row as a count
with its share of the failed runs, and the share of unknown causes.

--brief (for grids such as delta_bd x delta_t): one table with two rows per folder, the
configuration named after `@` (e.g. the paper's thresholds) and the best configuration by success
rate (ties: fewer false positives, then smaller mean error), and the leave-one-out summary of
each folder below it.

--needle: the needle's columns instead (docs/needle.md): runs, insertion hits, needles sent,
cannulation success with its 95 % Wilson interval, low and high sticks, vein and back-wall
crossings and misses over the needles sent (copied from aggregate.csv), each with its Wilson 95 %
interval (from the rate and the needles sent).

--one: every folder's configurations in one table (a row per folder and configuration).

--bootstrap: a second table per folder with 95 % percentile-bootstrap intervals of the success
rate, false positives per scan, insertion-hit rate (over runs with a covered target and a
non-empty range) and mean target error, from results.csv: 2000 resamples of the anatomies with
replacement (random.Random(2022), so the same files give the same intervals). Only the
standard library.
"""
import csv
import math
import os
import random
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

NEEDLE_METRICS = [
    ("runs", "runs", "{:.0f}"),
    ("success_rate", "success", "{:.2f}"),
    ("insertion_hit_rate", "insertion hits", "{:.2f}"),
    ("needle_runs_sent", "needles sent", "{:.0f}"),
    ("cannulation_success_rate", "cannulation", "{:.2f}"),
    ("cannulation_success_ci95_low", "95 % low", "{:.2f}"),
    ("cannulation_success_ci95_high", "95 % high", "{:.2f}"),
    ("low_stick_rate", "low stick", "{:.2f}"),
    ("high_stick_rate", "high stick", "{:.2f}"),
    ("vein_crossing_rate", "vein crossed", "{:.2f}"),
    ("back_wall_rate", "back wall", "{:.2f}"),
    ("needle_miss_rate", "miss", "{:.2f}"),
]


NEEDLE_RATES = ("low_stick_rate", "high_stick_rate", "vein_crossing_rate", "back_wall_rate", "needle_miss_rate")


def wilson(k, n, z=1.959964):
    """Wilson's 95 % interval of k successes in n trials (as the harness's aggregates)."""
    p = k / n
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, c - h), min(1.0, c + h)


def cell(row, key, spec):
    """A metric's cell; the needle's rates of outcomes with their Wilson interval over the
    needles sent (the count is the rate times needle_runs_sent, both from aggregate.csv)."""
    text = fmt(spec, row.get(key, ""))
    if key in NEEDLE_RATES:
        try:
            n = int(float(row["needle_runs_sent"]))
            k = round(float(row[key]) * n)
        except (KeyError, ValueError):
            return text
        if n > 0:
            lo, hi = wilson(k, n)
            text += f" ({lo:.2f}-{hi:.2f})"
    return text


def fmt(spec, value):
    try:
        return spec.format(float(value))
    except ValueError:
        return value or "-"


def table(folder, metrics=METRICS):
    path = os.path.join(folder, "aggregate.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"results_tables: {path}: no configurations")
    swept = _swept(rows)
    head = swept + [m[1] for m in metrics]
    out = [f"`{folder}`", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        cells = [r[k] for k in swept] + [cell(r, key, spec) for key, _, spec in metrics]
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


def one_table(folders, metrics=METRICS):
    """Every folder's configurations in one table: the folder, its swept values, the metrics."""
    head = ["folder", "configuration"] + [m[1] for m in metrics]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for folder in folders:
        path = os.path.join(folder, "aggregate.csv")
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        if not rows:
            sys.exit(f"results_tables: {path}: no configurations")
        swept = _swept(rows)
        for r in rows:
            config = ", ".join(f"{k.split('.')[-1]}={r[k]}" for k in swept) or "-"
            cells = [f"`{os.path.basename(folder)}`", config] + [cell(r, key, spec) for key, _, spec in metrics]
            out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def paired_table(spec, folders, metric="success"):
    """KEY=A,B: per folder and per value of the other swept keys, the same anatomies under A and
    under B: how many succeed under each, how many change (A only / B only), the exact two-sided
    sign test over the changed ones, and the false positives per scan under each.
    KEY1=A1,B1;KEY2=A2,B2 compares the configuration of every A against that of every B;
    `metric` (a 0/1 column of results.csv) is what counts as a success."""
    pairs = []
    for part in spec.split(";"):
        k, _, vals = part.partition("=")
        va, _, vb = vals.partition(",")
        if not k or not va or not vb:
            sys.exit(f"results_tables: --paired {spec}: expected KEY=A,B[;KEY=A,B...]")
        pairs.append((k, va, vb))
    keys = [k for k, _, _ in pairs]
    a = "+".join(va for _, va, _ in pairs)
    b = "+".join(vb for _, _, vb in pairs)
    head = ["folder", "other keys", "anatomies", f"{metric} {a}", f"{metric} {b}", f"{a} only",
            f"{b} only", "sign test p", f"FP/scan {a}", f"FP/scan {b}", f"{a} loses (cause under {a})",
            f"{b} loses (cause under {b})"]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for folder in folders:
        with open(os.path.join(folder, "results.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        for k in keys + [metric]:
            if not rows or k not in rows[0]:
                sys.exit(f"results_tables: {folder}/results.csv: no column {k}")
        others = [k for k in rows[0] if "." in k and k not in keys]
        groups = {}
        for r in rows:
            g = tuple(r[k] for k in others)
            side = a if all(r[k] == va for k, va, _ in pairs) else b if all(r[k] == vb for k, _, vb in pairs) else None
            if side is not None:
                groups.setdefault(g, {}).setdefault(side, {})[r["seed"]] = r
        for g, by in groups.items():
            if a not in by or b not in by:
                continue
            seeds = sorted(set(by[a]) & set(by[b]))
            sa = [by[a][x][metric] == "1" for x in seeds]
            sb = [by[b][x][metric] == "1" for x in seeds]
            only_a = sum(x and not y for x, y in zip(sa, sb))
            only_b = sum(y and not x for x, y in zip(sa, sb))
            n = only_a + only_b
            k = min(only_a, only_b)
            p = min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n) if n else 1.0
            fa = sum(float(by[a][x]["false_positives"]) for x in seeds) / len(seeds)
            fb = sum(float(by[b][x]["false_positives"]) for x in seeds) / len(seeds)
            other = ", ".join(f"{k2.split('.')[-1]}={v}" for k2, v in zip(others, g)) or "-"
            lost_a = _cause_counts(by[a][x] for x, y, z in zip(seeds, sa, sb) if z and not y)
            lost_b = _cause_counts(by[b][x] for x, y, z in zip(seeds, sa, sb) if y and not z)
            out.append("| " + " | ".join([f"`{os.path.basename(folder)}`", other, str(len(seeds)),
                                          str(sum(sa)), str(sum(sb)), str(only_a), str(only_b),
                                          f"{p:.3f}", f"{fa:.2f}", f"{fb:.2f}", lost_a, lost_b]) + " |")
    return "\n".join(out)


def _cause_counts(rows):
    """'target:erosion 3, fp:artery_vein 1' over the rows' failure_cause ('-' when none)."""
    counts = {}
    for r in rows:
        c = r.get("failure_cause") or "not_diagnosed"
        counts[c] = counts.get(c, 0) + 1
    return ", ".join(f"{c} {n}" for c, n in sorted(counts.items(), key=lambda x: (-x[1], x[0]))) or "-"


def causes_table(folders):
    """Per folder and configuration: runs, failed, each cause as count (share of failed), unknown share."""
    groups = []
    for folder in folders:
        with open(os.path.join(folder, "results.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        if not rows or "failure_cause" not in rows[0]:
            sys.exit(f"results_tables: {folder}/results.csv: no column failure_cause (a sweep before the diagnosis)")
        keys = [k for k in rows[0] if "." in k]
        by = {}
        for r in rows:
            by.setdefault(tuple(r[k] for k in keys), []).append(r)
        for g, rs in by.items():
            other = ", ".join(f"{k.split('.')[-1]}={v}" for k, v in zip(keys, g)) or "-"
            groups.append((f"`{os.path.basename(folder)}`", other, rs))
    causes = []
    for _, _, rs in groups:
        for r in rs:
            c = r.get("failure_cause") or ("not_diagnosed" if r["success"] != "1" else "")
            if c and c not in causes:
                causes.append(c)
    order = {"target:" + s: i for i, s in enumerate(["segmentation", "erosion", "tracking", "denoising", "typing",
                                                     "merging", "pairing", "grouping", "matching", "method", "unknown"])}
    causes.sort(key=lambda c: (0, order[c]) if c in order else (1, c))
    head = ["folder", "configuration", "runs", "failed"] + causes + ["unknown"]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for folder, other, rs in groups:
        failed = [r for r in rs if r["success"] != "1"]
        cells = [folder, other, str(len(rs)), str(len(failed))]
        for c in causes:
            n = sum(1 for r in failed if (r.get("failure_cause") or "not_diagnosed") == c)
            cells.append(f"{n} ({n / len(failed):.2f})" if n else "0")
        unknown = sum(1 for r in failed if "unknown" in (r.get("failure_cause") or "unknown"))
        cells.append(f"{unknown / len(failed):.2f}" if failed else "-")
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def _swept(rows):
    known = {m[0] for m in METRICS} | {"config"}
    return [k for k in rows[0] if k not in known and "." in k]


def _same(a, b):
    try:
        return abs(float(a) - float(b)) < 1e-9
    except ValueError:
        return a == b


def brief_table(specs):
    """Rows at the named configuration and the best one, per folder (see --brief)."""
    head = ["folder", "row", "configuration"] + [m[1] for m in METRICS if m[0] != "runs"]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    notes = []
    for spec in specs:
        folder, _, at = spec.partition("@")
        with open(os.path.join(folder, "aggregate.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        if not rows:
            sys.exit(f"results_tables: {folder}/aggregate.csv: no configurations")
        swept = _swept(rows)
        want = dict(kv.split("=", 1) for kv in at.split(",") if kv)
        for k in want:
            if k not in swept:
                sys.exit(f"results_tables: {spec}: {k} is not a swept key of {folder} ({', '.join(swept)})")
        named = [r for r in rows if all(_same(r[k], v) for k, v in want.items())]
        if want and not named:
            sys.exit(f"results_tables: {spec}: no configuration of {folder} has {at}")

        def rank(r):
            err = _num(r.get("target_error_mean_mm", ""))
            return (-float(r["success_rate"]), float(r["false_positives_per_scan"]),
                    err if err is not None else 1e9)
        best = min(rows, key=rank)
        picks = ([("given", named[0])] if named else []) + [("best", best)]
        for label, r in picks:
            conf = ", ".join(f"{k.split('.')[-1]}={r[k]}" for k in swept)
            cells = [fmt(sp, r.get(key, "")) for key, _, sp in METRICS if key != "runs"]
            out.append("| " + " | ".join([f"`{os.path.basename(folder)}`", label, conf] + cells) + " |")
        loo = table(folder).split("\n")[-1]
        if loo.startswith("Leave-one-out"):
            notes.append(f"`{os.path.basename(folder)}`: {loo}")
    return "\n".join(out + [""] + ["- " + n for n in notes])


def _num(x):
    return float(x) if x not in ("", None) else None


def _stats(rows):
    """success rate, FP per scan, insertion-hit rate, mean error of a list of results.csv rows."""
    n = len(rows)
    success = sum(_num(r["success"]) for r in rows) / n
    fps = sum(_num(r["false_positives"]) for r in rows) / n
    scored = [r for r in rows if r["target_covered"] == "1" and r.get("insertion_range_empty", "0") != "1"]
    hits = sum(_num(r["insertion_hit"]) for r in scored) / len(scored) if scored else None
    errors = [_num(r["target_bifurcation_error_mm"]) for r in rows if r["target_bifurcation_error_mm"] != ""]
    error = sum(errors) / len(errors) if errors else None
    return [success, fps, hits, error]


def bootstrap_table(folder, resamples=2000):
    path = os.path.join(folder, "results.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(folder, "aggregate.csv"), newline="") as f:
        agg = list(csv.DictReader(f))
    known = {m[0] for m in METRICS} | {"config"}
    swept = [k for k in agg[0] if k not in known and "." in k]
    names = ["success", "FP/scan", "insertion hits", "error mean (mm)"]
    head = swept + ["runs"] + [f"{n} [95 % CI]" for n in names]
    out = [f"`{folder}` (bootstrap over anatomies, {resamples} resamples)", "",
           "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for a in agg:
        mine = [r for r in rows if r["config"] == a["config"]]
        point = _stats(mine)
        rng = random.Random(2022)
        draws = [[] for _ in names]
        for _ in range(resamples):
            sample = [mine[rng.randrange(len(mine))] for _ in mine]
            for k, v in enumerate(_stats(sample)):
                if v is not None:
                    draws[k].append(v)
        cells = []
        for k, p in enumerate(point):
            d = sorted(draws[k])
            if p is None or not d:
                cells.append("-")
                continue
            lo, hi = d[int(0.025 * (len(d) - 1))], d[int(0.975 * (len(d) - 1))]
            digits = 2
            cells.append(f"{p:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]")
        out.append("| " + " | ".join([a[k] for k in swept] + [str(len(mine))] + cells) + " |")
    return "\n".join(out)


def main(argv):
    args = argv[1:]
    boot = "--bootstrap" in args
    brief = "--brief" in args
    needle = "--needle" in args
    one = "--one" in args
    args = [a for a in args if a not in ("--bootstrap", "--brief", "--needle", "--one")]
    if not args:
        sys.exit(__doc__.strip())
    if args[0] == "--causes":
        if len(args) < 2:
            sys.exit(__doc__.strip())
        print(causes_table(args[1:]))
        return
    if args[0] == "--paired":
        metric = "success"
        if len(args) >= 3 and args[2].startswith("--metric="):
            metric = args[2].split("=", 1)[1]
            del args[2]
        if len(args) < 3:
            sys.exit(__doc__.strip())
        print(paired_table(args[1], args[2:], metric))
        return
    if brief:
        print(brief_table(args))
        return
    if one:
        print(one_table(args, NEEDLE_METRICS if needle else METRICS))
        return
    parts = []
    for d in args:
        parts.append(table(d, NEEDLE_METRICS if needle else METRICS))
        if boot:
            parts.append(bootstrap_table(d))
    print("\n\n".join(parts))


if __name__ == "__main__":
    main(sys.argv)
