"""bifurc.suite and bifurc.sweep: the tables `bifurc suite` and `bifurc sweep` write."""

import csv
import json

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
    with pytest.raises(bifurc.InputError, match="pipeline.nope"):
        bifurc.sweep(DEFAULT, tmp_path / "bad", {"pipeline.nope": "1,2"})
