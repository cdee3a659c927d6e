"""The study's table scripts (tools/scripts/results_tables.py, table1.py) on hand-made sweep and
suite folders whose answers are counted by hand here."""
import csv
import importlib.util
import json
import os
import subprocess
import sys

import pytest

SCRIPTS = os.path.join(os.path.dirname(__file__), "..", "..", "..", "tools", "scripts")


def load(name):
    spec = importlib.util.spec_from_file_location(name, os.path.join(SCRIPTS, name + ".py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def test_paired_over_two_keys_counts_the_configurations_of_all_a_against_all_b(tmp_path):
    # 6 anatomies; A = (nearest, most_pairs), B = (lateral, lateral); two other combinations that
    # must be ignored. A cannulates on seeds 1-3, B on 2-6: B only 4, 5, 6 (3), A only 1 (1).
    rows = []
    for seed in range(1, 7):
        for site, choose in (("nearest", "most_pairs"), ("lateral", "lateral"), ("nearest", "lateral"),
                             ("lateral", "most_pairs")):
            a = site == "nearest" and choose == "most_pairs"
            b = site == "lateral" and choose == "lateral"
            ok = (a and seed <= 3) or (b and seed >= 2) or not (a or b)
            rows.append({"row": len(rows), "config": 0, "run": "x", "label": "x", "seed": seed,
                         "needle.site_vessel": site, "needle.choose": choose, "success": "1",
                         "false_positives": "0", "cannulation_success": "1" if ok else "0",
                         "failure_cause": ""})
    write_csv(tmp_path / "results.csv", rows)
    t = load("results_tables").paired_table("needle.site_vessel=nearest,lateral;needle.choose=most_pairs,lateral",
                                            [str(tmp_path)], "cannulation_success")
    line = t.splitlines()[2].split("|")
    cells = [c.strip() for c in line[1:-1]]
    assert cells[2:8] == ["6", "3", "5", "1", "3", "0.625"]  # sign test: 2 * P(X <= 1 | n=4) = 10/16


def test_one_table_has_a_row_per_folder_and_configuration(tmp_path):
    for name, n in (("a", 2), ("b", 1)):
        d = tmp_path / name
        d.mkdir()
        rows = [{"config": i, "scan.faults.pose_delay_ms": str(25 * i), "runs": "30",
                 "cannulation_success_rate": str(0.9 - 0.1 * i), "needle_runs_sent": "28"} for i in range(n)]
        write_csv(d / "aggregate.csv", rows)
    t = load("results_tables").one_table([str(tmp_path / "a"), str(tmp_path / "b")],
                                         load("results_tables").NEEDLE_METRICS)
    lines = t.splitlines()
    assert len(lines) == 2 + 3
    assert lines[2].startswith("| `a` | pose_delay_ms=0 | 30 |")
    assert "| 0.80 |" in lines[3]


def test_needle_rates_carry_their_wilson_interval_over_the_needles_sent():
    rt = load("results_tables")
    row = {"low_stick_rate": "0.5", "needle_runs_sent": "10", "cannulation_success_rate": "0.5"}
    assert rt.cell(row, "low_stick_rate", "{:.2f}") == "0.50 (0.24-0.76)"  # Wilson(5, 10), closed form
    assert rt.cell(row, "cannulation_success_rate", "{:.2f}") == "0.50"  # its interval has its own columns
    assert rt.cell({"low_stick_rate": "", "needle_runs_sent": "0"}, "low_stick_rate", "{:.2f}") == "-"


def test_table1_names_each_runs_needle_and_pools_cannulation_with_wilson(tmp_path):
    t1 = load("table1")
    assert t1.needle_class({"needle_sent": False}) == "not sent"
    assert t1.needle_class({"needle_sent": True, "cannulation_success": True,
                            "puncture_to_carina_mm": 18.25}) == "cannulated (+18.2 mm)"
    assert t1.needle_class({"needle_sent": True, "low_stick": True, "puncture_to_carina_mm": -4}) == \
        "low stick (-4.0 mm)"
    lo, hi = t1.wilson(40, 43)  # Wilson's 95 % interval, closed form
    assert lo == pytest.approx(0.8139, abs=1e-3) and hi == pytest.approx(0.9760, abs=1e-3)
