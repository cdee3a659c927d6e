#pragma once
/// @file
/// Suites: a list of scenarios x seeds with overrides, run through the runner, their
/// aggregate metrics, and a comparison against a baseline with per-metric tolerances, for CI
/// regression guarding. File format: docs/suites.md.

#include <atomic>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/runner/runner.h"

namespace bifurc {

/// One run of a suite.
struct SuiteRun {
  std::string id;             ///< "<label>/seed<N>", unique in the suite
  std::string label;
  std::string scenario_file;  ///< resolved against the suite file's folder
  uint64_t seed = 1;
  std::vector<std::string> overrides;  ///< the entry's `set`, then the command line's
};

/// How much an aggregate metric may get worse before it is a regression.
struct Tolerance {
  std::string metric;
  bool higher_is_worse = true;
  double tolerance = 0;
};

/// A parsed suite file.
struct Suite {
  std::string file;
  std::string name;
  std::string description;
  std::vector<SuiteRun> runs;
  std::vector<Tolerance> tolerances;  ///< every aggregate metric, defaults where the file is silent
};

/// Reads a suite file; `extra_overrides` (--set) apply to every run after the entry's own. A
/// missing scenario, a bad seed spec, an unknown key or a duplicate run is an InputError naming
/// file:line:col, the key and the value.
Suite LoadSuite(const std::string& path, const std::vector<std::string>& extra_overrides);

/// Parses suite text (tests); `name` is used in messages, scenario paths resolve against `dir`.
Suite ParseSuite(const std::string& text, const std::string& name, const std::string& dir,
                 const std::vector<std::string>& extra_overrides);

/// The metrics of one finished run that a suite keeps.
struct SuiteRunResult {
  SuiteRun run;
  nlohmann::json metrics;  ///< RunMetricsJson (pipeline/scoring/metrics.h)
  double seconds = 0;
  std::string summary_line;
};

/// How a suite runs (nothing here changes its results).
struct SuiteRunOptions {
  int jobs = 0;                               ///< frame-rendering threads per run (0: all cores)
  const std::atomic<bool>* cancel = nullptr;  ///< RunOptions::cancel of every run; may be null
  /// Called before run `index` (0-based) starts; may be empty.
  std::function<void(size_t index, const SuiteRun& run)> on_run_start;
  /// Run `index`'s long stages as they advance (RunOptions::on_progress); may be empty.
  std::function<void(size_t index, const std::string& stage, size_t done, size_t total)> on_progress;
  /// Called after run `index`, in order, with all it computed (to write its files) and what the
  /// suite keeps of it (its summary_line may be set here); may be empty.
  std::function<void(size_t index, const RunResult& result, SuiteRunResult* kept)> on_run_done;
};

/// Runs every run of a suite in order and returns what a suite keeps of each. Every run's
/// scenario and stage keys are made first, so that a bad run fails before anything is
/// simulated; stages are shared between runs (one anatomy's runs simulate it once) and each
/// leaves memory after the last run that needs it, so memory stays flat in the number of runs.
/// An InputError of a run is re-thrown naming the run and its scenario file. `bifurc suite`
/// and the Python module's `suite` are this call.
std::vector<SuiteRunResult> RunSuite(const Suite& suite, const SuiteRunOptions& options);

/// What a suite keeps of a finished run: its RunMetricsJson (with mean IoU and Dice), and the
/// run's seconds (summary_line empty).
SuiteRunResult SuiteRunResultOf(const SuiteRun& run, const RunResult& result);

/// Aggregate metrics (mean, median and 90th-percentile target error over the runs that found
/// their target, target-found rate over the runs that covered it, success rate, false
/// positives per scan, insertion-hit rate over runs that covered the target and have a safe
/// range, mean IoU).
nlohmann::json AggregateMetrics(const std::vector<SuiteRunResult>& runs);

/// A regressed metric.
struct Regression {
  std::string metric;  ///< aggregate metric, or "<run id>: <metric>"
  double baseline = 0, now = 0, tolerance = 0;
  std::string Describe() const;
};

/// The baseline file's content for `runs`.
nlohmann::json BaselineJson(const Suite& suite, const std::vector<SuiteRunResult>& runs);

/// Checks that `baseline` is a baseline of `suite` with the same runs; throws InputError (bad
/// input, exit 2) naming the file and what differs.
void CheckBaseline(const Suite& suite, const nlohmann::json& baseline, const std::string& baseline_file);

/// Compares with a baseline (CheckBaseline first). Throws InputError (bad input, exit 2) when the baseline is not a
/// baseline of this suite or lists other runs; returns the regressions (empty: none).
std::vector<Regression> CompareWithBaseline(const Suite& suite, const std::vector<SuiteRunResult>& runs,
                                            const nlohmann::json& baseline, const std::string& baseline_file);

/// Per-run regressions against the baseline (each run is a JUnit test case): success lost,
/// target lost, insertion hit lost, more false positives than the tolerance
/// `run_false_positives` allows, target error grown beyond `run_target_error_mm`.
std::vector<Regression> RunRegressions(const SuiteRunResult& run, const nlohmann::json& baseline_run,
                                       const Suite& suite);

/// JUnit XML, one test case per run (failures: the run's regressions against the baseline) and
/// one for the aggregate. With `run_checks` false a run's regressions are reported as skipped,
/// not failed, so that the report's verdict is the aggregate's, as the exit code is then.
std::string SuiteJUnit(const Suite& suite, const std::vector<SuiteRunResult>& runs,
                       const nlohmann::json* baseline, bool run_checks = true);

}  // namespace bifurc
