#pragma once
/// @file
/// Scores BIFURC's output against the ground truth (../shared/facts/scoring.md, docs/scoring.md):
/// one-to-one matching of detections to the true bifurcations the sweep covered, the target
/// (carina) error, false positives and negatives, the paper's success, and the insertion point
/// against the true insertion range. Values in, values out; no files.

#include <Eigen/Geometry>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/method/bifurcation.h"
#include "pipeline/scoring/needle_outcome.h"
#include "pipeline/scoring/causes.h"
#include "pipeline/scoring/truth.h"
#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// How detections are matched to true bifurcations.
enum class Matching {
  kHungarian,     ///< minimum total carina distance over one-to-one matches within the tolerance
  kNearestFirst,  ///< greedy: the closest (detection, truth) pair first, then the next closest
};
BIFURC_ENUM_NAMES(Matching, {Matching::kHungarian, "hungarian"},
                  {Matching::kNearestFirst, "nearest_first"});

/// What clips the insertion range (scenario key `scoring.insertion_clip`): `auto` picks by the
/// anatomy kind (phantom.preset: human -> ligament; pig, phantom -> scanned; docs/scoring.md).
enum class InsertionClipChoice { kAuto, kLigament, kVesselEnd, kScanned };
BIFURC_ENUM_NAMES(InsertionClipChoice, {InsertionClipChoice::kAuto, "auto"},
                  {InsertionClipChoice::kLigament, "ligament"}, {InsertionClipChoice::kVesselEnd, "vessel_end"},
                  {InsertionClipChoice::kScanned, "scanned"});

/// Scenario section `scoring`.
struct ScoringConfig {
  double match_tolerance_mm = 20;  ///< a detection farther than this from every carina is false
  Matching matching = Matching::kHungarian;
  InsertionClipChoice insertion_clip = InsertionClipChoice::kAuto;
  /// A model of the experts' labels the paper scored against (docs/scoring.md, "Label
  /// uncertainty"): every true bifurcation point is moved by a Gaussian offset, along the sweep
  /// (the frame an expert picks) and in the image plane (the point in it). 0: the exact truth.
  double label_along_sweep_sd_mm = 0;
  double label_in_plane_sd_mm = 0;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("match_tolerance_mm", &match_tolerance_mm, "a detection matches a true carina within this distance (mm)",
             Range::LeftOpen(0, 1000).Because("no larger than the longest sweep"));
    a->Visit("matching", &matching, "hungarian | nearest_first: one-to-one matching rule");
    a->Visit("label_along_sweep_sd_mm", &label_along_sweep_sd_mm, "expert-label model: sd of the truth points' offset along the sweep (mm; 0 = exact)",
             Range::Closed(0, 50).Because("expert labels scatter by mm to a few cm (sd 7.4 mm fitted, docs/results.md)"));
    a->Visit("label_in_plane_sd_mm", &label_in_plane_sd_mm, "expert-label model: sd of the offset in each in-plane axis (mm; 0 = exact)",
             Range::Closed(0, 50).Because("expert labels scatter by mm to a few cm"));
    a->Visit("insertion_clip", &insertion_clip,
             "auto (human: ligament; pig, phantom: scanned) | ligament | vessel_end | scanned: what "
             "ends the insertion range cranially besides the parent vessel's end");
  }
};

/// What the sweep imaged: the true image planes and the image size, to decide which true
/// bifurcations it covered.
struct SweepExtent {
  std::vector<Eigen::Isometry3d> X_WI;  ///< image-plane pose per frame, in scan order
  double width_m = 0;   ///< lateral extent of the image (x_I from 0)
  double depth_m = 0;   ///< axial extent (y_I from 0)
};

/// True if two consecutive image planes of `extent` lie on either side of p_W (or one passes
/// through it) and p_W projects inside the image there.
bool Covers(const SweepExtent& extent, const Eigen::Vector3d& p_W);

/// An insertion point against an insertion range.
struct InsertionScore {
  bool available = false;  ///< the range exists (the vessel reaches its near end)
  bool hit = false;        ///< inside: within the lumen radius and between the range's ends
  /// 0 when inside; else the distance to the range's volume (a tube of the lumen radius around
  /// the centreline stretch, with flat ends).
  double distance_to_range_mm = std::numeric_limits<double>::quiet_NaN();
  double distance_to_centreline_mm = std::numeric_limits<double>::quiet_NaN();
  double lumen_radius_mm = std::numeric_limits<double>::quiet_NaN();
  /// Position along the range (from the reference), where the point projects.
  double cranial_distance_mm = std::numeric_limits<double>::quiet_NaN();
};

