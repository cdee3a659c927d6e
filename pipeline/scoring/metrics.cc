#include "pipeline/scoring/metrics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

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

// An end of the 95 % Wilson score interval (side -1 low, +1 high) of `flag`'s rate over the runs
// that sent a needle; null without one.
json WilsonBound(const std::vector<json>& runs, const std::string& flag, int side) {
  int n = 0, k = 0;
  for (const json& m : runs)
    if (m.value("needle_sent", false)) {
      ++n;
      k += m[flag].is_boolean() && m[flag].get<bool>();
    }
  if (n == 0) return json(nullptr);
  const double z = 1.959963984540054, p = double(k) / n;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z / (1 + z * z / n) * std::sqrt(p * (1 - p) / n + z * z / (4.0 * n * n));
  return json(std::clamp(centre + side * half, 0.0, 1.0));
}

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
    // The needle (docs/needle.md), for runs that send one (needle.enabled); the outcome flags are
    // null when the needle was not sent (no bifurcation, no insertion point, no artery found).
    auto needle_flag = [&](const char* name, Better better, bool lost, const char* label, const char* column,
                           bool NeedleOutcome::*field, const char* doc) {
      RunMetric* x = add({name, MetricType::kBool, "", better, false,
                          [field](const Score& s, const SegmentationQuality*) {
                            return s.needle->sent ? json(*s.needle.*field) : json(nullptr);
                          },
                          lost, "", 0, doc});
      x->applies = [](const Score& s) { return s.needle.has_value(); };
      x->Shown(label, column);
      return x;
    };
    RunMetric* sent = add({"needle_sent", MetricType::kBool, "", Better::kNeither, false,
                           [](const Score& s, const SegmentationQuality*) { return json(s.needle->sent); }, false, "",
                           0,
                           "the robot sent a needle (false: no bifurcation, no insertion point, or no artery in the "
                           "site image; counted apart in aggregates)"});
    sent->applies = [](const Score& s) { return s.needle.has_value(); };
    sent->Shown("needle sent");
    needle_flag("cannulation_success", Better::kHigher, true, "cannulation success (first pass)", "needle",
                &NeedleOutcome::cannulation_success,
                "first pass: the needle entered the CFA between its carina and its cranial limit (ligament; pig and "
                "phantom: the experts' range), no vein or other vessel crossed, the tip in the lumen");
    needle_flag("low_stick", Better::kLower, false, "low stick (below the bifurcation)", "", &NeedleOutcome::low_stick,
                "the arterial puncture lies caudal of the carina (into the SFA or PFA)");
    needle_flag("high_stick", Better::kLower, false, "high stick (above the cranial limit)", "",
                &NeedleOutcome::high_stick, "the arterial puncture lies cranial of the safe segment's limit");
    needle_flag("vein_crossed", Better::kLower, false, "vein crossed", "", &NeedleOutcome::vein_crossed,
                "the needle punctured or grazed a vein before its tip stopped");
    needle_flag("back_wall_crossed", Better::kLower, false, "back wall crossed", "", &NeedleOutcome::back_wall_crossed,
                "the tip passed through the punctured artery's back wall (or transfixed a pressed-flat lumen)");
    needle_flag("needle_miss", Better::kLower, false, "needle missed the artery", "", &NeedleOutcome::needle_miss,
                "no artery punctured (passed beside it, stopped short, or on its tented wall)");
    RunMetric* dist = add({"puncture_to_carina_mm", MetricType::kNumber, "mm", Better::kNeither, false,
                           [](const Score& s, const SegmentationQuality*) {
                             return s.needle->sent && s.needle->artery_punctured
                                        ? NumberOrNull(s.needle->puncture_to_carina_m * 1e3)
                                        : json(nullptr);
                           },
                           false, "", 0,
                           "signed distance along the parent artery from the carina to the arterial puncture (mm; "
                           "negative: into a branch)"});
    dist->applies = [](const Score& s) { return s.needle.has_value(); };
    dist->Shown("puncture to the carina along the artery (mm)", "", 1);
    RunMetric* head = add({"puncture_over_femoral_head", MetricType::kBool, "", Better::kHigher, false,
                           [](const Score& s, const SegmentationQuality*) {
                             return s.needle->over_femoral_head ? json(*s.needle->over_femoral_head) : json(nullptr);
                           },
                           false, "", 0,
                           "the arterial puncture lies over the femoral head (compressible); null without a head or a "
                           "puncture"});
    head->applies = [](const Score& s) { return s.needle.has_value(); };
    head->Shown("puncture over the femoral head");
    // Why the run failed (pipeline/diagnosis, docs/diagnosis.md): null without exact labels.
    add({"failure_cause", MetricType::kCategory, "", Better::kNeither, false,
         [](const Score& s, const SegmentationQuality*) {
           if (!s.causes) return json(nullptr);
           const std::string f = s.causes->Failure(s.success);
           return f.empty() ? json(nullptr) : json(f);
         },
         false, "", 0,
         "why the run failed: `target:STAGE` when the target was lost (see `target_lost_at`), else `fp:CAUSE` of "
         "its most frequent false-positive cause; null on success or without exact labels"})
        ->Shown("why it failed", "cause");
    add({"target_lost_at", MetricType::kCategory, "", Better::kNeither, false,
         [](const Score& s, const SegmentationQuality*) {
           return s.causes && !s.causes->target.empty() ? json(s.causes->target) : json(nullptr);
         },
         false, "", 0,
         "the first stage at which a covered, missed target is no longer represented: segmentation | erosion | "
         "tracking | denoising | typing | merging | pairing | grouping | matching | method (an outside method) | "
         "unknown; null when found or not covered"})
        ->Shown("stage that lost the target");
    const std::map<std::string, std::string> fp_docs = {
        {"artery_vein", "an artery paired with a vein"},
        {"split", "two pieces of one vessel"},
        {"spurious", "a region of no vessel"},
        {"lookalike", "a look-alike (lymph node, nerve) taken for a vessel"},
        {"parallel", "two vessels of one kind side by side"},
        {"duplicate", "a true bifurcation's vessels paired again away from it"},
        {"unknown", "undecided"}};
    for (const std::string& cause : FalsePositiveCauses()) {
      add({"fp_" + cause, MetricType::kInt, "count", Better::kLower, false,
           [cause](const Score& s, const SegmentationQuality*) {
             if (!s.causes) return json(nullptr);
             const auto it = s.causes->false_positives.find(cause);
             return json(it == s.causes->false_positives.end() ? 0 : it->second);
           },
           false, "", 0, "false positives whose cause is " + fp_docs.at(cause)})
          ->Shown("false positives: " + fp_docs.at(cause));
    }
    const std::vector<std::tuple<std::string, double ErrorParts::*, std::string>> parts = {
        {"pair_time", &ErrorParts::pair_time_mm, "the pair's frames away from the carina (the branch appearing late or early)"},
        {"segmentation", &ErrorParts::segmentation_mm, "the segmented lumens' centroids off the true ones"},
        {"erosion", &ErrorParts::erosion_mm, "the eroded pieces' MEC centres off the segmented centroids"},
        {"track_fit", &ErrorParts::track_fit_mm, "interpolated gap points off the true centres"},
        {"pose", &ErrorParts::pose_mm, "the reported poses and calibration off the true image planes"},
        {"label", &ErrorParts::label_mm, "the expert label off the carina"}};
    for (const auto& [name, field, doc] : parts) {
      add({"error_" + name + "_mm", MetricType::kNumber, "mm", Better::kNeither, false,
           [field = field](const Score& s, const SegmentationQuality*) {
             return s.causes && s.causes->error ? NumberOrNull((*s.causes->error).*field) : json(nullptr);
           },
           false, "", 0,
           "the part of the target error from " + doc + " (its projection on the error; the parts sum to "
           "`target_bifurcation_error_mm`); null when not found"})
          ->Shown("target error from " + name + " (mm)", "", 2);
    }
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
    // The needle: rates over the runs that sent one; those that did not are counted apart.
    auto needle_rate = [&](const char* name, const char* flag, Better better, std::optional<double> tolerance,
                           const char* label, const char* column, const char* doc) {
      AggregateMetric x{name, "", better,
                        [flag = std::string(flag)](const Runs& runs) {
                          int sent = 0, yes = 0;
                          for (const json& m : runs)
                            if (m.value("needle_sent", false)) {
                              ++sent;
                              yes += m[flag].is_boolean() && m[flag].get<bool>();
                            }
                          return Rate(yes, sent);
                        },
                        tolerance, true, false, doc};
      x.omit_when_null = true;
      return add(x)->Shown(label, column, 3);
    };
    auto needle_count = [&](const char* name, bool sent, const char* label, const char* doc) {
      AggregateMetric x{name, "count", Better::kNeither,
                        [sent](const Runs& runs) {
                          int n = 0, any = 0;
                          for (const json& m : runs)
                            if (m.contains("needle_sent")) {
                              ++any;
                              n += m["needle_sent"].get<bool>() == sent;
                            }
                          return any ? json(n) : json(nullptr);
                        },
                        std::nullopt, true, false, doc};
      x.omit_when_null = true;
      add(x)->Shown(label);
    };
    needle_count("needle_runs_sent", true, "runs that sent a needle", "runs whose robot sent the needle");
    needle_count("needle_runs_not_sent", false, "runs that sent no needle",
                 "runs without a needle (no bifurcation, no insertion point, no artery found): counted apart");
    needle_rate("cannulation_success_rate", "cannulation_success", Better::kHigher, 0.0, "cannulation success rate",
                "cannulation", "first-pass CFA cannulations / needles sent (docs/needle.md)")
        ->objective = true;  // bifurc sweep --objective cannulation_success_rate
    AggregateMetric low{"cannulation_success_ci95_low", "", Better::kNeither,
                        [](const Runs& runs) { return WilsonBound(runs, "cannulation_success", -1); }, std::nullopt,
                        true, false, "its 95 % Wilson interval, lower end"};
    low.omit_when_null = true;
    add(low)->Shown("cannulation success, 95 % interval low", "", 3);
    AggregateMetric high{"cannulation_success_ci95_high", "", Better::kNeither,
                         [](const Runs& runs) { return WilsonBound(runs, "cannulation_success", 1); }, std::nullopt,
                         true, false, "its 95 % Wilson interval, upper end"};
    high.omit_when_null = true;
    add(high)->Shown("cannulation success, 95 % interval high", "", 3);
    needle_rate("low_stick_rate", "low_stick", Better::kLower, std::nullopt, "low-stick rate", "",
                "punctures below the carina / needles sent");
    needle_rate("high_stick_rate", "high_stick", Better::kLower, std::nullopt, "high-stick rate", "",
                "punctures above the cranial limit / needles sent");
    needle_rate("vein_crossing_rate", "vein_crossed", Better::kLower, std::nullopt, "vein-crossing rate", "",
                "needles that crossed a vein / needles sent");
    needle_rate("back_wall_rate", "back_wall_crossed", Better::kLower, std::nullopt, "back-wall rate", "",
                "needles through the artery's back wall / needles sent");
    needle_rate("needle_miss_rate", "needle_miss", Better::kLower, std::nullopt, "needle-miss rate", "",
                "needles that punctured no artery / needles sent");
    add({"unknown_cause_share", "", Better::kLower,
         [](const Runs& r) {
           // 0 without a failed run: a suite that stops failing has not lost the metric.
           const json v = CauseTable(r, {})["total"]["unknown_share"];
           return v.is_null() ? json(0.0) : v;
         },
         0.0, true, false,
         "failed runs whose cause the diagnosis could not decide (or that had no exact labels) / failed runs; 0 "
         "without a failed run (docs/diagnosis.md)"})
        ->Shown("failed runs of unknown cause", "unknown cause", 3);
    for (AggregateMetric& x : m) x.headline = x.name == "success_rate";
    return m;
  }();
  return k;
}

json RunMetricsJson(const Score& score, const SegmentationQuality* segmentation) {
  json m;
  for (const RunMetric& x : RunMetricList()) {
    if (x.needs_segmentation && !segmentation) continue;
    if (x.applies && !x.applies(score)) continue;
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
    case MetricType::kCategory: return "category";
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
