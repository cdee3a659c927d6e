#include "pipeline/scoring/metrics.h"

#include <algorithm>
#include <cmath>

#include "pipeline/core/small_helpers.h"
#include <sstream>

namespace bifurc {

using json = nlohmann::json;

namespace {

using internal::NumberOrNull;

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(pos));
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

using Runs = std::vector<json>;

// What several aggregates share, computed from the runs' metrics.
struct Counts {
  std::vector<double> errors;  // target errors of the runs that found it
  int covered = 0, found = 0, success = 0, fps = 0, ranged = 0, hits = 0, empty = 0;
  double iou = 0;
  double n = 0;
};

Counts CountsOf(const Runs& runs) {
  Counts c;
  for (const json& m : runs) {
    if (m["target_covered"].get<bool>()) {
      ++c.covered;
      if (m["target_found"].get<bool>()) ++c.found;
    }
    if (!m["target_bifurcation_error_mm"].is_null())
      c.errors.push_back(m["target_bifurcation_error_mm"].get<double>());
    c.success += m["success"].get<bool>();
    c.fps += m["false_positives"].get<int>();
    // Insertion hits count where there was a target to insert above and a safe range; runs
    // whose range is empty are counted apart (never as misses).
    const bool range_empty = m.value("insertion_range_empty", !m.value("insertion_range_available", true));
    if (range_empty) ++c.empty;
    if (m["target_covered"].get<bool>() && !range_empty) {
      ++c.ranged;
      c.hits += m["insertion_hit"].get<bool>();
    }
    c.iou += m["mean_iou"].get<double>();
  }
  c.n = static_cast<double>(runs.size());
  return c;
}

json Rate(int a, int b) { return b > 0 ? json(double(a) / b) : json(nullptr); }

double Mean(const std::vector<double>& v) {
  double mean = 0;
  for (double e : v) mean += e;
  if (!v.empty()) mean /= v.size();
  return mean;
}

// An aggregate computed from the counts.
std::function<json(const Runs&)> FromCounts(std::function<json(const Counts&, const Runs&)> f) {
  return [f](const Runs& runs) { return f(CountsOf(runs), runs); };
}

}  // namespace

