// Suites: the file format's strictness, baselines, and the regression suite as CI
// runs it, including a deliberately wrong threshold that must make it fail.
#include "tools/studies/suite.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "pipeline/core/check.h"
#include "tests/tools/cli/cli_run.h"
#include "tests/test_size.h"

namespace bifurc {
namespace {

namespace fs = std::filesystem;

std::string SuiteErrorOf(const std::string& text) {
  try {
    ParseSuite(text, "s.yaml", "scenarios/suites", {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Suite, ParsesSeedsSetsAndLabels) {
  const Suite s = ParseSuite(
      "name: t\nruns:\n  - {scenario: ../default.yaml, seeds: 2..4, set: {segmentation.backend: classical}}\n"
      "  - {scenario: ../pig.yaml, seeds: [7, 9], label: p, set: [pipeline.delta_bd_mm=12]}\n"
      "tolerances: {success_rate: 0.1}\n",
      "s.yaml", "scenarios/suites", {"pipeline.delta_t_s=0.02"});
  ASSERT_EQ(s.runs.size(), 5u);
  EXPECT_EQ(s.runs[0].id, "default/seed2");
  EXPECT_EQ(s.runs[2].id, "default/seed4");
  EXPECT_EQ(s.runs[4].id, "p/seed9");
  EXPECT_EQ(s.runs[4].overrides,
            (std::vector<std::string>{"seed=9", "pipeline.delta_bd_mm=12", "pipeline.delta_t_s=0.02"}));
  for (const Tolerance& t : s.tolerances) {
    if (t.metric == "success_rate") {
      EXPECT_DOUBLE_EQ(t.tolerance, 0.1);
    }
  }
}

TEST(Suite, BadFilesAreOneLineNamingKeyAndValue) {
  EXPECT_EQ(SuiteErrorOf("name: t\nruns:\n  - {scenario: missing.yaml}\n"),
            "s.yaml:3:16: runs[0].scenario: file not found: scenarios/suites/missing.yaml (got missing.yaml)");
  EXPECT_EQ(SuiteErrorOf("name: t\nruns:\n  - {scenario: ../default.yaml, seeds: 5..2}\n"),
            "s.yaml:3:40: runs[0].seeds: must be a range A..B with A <= B (at most 100000 seeds) (got 5..2)");
  EXPECT_EQ(SuiteErrorOf("name: t\nruns:\n  - {scenario: ../default.yaml, seed: 3}\n"),
            "s.yaml:3:33: runs[0].seed: unknown key (a run has scenario, seeds, set, label) (got seed)");
  EXPECT_EQ(SuiteErrorOf("runs:\n  - {scenario: ../default.yaml}\n"),
            "s.yaml: name: missing or not a string (every suite names itself; baselines check it) (got null)");
  EXPECT_EQ(SuiteErrorOf("name: t\nruns:\n  - {scenario: ../default.yaml}\n  - {scenario: ../default.yaml}\n"),
            "s.yaml:4:5: runs[1]: run default/seed1 appears twice (give one of them a different label) (got "
            "{scenario: ../default.yaml})");
  EXPECT_EQ(SuiteErrorOf("name: t\nruns: []\n"), "s.yaml:2:7: runs: must be a non-empty list (got [])");
  EXPECT_EQ(SuiteErrorOf("name: t\nruns:\n  - {scenario: ../default.yaml}\ntolerances: {speed: 1}\n"),
            "s.yaml:4:14: tolerances.speed: unknown metric, must be one of target_error_mean_mm | "
            "target_error_median_mm | target_error_p90_mm | target_found_rate | success_rate | "
            "false_positives_per_scan | insertion_hit_rate | mean_iou | cannulation_success_rate | unknown_cause_share | "
            "run_target_error_mm | "
            "run_false_positives (got speed)");
  // A bad value inside a run's overrides fails before anything runs.
  EXPECT_NE(SuiteErrorOf("name: t\nruns:\n  - {scenario: ../default.yaml, set: {segmentation.target_iou: 1.5}}\n")
                .find("segmentation.target_iou: must be in (0, 1] (got 1.5)"),
            std::string::npos);
}

SuiteRunResult FakeRun(const std::string& label, bool success, double error_mm, int fps) {
  SuiteRunResult r;
  r.run.label = label;
  r.run.id = label + "/seed1";
  r.metrics = {{"target_covered", true},     {"target_found", true},
               {"target_bifurcation_error_mm", error_mm}, {"success", success},
               {"false_positives", fps},     {"insertion_hit", success},
               {"insertion_range_available", true},      {"mean_iou", 0.9}};
  return r;
}

TEST(Suite, AggregateAndBaselineComparison) {
  Suite s = ParseSuite(
      "name: t\nruns:\n  - {scenario: ../default.yaml, label: a}\n  - {scenario: ../default.yaml, label: b}\n"
      "  - {scenario: ../default.yaml, label: c}\n",
      "s.yaml", "scenarios/suites", {});
  std::vector<SuiteRunResult> base = {FakeRun("a", true, 1, 0), FakeRun("b", true, 3, 0), FakeRun("c", false, 8, 2)};
  const nlohmann::json agg = AggregateMetrics(base);
  EXPECT_DOUBLE_EQ(agg["target_error_mean_mm"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(agg["target_error_median_mm"].get<double>(), 3.0);
  EXPECT_NEAR(agg["target_error_p90_mm"].get<double>(), 3 + 0.8 * 5, 1e-12);  // linear interpolation
  EXPECT_NEAR(agg["success_rate"].get<double>(), 2.0 / 3, 1e-12);
  EXPECT_NEAR(agg["false_positives_per_scan"].get<double>(), 2.0 / 3, 1e-12);
  const nlohmann::json baseline = BaselineJson(s, base);
  EXPECT_TRUE(CompareWithBaseline(s, base, baseline, "b.json").empty());
  // One success lost and errors up by 1-2 mm: success, insertion and mean-error regressions.
  std::vector<SuiteRunResult> now = {FakeRun("a", false, 2, 0), FakeRun("b", true, 4, 0), FakeRun("c", false, 10, 2)};
  std::vector<std::string> names;
  for (const Regression& r : CompareWithBaseline(s, now, baseline, "b.json")) names.push_back(r.metric);
  EXPECT_EQ(names, (std::vector<std::string>{"target_error_mean_mm", "target_error_median_mm", "target_error_p90_mm",
                                             "success_rate", "insertion_hit_rate"}));
  EXPECT_EQ(RunRegressions(now[0], baseline["runs"]["a/seed1"], s).size(), 2u);  // success, insertion hit
  // Another suite's baseline, or other runs: bad input.
  nlohmann::json other = baseline;
  other["suite"] = "nightly";
  try {
    CompareWithBaseline(s, base, other, "b.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "b.json: suite: is the baseline of suite 'nightly', not 't' (s.yaml)");
  }
  nlohmann::json fewer = baseline;
  fewer["runs"].erase("c/seed1");
  EXPECT_THROW(CompareWithBaseline(s, base, fewer, "b.json"), InputError);
  // JUnit: one case per run plus the aggregate; the regressed run fails.
  const std::string xml = SuiteJUnit(s, now, &baseline);
  EXPECT_NE(xml.find("<testcase classname=\"t.a\" name=\"seed1\""), std::string::npos);
  EXPECT_NE(xml.find("failures=\"2\""), std::string::npos) << xml;
}

// The regression suite as CI runs it: against its committed baseline it passes; a deliberately
// wrong threshold makes it fail with exit 1, naming the regressed metrics.
class RegressionSuite : public ::testing::Test {
 protected:
  fs::path Dir(const std::string& name) {
    return fs::temp_directory_path() / ("bifurc_suite_" + std::to_string(::getpid()) + "_" + name);
  }
};

TEST_F(RegressionSuite, PassesAgainstItsBaseline) {
  // Under the sanitizers the suite code runs in the small-suite tests below; the 22 runs of the
  // full suite (108 s under ASan) add no memory-safety coverage the runner tests lack.
  if (testing_size::Reduced()) GTEST_SKIP() << "the full regression suite is run by the plain build only";
  const fs::path out = Dir("ok");
  const CliRun r = Cli("suite scenarios/suites/regression.yaml --baseline scenarios/suites/regression.baseline.json "
                       "--junit " + (out / "junit.xml").string() + " --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("no regression"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "junit.xml"));
  EXPECT_TRUE(fs::exists(out / "results.csv"));
  fs::remove_all(out);
}

TEST_F(RegressionSuite, AWrongThresholdFailsIt) {
  const fs::path out = Dir("bad");
  std::string suite = "scenarios/suites/regression.yaml";
  std::string baseline = "scenarios/suites/regression.baseline.json";
  if (testing_size::Reduced()) {
    // Under the sanitizers: the same check on a one-run suite, against a baseline
    // this suite writes first (the committed one is PassesAgainstItsBaseline's).
    fs::create_directories(out);
    suite = (out / "small.yaml").string();
    baseline = (out / "small.baseline.json").string();
    std::ofstream(suite) << "name: small\nruns:\n  - {scenario: " << fs::absolute("scenarios/default.yaml").string()
                         << ", seeds: 1}\ntolerances: {target_error_mean_mm: 0.5, success_rate: 0.0}\n";
    const CliRun w = Cli("suite " + suite + " --baseline " + baseline + " --update-baseline --out " +
                         (out / "ref").string());
    ASSERT_EQ(w.code, 0) << w.out << w.err;
  }
  const CliRun r = Cli("suite " + suite + " --set pipeline.delta_bd_mm=0.5 --baseline " + baseline + " --out " +
                       (out / "run").string());
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("REGRESSION "), std::string::npos) << r.out;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("regressed against " + baseline + ": "), std::string::npos) << r.err;
  fs::remove_all(out);
}

TEST_F(RegressionSuite, ARunThatRegressesFailsItWhileTheAggregateImproves) {
  // One verdict: the exit code is 1 exactly when the JUnit report has a failure.
  const fs::path out = Dir("onerun");
  fs::create_directories(out);
  const std::string suite = (out / "two.yaml").string(), baseline = (out / "two.baseline.json").string();
  // Under the sanitizers one seed (the aggregate still improves against the edited baseline).
  std::ofstream(suite) << "name: two\nruns:\n  - {scenario: " << fs::absolute("scenarios/default.yaml").string()
                       << ", seeds: " << (testing_size::Reduced() ? "1" : "1..2") << ", set: {scan.length_mm: 80}}\n";
  const CliRun w = Cli("suite " + suite + " --baseline " + baseline + " --update-baseline --out " + (out / "ref").string());
  ASSERT_EQ(w.code, 0) << w.out << w.err;
  // The baseline as if the aggregate had been much worse, but run seed1's error 5 mm smaller.
  nlohmann::json b = nlohmann::json::parse(std::ifstream(baseline));
  b["aggregate"]["success_rate"] = 0.0;
  b["aggregate"]["target_error_mean_mm"] = 99.0;
  b["aggregate"]["target_error_median_mm"] = 99.0;
  b["aggregate"]["target_error_p90_mm"] = 99.0;
  auto& run = b["runs"]["default/seed1"];
  ASSERT_TRUE(run["target_bifurcation_error_mm"].is_number());
  run["target_bifurcation_error_mm"] = std::max(0.0, run["target_bifurcation_error_mm"].get<double>() - 5.0);
  std::ofstream(baseline) << b.dump(2);
  const std::string junit = (out / "j.xml").string();
  const CliRun r = Cli("suite " + suite + " --baseline " + baseline + " --junit " + junit + " --out " + (out / "a").string());
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("REGRESSION run default/seed1: target_bifurcation_error_mm"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("REGRESSION aggregate"), std::string::npos) << r.out;
  std::string xml((std::istreambuf_iterator<char>(std::ifstream(junit).rdbuf())), {});
  EXPECT_NE(xml.find("failures=\"1\""), std::string::npos) << xml;
  // Per-run checks switched off: the aggregate alone judges; the JUnit run case is skipped.
  const CliRun n = Cli("suite " + suite + " --baseline " + baseline + " --no-run-checks --junit " + junit + " --out " +
                       (out / "b").string());
  EXPECT_EQ(n.code, 0) << n.out << n.err;
  std::string xml2((std::istreambuf_iterator<char>(std::ifstream(junit).rdbuf())), {});
  EXPECT_NE(xml2.find("failures=\"0\""), std::string::npos) << xml2;
  EXPECT_NE(xml2.find("<skipped message=\"per-run checks off"), std::string::npos) << xml2;
  // A per-run tolerance in the suite file lets the 5 mm pass.
  std::ofstream(suite, std::ios::app) << "tolerances: {run_target_error_mm: 6}\n";
  const CliRun t = Cli("suite " + suite + " --baseline " + baseline + " --out " + (out / "c").string());
  EXPECT_EQ(t.code, 0) << t.out << t.err;
  fs::remove_all(out);
}

TEST_F(RegressionSuite, ALargeDeltaSFailsTheRegressionSuite) {
  if (testing_size::Reduced()) GTEST_SKIP() << "the full regression suite is run by the plain build only";
  const fs::path out = Dir("deltas");
  const CliRun r = Cli("suite scenarios/suites/regression.yaml --baseline scenarios/suites/regression.baseline.json "
                       "--set pipeline.delta_s_px=30 --junit " + (out / "j.xml").string() + " --out " + (out / "r").string());
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  std::string xml((std::istreambuf_iterator<char>(std::ifstream(out / "j.xml").rdbuf())), {});
  EXPECT_EQ(xml.find("failures=\"0\""), std::string::npos) << xml;
  fs::remove_all(out);
}

TEST_F(RegressionSuite, ABaselineOfAnotherSuiteIsBadInput) {
  const fs::path out = Dir("other");
  fs::create_directories(out);
  std::ofstream(out / "b.json") << "{\"suite\": \"nightly\", \"aggregate\": {}, \"runs\": {}}";
  const CliRun r = Cli("suite scenarios/suites/regression.yaml --baseline " + (out / "b.json").string() +
                       " --out " + (out / "o").string());
  // Checked before anything runs: exit 2, one line, no result.json.
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(Lines(r.err), 1);
  EXPECT_NE(r.err.find("suite: is the baseline of suite 'nightly', not 'regression'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "o" / "result.json"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace bifurc
