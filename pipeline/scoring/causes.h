#pragma once
/// @file
/// Why a run failed, as the metrics and the cause tables read it (docs/diagnosis.md): the
/// stage that lost a missed target, the cause of each false positive, a found target's error by
/// where it comes from. pipeline/diagnosis/ finds them from the exact labels and the pipeline's
/// intermediates and sets Score::causes; the metric registry (metrics.cc) turns them into
/// result.json metrics and results.csv columns, and CauseTable counts them over the runs of a
/// suite (per label) or a sweep (per configuration). The words are declared here once.

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace bifurc {

/// The stages a missed target can be lost at, in the method's order (then `method`: the
/// bifurcations came from an outside method whose own stages cannot be seen; `unknown`: every
/// stage represents it and it is still missed, or the truth gives no frame to judge by).
const std::vector<std::string>& TargetStages();

/// The causes of a false positive: an artery paired with a vein, two pieces of one vessel, a
/// region of no vessel, a look-alike (lymph node, nerve), two vessels of one kind running side by
/// side, a true bifurcation's vessels paired again away from it, or undecided.
const std::vector<std::string>& FalsePositiveCauses();

/// Where a found target's error comes from (mm): each part's projection on the error vector
/// (from the truth point to the detection), so that the parts sum to the error. `pair_time`: the
/// pair's frames lie away from the carina (the branch appears late or early) even with perfect
/// centres; `segmentation`: the segmented lumen's centroid off the true one; `erosion`: the
/// eroded piece's MEC centre off the segmented centroid; `track_fit`: an interpolated point of a
/// gap off the true centre; `pose`: the reported probe pose and calibration off the true image
/// plane; `label`: the expert label off the carina (scoring.label_*).
struct ErrorParts {
  double pair_time_mm = 0, segmentation_mm = 0, erosion_mm = 0, track_fit_mm = 0, pose_mm = 0, label_mm = 0;
};

/// A run's causes.
struct RunCauses {
  std::string target;  ///< TargetStages() word for a covered, missed target; "" when found or not covered
  std::map<std::string, int> false_positives;  ///< FalsePositiveCauses() word -> count
  std::optional<ErrorParts> error;             ///< a found target's error by part
  /// The run's one cause of failure, "" on success: "target:STAGE" when the target was lost,
  /// else "fp:CAUSE" of its most frequent false-positive cause (ties: the first in
  /// FalsePositiveCauses() order).
  std::string Failure(bool success) const;
};

/// Counts of the causes over groups of runs (a suite's labels, a sweep's configurations), from
/// the runs' metrics (RunMetricsJson with the diagnosis metrics). `group` names each run's
/// group; groups keep the order of their first run. JSON: {"groups": [{"group", "runs",
/// "failed", "unknown", "unknown_share", "target": {stage: n}, "false_positives": {cause: n},
/// "failure": {cause: n}}...], "total": {...}}; every share is over the group's failed runs
/// (runs without a diagnosis are counted in `runs` only, as "not_diagnosed").
nlohmann::json CauseTable(const std::vector<nlohmann::json>& metrics, const std::vector<std::string>& group);

/// The table as text for a summary: one line per group, "label: N failed of M: target lost at
/// erosion 3, false positives artery_vein 2 ...; unknown 0.00".
std::string CauseTableText(const nlohmann::json& table, const std::string& title);

}  // namespace bifurc
