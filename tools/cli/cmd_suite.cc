/// @file
/// `bifurc suite SUITE.yaml --out DIR [--set KEY=VALUE]... [--baseline FILE]
/// [--update-baseline] [--junit FILE]`: runs a suite (tools/studies/suite.h), prints a table and the
/// aggregate, and guards it against a baseline: exit 1 on a regression, naming each metric.
/// Every run gets its page, the suite its report.html (tools/report/report.h) with suite.json.

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/strict_json.h"
#include "tools/cli/cli_common.h"
#include "tools/cli/commands.h"
#include "tools/runner/progress.h"
#include "tools/report/report.h"
#include "tools/report/suite_data.h"
#include "tools/report/viewer_data.h"
#include "tools/report/run_report.h"
#include "tools/studies/suite.h"

namespace bifurc::cli {

namespace {
namespace fs = std::filesystem;
using json = nlohmann::json;

struct SuiteOptions {
  std::string suite;
  std::string out;
  std::vector<std::string> overrides;
  std::string baseline;
  bool update_baseline = false;
  std::string junit;
  bool figures = false;
  int jobs = 0;
  bool quiet = false;
  bool run_checks = true;  ///< a run's regression fails the suite (off: only the aggregate's do)
};

std::string Num(const json& v, int digits = 2) {
  if (v.is_null()) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v.get<double>();
  return os.str();
}

// results.csv: one row per run, every metric.
std::string ResultsCsv(const std::vector<SuiteRunResult>& runs) {
  std::ostringstream os;
  std::vector<std::string> keys;
  for (auto it = runs.front().metrics.begin(); it != runs.front().metrics.end(); ++it) keys.push_back(it.key());
  os << "run,label,seed,scenario,seconds";
  for (const auto& k : keys) os << "," << k;
  os << "\n";
  for (const SuiteRunResult& r : runs) {
    os << r.run.id << "," << r.run.label << "," << r.run.seed << "," << r.run.scenario_file << "," << r.seconds;
    for (const auto& k : keys) {
      const json& v = r.metrics[k];
      os << "," << (v.is_null() ? "" : v.is_boolean() ? (v.get<bool>() ? "1" : "0") : v.dump());
    }
    os << "\n";
  }
  return os.str();
}


// A run's line of the table: error, false positives, insertion, IoU, success, time.
std::string SummaryLine(const SuiteRunResult& x) {
  const json& m = x.metrics;
  std::ostringstream line;
  line << std::left << std::setw(34) << ("  " + x.run.id) << std::right << std::setw(9)
       << Num(m["target_bifurcation_error_mm"], 1) << std::setw(5) << m["false_positives"].get<int>() << std::setw(8)
       << (!m["target_covered"].get<bool>()      ? "-"
           : m["insertion_range_empty"].get<bool>() ? "empty"
           : m["insertion_hit"].get<bool>()         ? "hit"
                                                    : "miss")
       << std::setw(7) << Num(m["mean_iou"], 3) << std::setw(9) << (m["success"].get<bool>() ? "yes" : "NO")
       << std::setw(8) << Num(json(x.seconds), 1);
  return line.str();
}

// summary.txt's head: the suite and its aggregate.
std::string AggregateSummary(const Suite& suite, const std::string& file, size_t runs, const json& agg) {
  std::ostringstream summary;
  summary << "suite " << suite.name << " (" << file << "): " << runs << " runs\n"
          << "  target error (mm): mean " << Num(agg["target_error_mean_mm"]) << " +- "
          << Num(agg["target_error_sd_mm"]) << ", median " << Num(agg["target_error_median_mm"]) << ", p90 "
          << Num(agg["target_error_p90_mm"]) << " (" << agg["runs_target_found"].get<int>() << " of "
          << agg["runs_target_covered"].get<int>() << " covered targets found)\n"
          << "  success rate " << Num(agg["success_rate"], 3) << ", false positives per scan "
          << Num(agg["false_positives_per_scan"], 3) << ", insertion-hit rate " << Num(agg["insertion_hit_rate"], 3) << " ("
          << agg["runs_insertion_range_empty"].get<int>() << " runs with an empty insertion range, counted apart)"
          << ", mean IoU " << Num(agg["mean_iou"], 3) << "\n";
  return summary.str();
}

// The suite against its baseline: the aggregate's regressions and the runs' ("RUN METRIC",
// counted only with per-run checks on), with their lines for summary.txt.
struct BaselineVerdict {
  std::vector<Regression> regressions;
  std::vector<std::string> run_regressions;
  std::string lines;
};

BaselineVerdict CompareSuite(const Suite& suite, const std::vector<SuiteRunResult>& results, const json& baseline,
                             const SuiteOptions& o) {
  BaselineVerdict v;
  if (baseline.is_null()) return v;
  std::ostringstream summary;
  v.regressions = CompareWithBaseline(suite, results, baseline, o.baseline);
  for (const Regression& reg : v.regressions) summary << "  REGRESSION aggregate " << reg.Describe() << "\n";
  for (const SuiteRunResult& r : results)
    for (const Regression& reg : RunRegressions(r, baseline["runs"][r.run.id], suite)) {
      summary << "  " << (o.run_checks ? "REGRESSION" : "(not checked: --no-run-checks)") << " run " << r.run.id << ": "
              << reg.Describe() << "\n";
      if (o.run_checks) v.run_regressions.push_back(r.run.id + " " + reg.metric);
    }
  if (v.regressions.empty() && v.run_regressions.empty()) summary << "  baseline " << o.baseline << ": no regression\n";
  v.lines = summary.str();
  return v;
}

void Execute(const SuiteOptions& o) {
  // Before anything is read: a failed run never leaves an older result.json.
  PrepareOutputDir(o.out);
  if (o.update_baseline && o.baseline.empty()) throw InputError("--update-baseline: needs --baseline FILE to write");
  const Suite suite = LoadSuite(o.suite, o.overrides);
  json baseline;
  if (!o.baseline.empty() && !o.update_baseline) {
    baseline = ReadJsonFileStrict(o.baseline, "a suite baseline: suite, aggregate, runs");
    CheckBaseline(suite, baseline, o.baseline);  // before the work, not after
  }
  bifurc::report::WriteSharedPlotting(o.out);  // one copy for the run pages
  if (!o.quiet)
    std::cout << "bifurc suite " << suite.name << ": " << suite.runs.size() << " runs\n"
              << std::left << std::setw(34) << "  run" << std::right << std::setw(9) << "err mm" << std::setw(5)
              << "FP" << std::setw(8) << "insert" << std::setw(7) << "IoU" << std::setw(9) << "success"
              << std::setw(8) << "time s" << "\n";
  SuiteRunOptions so;
  so.jobs = o.jobs;
  // Each run's long stages on a terminal: "bifurc suite: run 3/12 frames 40/72, ..."
  std::shared_ptr<StageProgress> progress;
  so.on_run_start = [&](size_t i, const SuiteRun&) {
    progress = std::make_shared<StageProgress>(
        "bifurc suite: run " + std::to_string(i + 1) + "/" + std::to_string(suite.runs.size()),
        Progress::Wanted(o.quiet));
  };
  so.on_progress = [&](size_t, const std::string& stage, size_t done, size_t n) { progress->Report(stage, done, n); };
  // Each run's files and page as it ends, and its line of the table.
  so.on_run_done = [&](size_t i, const RunResult& r, SuiteRunResult* x) {
    progress->Finish();
    const SuiteRun& run = suite.runs[i];
    ReportOptions report;
    report.figures = o.figures;
    const std::string run_dir = (fs::path(o.out) / bifurc::report::SuiteRunDir(run)).string();
    bifurc::report::WriteRunViewerData(run_dir, r);
    WriteRunReport(run_dir, r, run.scenario_file, report);
    bifurc::report::WriteReportPage(run_dir, bifurc::report::NestedRunPageOptions(o.out, run_dir));
    x->summary_line = SummaryLine(*x);
    if (!o.quiet) std::cout << x->summary_line << std::endl;
  };
  std::vector<SuiteRunResult> results;
  try {
    results = RunSuite(suite, so);
  } catch (...) {
    if (progress) progress->Finish();
    throw;
  }
  const json agg = AggregateMetrics(results);
  const fs::path out(o.out);
  WriteFileAtomic((out / "results.csv").string(), ResultsCsv(results));
  WriteFileAtomic((out / "aggregate.json").string(), agg.dump(2) + "\n");
  std::ostringstream summary;
  summary << AggregateSummary(suite, o.suite, results.size(), agg);
  const BaselineVerdict verdict = CompareSuite(suite, results, baseline, o);
  const std::vector<Regression>& regressions = verdict.regressions;
  const std::vector<std::string>& run_regressions = verdict.run_regressions;
  summary << verdict.lines;
  if (o.update_baseline) {
    WriteFileAtomic(o.baseline, BaselineJson(suite, results).dump(2) + "\n");
    summary << "  baseline written: " << o.baseline << "\n";
  }
  if (!o.junit.empty())
    WriteFileAtomic(o.junit, SuiteJUnit(suite, results, baseline.is_null() ? nullptr : &baseline, o.run_checks));
  WriteFileAtomic((out / "summary.txt").string(), summary.str());
  json description = bifurc::report::SuiteDescriptionJson(suite, results, baseline.is_null() ? nullptr : &baseline,
                                                          o.baseline, regressions);
  if (o.update_baseline) description["baseline_written"] = o.baseline;
  WriteFileAtomic((out / "suite.json").string(), description.dump(2) + "\n");
  json result{{"command", "suite"}, {"suite", suite.name}, {"aggregate", agg},
              {"regressions", json::array()}, {"runs", results.size()}};
  for (const Regression& reg : regressions) result["regressions"].push_back(reg.Describe());
  result["run_regressions"] = run_regressions;
  result["run_checks"] = o.run_checks;
  WriteFileAtomic((out / "result.json").string(), result.dump(2) + "\n");  // last of the results
  std::string page;  // drawn from the files
  AfterResult(o.out, [&] { page = bifurc::report::WriteReportPage(o.out, {false, ""}); });
  if (!o.quiet)
    std::cout << summary.str() << "  report: " << (out / "result.json").string() << " (results.csv, aggregate.json, runs/)\n"
              << "  page: " << page << " (open it in a browser; each run links to its own)\n";
  // One verdict: the exit code fails exactly when the JUnit report has a failed case.
  if (!regressions.empty() || !run_regressions.empty()) {
    std::string names;
    for (const Regression& reg : regressions) names += (names.empty() ? "" : ", ") + reg.metric;
    for (const std::string& r : run_regressions) names += (names.empty() ? "" : ", ") + r;
    throw std::runtime_error("suite " + suite.name + " regressed against " + o.baseline + ": " + names);
  }
}
}  // namespace

void AddSuiteCommand(CLI::App* app) {
  auto o = std::make_shared<SuiteOptions>();
  CLI::App* cmd = app->add_subcommand(
      "suite",
      "Run a suite of scenarios x seeds (docs/suites.md), print a table and the aggregate\n"
      "(mean/median/p90 target error, success rate, false positives per scan, insertion-hit\n"
      "rate, mean IoU), and compare with a baseline: exit 1 names each regressed aggregate metric\n"
      "and each run that regressed (one verdict: exit 1 exactly when the JUnit report fails).");
  AddInputArgument(cmd, "suite", &o->suite, "suite YAML file");
  AddOutOption(cmd, &o->out, "output folder (runs/LABEL/seedN/, results.csv, aggregate.json)");
  AddSetOption(cmd, &o->overrides, "override a key in every run: --set pipeline.delta_s_px=8");
  cmd->add_option("--baseline", o->baseline, "baseline JSON to compare with (or to write with --update-baseline)");
  cmd->add_flag("--update-baseline", o->update_baseline, "write this run's metrics as the baseline");
  cmd->add_option("--junit", o->junit, "write JUnit XML (one test case per run, plus the aggregate)");
  cmd->add_flag("--figures", o->figures, "write each run's figures (off: faster)");
  cmd->add_flag("--no-run-checks", [o](int64_t) { o->run_checks = false; },
                "judge only the aggregate against the baseline: a run's own regressions are reported, "
                "not failed (JUnit: skipped)");
  AddJobsOption(cmd, &o->jobs, "frame-rendering threads per run (default: all cores)");
  AddQuietFlag(cmd, &o->quiet);
  cmd->callback([o]() { Execute(*o); });
}

}  // namespace bifurc::cli