const std::vector<RunMetric>& RunMetricList() {
  static const std::vector<RunMetric> k = [] {
    std::vector<RunMetric> m;
    auto add = [&m](RunMetric x) { m.push_back(std::move(x)); return &m.back(); };
    add({"target_covered", MetricType::kBool, "", Better::kNeither, false,
         [](const Score& s, const SegmentationQuality*) { return json(s.target_covered); }, false, "", 0,
         "the sweep imaged the target (two consecutive true image planes on either side of its carina)"})
        ->Shown("target covered by the sweep");
    add({"target_found", MetricType::kBool, "", Better::kHigher, false,
         [](const Score& s, const SegmentationQuality*) { return json(s.target_found); }, true, "", 0,
         "a detection matched the target"})
        ->Shown("target found");
    add({"target_bifurcation_error_mm", MetricType::kNumber, "mm", Better::kLower, false,
         [](const Score& s, const SegmentationQuality*) { return NumberOrNull(s.target_error_mm); }, false,
         "run_target_error_mm", 2.0,
         "distance from the matched detection to the carina (or its expert label); null when not found"})
        ->Shown("target error to the carina (mm)", "error (mm)", 2);
    add({"junction_error_mm", MetricType::kNumber, "mm", Better::kLower, false,
         [](const Score& s, const SegmentationQuality*) { return NumberOrNull(s.junction_error_mm); }, false, "",
         0, "the same detection to the centreline junction"})
        ->Shown("target error to the centreline junction (mm)", "", 2);
    add({"true_positives", MetricType::kInt, "count", Better::kHigher, false,
         [](const Score& s, const SegmentationQuality*) { return json(s.true_positives); }, false, "", 0,
         "detections matched to a true bifurcation"})
        ->Shown("true positives");
    add({"false_positives", MetricType::kInt, "count", Better::kLower, false,
         [](const Score& s, const SegmentationQuality*) { return json(s.false_positives); }, false,
         "run_false_positives", 0.0, "detections matched to no true bifurcation"})
        ->Shown("false positives", "FP");
    add({"false_negatives", MetricType::kInt, "count", Better::kLower, false,
         [](const Score& s, const SegmentationQuality*) { return json(s.false_negatives); }, false, "", 0,
         "covered true bifurcations no detection matched"})
        ->Shown("false negatives");
    add({"success", MetricType::kBool, "", Better::kHigher, false,
         [](const Score& s, const SegmentationQuality*) { return json(s.success); }, true, "", 0,
         "the paper's: the target found (when covered) and no false positive"})
        ->Shown("success (target found, no false positive)", "success");
    add({"insertion_range_available", MetricType::kBool, "", Better::kNeither, false,
         [](const Score& s, const SegmentationQuality*) { return json(s.insertion_range_available); }, false, "",
         0, "the insertion range is not empty"})
        ->Shown("insertion range available");
    add({"insertion_range_empty", MetricType::kBool, "", Better::kNeither, false,
         [](const Score& s, const SegmentationQuality*) { return json(!s.insertion_range_available); }, false,
         "", 0,
         "the insertion range is empty: its own outcome, never a hit or a miss (aggregates: "
         "`runs_insertion_range_empty`; `insertion_hit_rate` is over the runs with a covered target and a "
         "non-empty range, `runs_insertion_scored`)"})
        ->Shown("insertion range empty");
    add({"insertion_hit", MetricType::kBool, "", Better::kHigher, false,
         [](const Score& s, const SegmentationQuality*) { return json(s.insertion && s.insertion->hit); }, true,
         "", 0, "the system's insertion point lies inside the range"})
        ->Shown("insertion point inside the range", "insertion");
    add({"insertion_distance_to_range_mm", MetricType::kNumber, "mm", Better::kLower, false,
         [](const Score& s, const SegmentationQuality*) {
           return s.insertion ? NumberOrNull(s.insertion->distance_to_range_mm) : json(nullptr);
         },
         false, "", 0, "0 inside the range; else the distance to its volume; null without an insertion point"})
        ->Shown("insertion point distance to the range (mm)", "", 2);
    add({"mean_iou", MetricType::kNumber, "", Better::kHigher, true,
         [](const Score&, const SegmentationQuality* q) { return json(q->mean_iou); }, false, "", 0,
         "segmentation against the exact vessel mask, mean over frames (a frame empty in both counts 1)"})
        ->Shown("segmentation mean IoU", "IoU", 3);
    add({"mean_dice", MetricType::kNumber, "", Better::kHigher, true,
         [](const Score&, const SegmentationQuality* q) { return json(q->mean_dice); }, false, "", 0,
         "the same as Dice"})
        ->Shown("segmentation mean Dice", "", 3);
    RunMetric* typing = add({"typing_accuracy", MetricType::kNumber, "", Better::kHigher, false,
                             [](const Score& s, const SegmentationQuality*) {
                               return s.typing_accuracy ? json(*s.typing_accuracy) : json(nullptr);
                             },
                             false, "", 0,
                             "tracks typed right (artery or vein) / tracks, untyped counted wrong; only when "
                             "`pipeline.vessel_typing` is on (docs/pipeline.md)"});
    typing->omit_when_null = true;
    typing->sweep_column = false;
    typing->Shown("vessel typing accuracy (tracks typed right)", "", 3);
    for (RunMetric& x : m) x.headline = x.name == "success";
    return m;
  }();
  return k;
}

