#pragma once
/// @file
/// The metrics, declared once. Every per-run metric of result.json `metrics` and every
/// aggregate of a suite or sweep is one entry here: its name, type, unit, which direction is
/// better, its documentation line, how it is computed (from a run's Score and segmentation
/// quality, or from the metrics of many runs) and how a suite holds it against a baseline.
/// Scoring (RunMetricsJson), suites (AggregateRunMetrics, default tolerances, baseline checks,
/// per-run regressions), sweeps (results.csv and aggregate.csv columns, objectives), the reports
/// and docs/metrics.md all read these lists; adding a metric is one entry (plus, when it needs a
/// new quantity, that quantity in Score or SegmentationQuality).

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/scoring/scoring.h"
#include "pipeline/segmentation/segmentation.h"

namespace bifurc {

enum class MetricType { kBool, kInt, kNumber };
enum class Better { kHigher, kLower, kNeither };

/// A metric of one run. `compute` gets the run's Score and, for runs that segmented B-mode
/// frames against exact labels, its segmentation quality (null for a recorded sweep's masks:
/// metrics with `needs_segmentation` are then left out).
struct RunMetric {
  std::string name;
  MetricType type = MetricType::kNumber;
  std::string unit;  ///< "mm", "count", "" (a flag or a ratio)
  Better better = Better::kNeither;
  bool needs_segmentation = false;
  std::function<nlohmann::json(const Score&, const SegmentationQuality*)> compute;
  /// Suites: a flag that was true in the baseline and is false now is a regression of the run.
  bool regression_when_lost = false;
  /// Suites: a number that grew beyond the baseline by more than the tolerance `run_tolerance_key`
  /// (default `run_tolerance`, settable in the suite file) is a regression of the run.
  std::string run_tolerance_key;
  double run_tolerance = 0;
  std::string doc;
  /// Left out of the metrics (not written as null) when it has no value: a metric only some
  /// runs have, whose absence keeps the other runs' outputs as they were.
  bool omit_when_null = false;
  /// A column of a sweep's results.csv.
  bool sweep_column = true;
  // How the report pages show it (tools/report/assets/*.js read these through the page data).
  std::string label{};   ///< what a reader is told it is ("target found"); empty: its name
  std::string column{};  ///< its heading in the pages' run tables (suite runs, sweep rows); empty: no column
  int digits = -1;     ///< decimals shown (-1: as stored)
  bool headline = false;  ///< listed first on a run's page (the verdict's metrics)
  RunMetric* Shown(std::string label_text, std::string column_heading = "", int decimals = -1) {
    label = std::move(label_text);
    column = std::move(column_heading);
    digits = decimals;
    return this;
  }
};

/// An aggregate over the runs of a suite or a sweep configuration.
struct AggregateMetric {
  std::string name;
  std::string unit;
  Better better = Better::kNeither;
  /// From the runs' metrics (RunMetricsJson objects, in the suite's order); null when undefined.
  std::function<nlohmann::json(const std::vector<nlohmann::json>& runs)> aggregate;
  /// Suites: how much worse than the baseline it may get (absent: not compared).
  std::optional<double> default_tolerance;
  /// Sweeps: a column of aggregate.csv; `objective`: one `bifurc sweep --objective` can rank by.
  bool sweep_column = false;
  bool objective = false;
  std::string doc;
  bool omit_when_null = false;  ///< as RunMetric::omit_when_null
  // How the report pages show it (as RunMetric's).
  std::string label{};    ///< what a reader is told it is; empty: its name
  std::string column{};   ///< its heading in a sweep's configuration tables; empty: no column
  int digits = -1;        ///< decimals shown (-1: as stored)
  bool headline = false;  ///< listed first (a sweep's verdict and tables lead with it)
  AggregateMetric* Shown(std::string label_text, std::string column_heading = "", int decimals = -1) {
    label = std::move(label_text);
    column = std::move(column_heading);
    digits = decimals;
    return this;
  }
};

/// The per-run metrics in their column order (results.csv).
const std::vector<RunMetric>& RunMetricList();
/// The aggregates in their order.
const std::vector<AggregateMetric>& AggregateMetricList();

/// result.json `metrics` of a run: every RunMetric (those needing segmentation only when
/// `segmentation` is given).
nlohmann::json RunMetricsJson(const Score& score, const SegmentationQuality* segmentation);

/// Every AggregateMetric of these runs' metrics.
nlohmann::json AggregateRunMetrics(const std::vector<nlohmann::json>& runs);

/// The entries by name (null when there is none).
const RunMetric* FindRunMetric(const std::string& name);
const AggregateMetric* FindAggregateMetric(const std::string& name);

/// How the pages show the metrics: {"run": [...], "aggregate": [...]}, each entry's name, label,
/// column heading, unit, type, better direction and decimals, headline entries first, then the
/// lists' order. The report pages take every label, heading and order from it.
nlohmann::json MetricRegistryJson();

/// docs/metrics.md: both tables, from the entries.
std::string MetricsMarkdown();

}  // namespace bifurc
