"""bifurc.suite and bifurc.sweep: the tables `bifurc suite` and `bifurc sweep` write."""

import _thread
import csv
import json
import threading
import time

import pytest

from conftest import DEFAULT, SHORT_SET, cli, load_json


@pytest.fixture(scope="module")
def suite_file(tmp_path_factory):
    d = tmp_path_factory.mktemp("suite")
    f = d / "tiny.yaml"
    f.write_text(f"name: tiny\nruns:\n  - scenario: {DEFAULT}\n    seeds: [1, 2]\n"
                 f"    set: [{', '.join(SHORT_SET)}]\n")
    return f


def test_suite_metrics_equal_the_cli_tables(bifurc, suite_file, tmp_path):
    out = tmp_path / "cli"
    cli("suite", str(suite_file), "--out", str(out), "--quiet")
    s = bifurc.suite(suite_file, jobs=2)
    assert s["name"] == "tiny" and [r["id"] for r in s["runs"]] == ["default/seed1", "default/seed2"]
    assert json.dumps(s["aggregate"], sort_keys=True) == json.dumps(load_json(out / "aggregate.json"), sort_keys=True)
    with open(out / "results.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 2
    assert s["aggregate"]["causes"]["total"]["runs"] == 2
    assert s["aggregate"]["causes"]["total"]["failed"] == sum(1 for x in rows if x["success"] != "1")
    # Every metric of a run is the run's own result.json metric.
    one = bifurc.run(DEFAULT, set=SHORT_SET + ["seed=2"], jobs=2)
    for k, v in one.metrics.items():
        if k in s["runs"][1]["metrics"]:
            assert s["runs"][1]["metrics"][k] == v, k


def test_sweep_rows_are_its_results_csv(bifurc, tmp_path):
    out = tmp_path / "sweep"
    r = bifurc.sweep(DEFAULT, out, {"pipeline.delta_s_px": "5,6"}, set=SHORT_SET, jobs=2)
    assert len(r["rows"]) == 2
    with open(out / "results.csv") as f:
        rows = list(csv.DictReader(f))
    assert [str(x["pipeline.delta_s_px"]) for x in r["rows"]] == [row["pipeline.delta_s_px"] for row in rows]
    assert r["aggregate"] and "success_rate" in r["aggregate"][0]
    # Why rows failed, per configuration: the failed rows of results.csv.
    assert [g["config"] for g in r["causes"]["groups"]] == [0, 1]
    for g in r["causes"]["groups"]:
        failed = [x for x in rows if x["config"] == str(g["config"]) and x["success"] != "1"]
        assert g["runs"] == 1 and g["failed"] == len(failed)
    with pytest.raises(bifurc.InputError, match="pipeline.nope"):
        bifurc.sweep(DEFAULT, tmp_path / "bad", {"pipeline.nope": "1,2"})


def test_a_keyboard_interrupt_stops_a_sweep_and_a_rerun_resumes_it(bifurc, tmp_path):
    # Every row its own scan (a scan length), so that each takes a while.
    params = {"scan.length_mm": "30,32,34,36,38,40"}
    full = bifurc.sweep(DEFAULT, tmp_path / "whole", params, jobs=2)
    out = tmp_path / "cut"
    # Ctrl-C once the first row is in the journal.
    def interrupt_after_a_row():
        while not (out / "rows.journal").exists() or not (out / "rows.journal").read_text():
            time.sleep(0.01)
        _thread.interrupt_main()
    watcher = threading.Thread(target=interrupt_after_a_row, daemon=True)
    watcher.start()
    with pytest.raises(KeyboardInterrupt):
        bifurc.sweep(DEFAULT, out, params, jobs=1)
    watcher.join()
    assert not (out / "result.json").exists()
    journal = (out / "rows.journal").read_text().splitlines()
    assert 1 <= len(journal) < 6
    resumed = bifurc.sweep(DEFAULT, out, params, jobs=2)
    assert resumed["rows"] == full["rows"]
    assert (out / "results.csv").read_text() == (tmp_path / "whole" / "results.csv").read_text()