const std::vector<AggregateMetric>& AggregateMetricList() {
  static const std::vector<AggregateMetric> k = [] {
    std::vector<AggregateMetric> m;
    auto add = [&m](AggregateMetric x) {
      m.push_back(std::move(x));
      return &m.back();
    };
    add({"runs", "count", Better::kNeither, [](const Runs& r) { return json(r.size()); }, std::nullopt, true,
         false, "runs aggregated"})
        ->Shown("runs");
    add({"runs_target_covered", "count", Better::kNeither,
         FromCounts([](const Counts& c, const Runs&) { return json(c.covered); }), std::nullopt, false, false,
         "runs whose sweep covered the target"})
        ->Shown("runs whose sweep covered the target");
    add({"runs_target_found", "count", Better::kNeither,
         FromCounts([](const Counts& c, const Runs&) { return json(c.found); }), std::nullopt, false, false,
         "runs that found their covered target"})
        ->Shown("runs that found their target");
    add({"target_error_mean_mm", "mm", Better::kLower,
         FromCounts([](const Counts& c, const Runs&) {
           return c.errors.empty() ? json(nullptr) : json(Mean(c.errors));
         }),
         0.5, true, true, "mean target error over the runs that found the target"})
        ->Shown("mean target error (mm)", "mean error (mm)", 2);
    add({"target_error_sd_mm", "mm", Better::kNeither,
         FromCounts([](const Counts& c, const Runs&) {
           if (c.errors.size() < 2) return json(nullptr);
           const double mean = Mean(c.errors);
           double var = 0;
           for (double e : c.errors) var += (e - mean) * (e - mean);
           return json(std::sqrt(var / (c.errors.size() - 1)));
         }),
         std::nullopt, true, false, "its sample standard deviation"})
        ->Shown("target error sd (mm)", "error sd (mm)", 2);
    add({"target_error_median_mm", "mm", Better::kLower,
         FromCounts([](const Counts& c, const Runs&) {
           return c.errors.empty() ? json(nullptr) : json(Percentile(c.errors, 0.5));
         }),
         0.5, true, true, "its median"})
        ->Shown("median target error (mm)", "median error (mm)", 2);
    add({"target_error_p90_mm", "mm", Better::kLower,
         FromCounts([](const Counts& c, const Runs&) {
           return c.errors.empty() ? json(nullptr) : json(Percentile(c.errors, 0.9));
         }),
         1.0, true, true, "its 90th percentile (linear interpolation)"})
        ->Shown("90th percentile of the target error (mm)", "p90 error (mm)", 2);
    add({"target_found_rate", "", Better::kHigher,
         FromCounts([](const Counts& c, const Runs&) { return Rate(c.found, c.covered); }), 0.0, true, true,
         "found / covered targets"})
        ->Shown("target-found rate", "target-found rate", 3);
    add({"success_rate", "", Better::kHigher,
         FromCounts([](const Counts& c, const Runs& r) { return r.empty() ? json(nullptr) : json(c.success / c.n); }),
         0.0, true, true, "runs with the paper's success / runs"})
        ->Shown("success rate", "success rate", 3);
    add({"false_positives_per_scan", "count", Better::kLower,
         FromCounts([](const Counts& c, const Runs& r) { return r.empty() ? json(nullptr) : json(c.fps / c.n); }),
         0.0, true, true, "false positives / runs"})
        ->Shown("false positives per scan", "false positives per scan", 3);
    add({"insertion_hit_rate", "", Better::kHigher,
         FromCounts([](const Counts& c, const Runs&) { return Rate(c.hits, c.ranged); }), 0.0, true, true,
         "insertion hits / runs with a covered target and a non-empty range"})
        ->Shown("insertion-hit rate", "insertion-hit rate", 3);
    add({"runs_insertion_scored", "count", Better::kNeither,
         FromCounts([](const Counts& c, const Runs&) { return json(c.ranged); }), std::nullopt, false, false,
         "runs with a covered target and a non-empty range"})
        ->Shown("runs with a covered target and a range");
    add({"runs_insertion_range_empty", "count", Better::kNeither,
         FromCounts([](const Counts& c, const Runs&) { return json(c.empty); }), std::nullopt, true, false,
         "runs whose insertion range is empty (neither hit nor miss)"})
        ->Shown("runs with an empty insertion range");
    add({"mean_iou", "", Better::kHigher,
         FromCounts([](const Counts& c, const Runs& r) { return r.empty() ? json(nullptr) : json(c.iou / c.n); }),
         0.01, true, true, "mean of the runs' mean IoU"})
        ->Shown("mean IoU", "mean IoU", 3);
    AggregateMetric typing{"typing_accuracy_mean", "", Better::kHigher,
                           [](const Runs& runs) {
                             double sum = 0;
                             int n = 0;
                             for (const json& m : runs)
                               if (m.contains("typing_accuracy")) sum += m["typing_accuracy"].get<double>(), ++n;
                             return n > 0 ? json(sum / n) : json(nullptr);
                           },
                           std::nullopt, false, false,
                           "mean typing accuracy over the runs that type vessels; only in suites that do"};
    typing.omit_when_null = true;
    add(typing)->Shown("mean vessel typing accuracy", "", 3);
    for (AggregateMetric& x : m) x.headline = x.name == "success_rate";
    return m;
  }();
  return k;
}