/// The truth as an expert would have labelled it (ScoringConfig::label_*_sd_mm): the target
/// bifurcation gets a label (TrueBifurcation::label_W, errors are measured to it) at its carina
/// moved by one offset, N(0, along^2)
/// along `sweep_direction_W` (normalised here) and N(0, in_plane^2) along two axes
/// perpendicular to it. Deterministic in `seed` (a counter-based generator, the same on every
/// platform). Carinas, junctions (matching) and insertion ranges are not moved. Unchanged when
/// both sds are 0.
SweepTruth WithLabelNoise(const SweepTruth& truth, const Eigen::Vector3d& sweep_direction_W,
                          const ScoringConfig& config, uint64_t seed);

/// Scores a point against a range. An unavailable range gives available = false, hit = false.
InsertionScore ScoreInsertionPoint(const Eigen::Vector3d& p_W, const InsertionRange& range);

/// The part of `range` the sweep imaged (ClipRange with Covers): the range of an anatomy whose
/// experts mark it on the sweep (InsertionClip::kScanned). Empty when the sweep does not image
/// the parent vessel at the range's near end.
InsertionRange ClipRangeToSweep(const InsertionRange& range, const SweepExtent& extent);

/// A true bifurcation's outcome.
struct TruthOutcome {
  std::string name;
  bool target = false;
  bool covered = true;
  int detection = -1;  ///< matched detection index, -1 if none
};

/// A detection's outcome.
struct DetectionOutcome {
  int truth = -1;  ///< matched truth index, -1: false positive
  double error_to_carina_mm = std::numeric_limits<double>::quiet_NaN();
  double error_to_junction_mm = std::numeric_limits<double>::quiet_NaN();
  std::optional<InsertionScore> insertion;  ///< its insertion point vs the range, if it has one
};

/// The score of one run.
struct Score {
  bool target_covered = false;
  bool target_found = false;
  double target_error_mm = std::numeric_limits<double>::quiet_NaN();    ///< to the carina
  double junction_error_mm = std::numeric_limits<double>::quiet_NaN();  ///< to the junction
  int true_positives = 0;
  int false_positives = 0;
  int false_negatives = 0;  ///< covered truths no detection matched
  /// The paper's success: the target found (when the sweep covered it) and no false positive.
  bool success = false;
  /// The insertion range scored against: the truth's, clipped to the sweep when its clip is
  /// kScanned and the sweep's extent is known.
  InsertionRange insertion_range;
  /// The range is not empty. An empty range (the parent ends, reaches the ligament or leaves the
  /// sweep before the near end) is its own outcome: metric `insertion_range_empty`, counted apart
  /// from hits and misses in aggregates.
  bool insertion_range_available = false;
  /// The system's insertion point (that of the earliest detection, as result.json reports it)
  /// against the carina-based range; empty when there is no such point.
  std::optional<InsertionScore> insertion;
  /// The same point against the junction-based range, for comparison.
  std::optional<InsertionScore> insertion_vs_junction_range;
  std::vector<TruthOutcome> truth;
  std::vector<DetectionOutcome> detections;
  /// Per-track vessel typing accuracy against the truth (pipeline/method/vessel_typing.h), set
  /// by the runner when pipeline.vessel_typing is on; absent otherwise.
  std::optional<double> typing_accuracy;
  /// The needle sent from the chosen site (pipeline/scoring/needle_outcome.h), set by the runner
  /// when needle.enabled; absent otherwise (a recorded sweep has none).
  std::optional<NeedleOutcome> needle;
  /// Why the run failed (pipeline/diagnosis/diagnosis.h), set by the runner when the run has
  /// exact labels; absent otherwise (its metrics are then null).
  std::optional<RunCauses> causes;
};

/// Matches `found` (ordered as the pipeline reports them, earliest first) to `truth`.
/// Detections are matched one to one against every true bifurcation within the tolerance of
/// its carina; a truth the sweep did not cover (`extent`, or all covered when null) is neither
/// found nor missed, but a detection matched to it is not a false positive.
Score ScoreDetections(const std::vector<Bifurcation>& found, const SweepTruth& truth,
                      const SweepExtent* extent, const ScoringConfig& config);

}  // namespace bifurc
