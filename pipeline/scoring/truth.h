#pragma once
/// @file
/// The ground truth a run is scored against (../shared/facts/scoring.md), as values in the
/// sweep's robot frame W, and its file form `ground_truth.json` (docs/outputs.md). Written by
/// the simulator (bifurc export, bifurc run) from the phantom; a real recording can carry an
/// expert-labelled file of the same form. Free of simulator and phantom dependencies.

#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// What ends an insertion range cranially (docs/scoring.md, "The insertion range per anatomy
/// kind"). The range always ends where the parent vessel's centreline ends.
enum class InsertionClip {
  kLigament,   ///< human: the inguinal ligament (above it a puncture risks retroperitoneal bleeding)
  kVesselEnd,  ///< only the parent vessel's own end
  kScanned,    ///< pig, phantom: the part of the parent the sweep imaged (the experts' range is on the sweep)
};
BIFURC_ENUM_NAMES(InsertionClip, {InsertionClip::kLigament, "ligament"},
                  {InsertionClip::kVesselEnd, "vessel_end"}, {InsertionClip::kScanned, "scanned"});

/// One true bifurcation (or confluence).
struct TrueBifurcation {
  std::string name;       ///< e.g. "femoral_bifurcation", "saphenofemoral_junction"
  std::string tree;       ///< e.g. "arterial", "venous"
  Eigen::Vector3d carina_W = Eigen::Vector3d::Zero();    ///< flow-divider apex (m): the headline
  Eigen::Vector3d junction_W = Eigen::Vector3d::Zero();  ///< centreline junction (m): beside it
  /// Where an expert labelled it, when the scenario models the experts' labels
  /// (ScoringConfig::label_*; WithLabelNoise): errors are measured to this point, detections are
  /// still matched to the carina (which structure a detection found is the anatomy's).
  bool labelled = false;
  Eigen::Vector3d label_W = Eigen::Vector3d::Zero();
  /// The point errors are measured to: the label when there is one, else the carina.
  const Eigen::Vector3d& ErrorReference() const { return labelled ? label_W : carina_W; }
};

/// One sample of an insertion range: a centreline point and the lumen radius there.
struct RangeSample {
  double cranial_distance_m = 0;  ///< from the range's reference point (carina or junction)
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double radius_m = 0;
};

/// A needle insertion range: the parent artery's centreline from `near` to `far` cranial of a
/// reference point, within the lumen radius, clipped at the vessel's cranial end and at what
/// `clip` names.
struct InsertionRange {
  std::string vessel;                   ///< parent artery, e.g. "CFA"
  std::string reference;                ///< "carina" or "junction"
  std::array<double, 2> requested_m{0.02, 0.05};  ///< [near, far] asked for
  double far_m = 0.05;                  ///< far end after clipping (<= requested_m[1])
  bool clipped = false;                 ///< the range ends before requested_m[1]
  /// What clips it. kLigament is applied when the truth is made (in the phantom frame);
  /// kScanned when it is scored, against the sweep that was recorded (ClipRangeToSweep).
  InsertionClip clip = InsertionClip::kVesselEnd;
  /// What ended it when `clipped`: "vessel_end", "ligament" or "sweep" (empty otherwise).
  std::string clipped_by;
  /// False when the range is empty: it ends (vessel end, ligament, sweep) before the near end.
  /// There is then no safe range, and no insertion point can be a hit (docs/scoring.md).
  bool available = true;
  std::vector<RangeSample> samples;     ///< near to far, in W
};

/// The leading part of `range` whose samples satisfy `keep` (near end first): it ends at the
/// first sample that fails, the boundary found by bisection along the straight piece between
/// that sample and the last kept one (`keep` must be monotone there). Sets far_m, clipped,
/// clipped_by = `why` and available (false with fewer than 2 samples left). A range whose
/// near end fails is empty.
InsertionRange ClipRange(const InsertionRange& range, const std::function<bool(const Eigen::Vector3d&)>& keep,
                         const std::string& why);

/// Everything a sweep is scored against.
struct SweepTruth {
  std::vector<TrueBifurcation> bifurcations;  ///< the target first
  std::string target = "femoral_bifurcation"; ///< name of the scored bifurcation
  InsertionRange insertion;                   ///< from the target's carina (the headline)
  InsertionRange insertion_from_junction;     ///< from the centreline junction (comparison)
};

/// ground_truth.json as JSON. Points are written in millimetres in frame `frame_name`
/// ("W", or "L" with X_WL given), so `ReadTruth` gives back the same values in W.
nlohmann::json TruthToJson(const SweepTruth& truth);

/// Reads ground_truth.json: `bifurcations[]` with `name`, `carina_mm`, `junction_mm` (and
/// optionally `tree`), optional `target`, optional `insertion` and `insertion_from_junction`
/// ({vessel, range_mm, far_mm, clipped, available, samples: [{cranial_distance_mm,
/// point_mm, radius_mm}]}; older files with `range_mm` and samples only are read as
/// junction-based), and an optional `X_WL` ({translation_mm, rotation_wxyz}) when the points
/// are in the phantom frame L. Every malformed field is an InputError naming the file and the
/// key (`ground_truth.json: bifurcations[1].carina_mm: must be a list of 3 numbers (mm)`).
SweepTruth ReadTruth(const std::string& path);

/// Parses ground_truth.json text (tests, fuzzing); `name` is used in messages.
SweepTruth ParseTruth(const std::string& text, const std::string& name);

}  // namespace bifurc