json RunMetricsJson(const Score& score, const SegmentationQuality* segmentation) {
  json m;
  for (const RunMetric& x : RunMetricList()) {
    if (x.needs_segmentation && !segmentation) continue;
    json v = x.compute(score, segmentation);
    if (!(x.omit_when_null && v.is_null())) m[x.name] = std::move(v);
  }
  return m;
}

json AggregateRunMetrics(const std::vector<json>& runs) {
  json a;
  for (const AggregateMetric& x : AggregateMetricList()) {
    json v = x.aggregate(runs);
    if (!(x.omit_when_null && v.is_null())) a[x.name] = std::move(v);
  }
  return a;
}

const RunMetric* FindRunMetric(const std::string& name) {
  for (const RunMetric& x : RunMetricList())
    if (x.name == name) return &x;
  return nullptr;
}

const AggregateMetric* FindAggregateMetric(const std::string& name) {
  for (const AggregateMetric& x : AggregateMetricList())
    if (x.name == name) return &x;
  return nullptr;
}

namespace {
const char* TypeName(MetricType t) {
  switch (t) {
    case MetricType::kBool: return "flag";
    case MetricType::kInt: return "count";
    case MetricType::kNumber: return "number";
  }
  return "";
}
const char* BetterName(Better b) {
  switch (b) {
    case Better::kHigher: return "higher";
    case Better::kLower: return "lower";
    case Better::kNeither: return "";
  }
  return "";
}
std::string Num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// "label" and, for a table column, "label (column: heading)".
template <typename T>
std::string Shown(const T& x) {
  return (x.label.empty() ? x.name : x.label) + (x.column.empty() ? "" : " (column: " + x.column + ")");
}

// Headline entries first, then the list's order.
template <typename T, typename F>
json ShownJson(const std::vector<T>& list, F describe) {
  json out = json::array();
  for (bool headline : {true, false})
    for (const T& x : list)
      if (x.headline == headline) {
        json e = {{"name", x.name},     {"label", x.label.empty() ? x.name : x.label},
                  {"column", x.column}, {"unit", x.unit},
                  {"better", BetterName(x.better)}, {"digits", x.digits < 0 ? json(nullptr) : json(x.digits)}};
        describe(x, &e);
        out.push_back(e);
      }
  return out;
}

}  // namespace

json MetricRegistryJson() {
  return {{"run", ShownJson(RunMetricList(), [](const RunMetric& x, json* e) { (*e)["type"] = TypeName(x.type); })},
          {"aggregate", ShownJson(AggregateMetricList(), [](const AggregateMetric&, json*) {})}};
}

std::string MetricsMarkdown() {
  std::ostringstream os;
  os << "# Metric reference\n\n"
     << "Generated from the metric registry (pipeline/scoring/metrics.h) by tools/scripts/update-docs.sh;\n"
     << "a test fails when this file is stale. What the scores mean: docs/scoring.md.\n\n"
     << "## Per run (result.json `metrics`, a sweep's results.csv columns in this order)\n\n"
     << "| metric | type | unit | better | suite check of the run | shown as (pages) | meaning |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const RunMetric& x : RunMetricList()) {
    std::string check;
    if (x.regression_when_lost) check = "losing it is a regression";
    if (!x.run_tolerance_key.empty())
      check = "may grow by `" + x.run_tolerance_key + "` (default " + Num(x.run_tolerance) + ")";
    os << "| `" << x.name << "` | " << TypeName(x.type) << " | " << x.unit << " | " << BetterName(x.better)
       << " | " << check << " | " << Shown(x) << " | " << x.doc << (x.needs_segmentation ? " (runs that segment B-mode only)" : "")
       << " |\n";
  }
  os << "\n## Aggregates (suites: aggregate; sweeps: aggregate.csv)\n\n"
     << "| metric | unit | better | default suite tolerance | aggregate.csv | `--objective` | shown as (pages) | meaning |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const AggregateMetric& x : AggregateMetricList())
    os << "| `" << x.name << "` | " << x.unit << " | " << BetterName(x.better) << " | "
       << (x.default_tolerance ? Num(*x.default_tolerance) : std::string()) << " | "
       << (x.sweep_column ? "yes" : "") << " | " << (x.objective ? "yes" : "") << " | " << Shown(x) << " | " << x.doc
       << " |\n";
  return os.str();
}

}  // namespace bifurc
