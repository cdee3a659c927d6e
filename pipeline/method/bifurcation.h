#pragma once
/// @file
/// Bifurcations and the insertion point (paper sections "Identifying Bifurcations" and
/// "Identifying the Needle Insertion Point").
///
/// Within each merged track, a qualifying pair is two points (measured or interpolated) whose
/// times differ by less than delta_t, whose distance is below delta_bd, and which come from
/// different source tracks. The paper does not say how pairs become points; here they are
/// grouped by `bifurcation_grouping` (default source_pair_runs: one bifurcation per run of
/// consecutive frames of one pair of source tracks; every rule but single_linkage keeps the
/// midpoints of one bifurcation's pairs within bifurcation_group_mm of each other), and a
/// group is reported at the midpoint of its earliest pair (bifurcation_point = earliest_pair)
/// or the mean of its pairs' midpoints (mean_of_pairs).
///
/// The insertion point of a bifurcation is the measured point of its two source tracks,
/// cranial of it (earlier in a proximal-to-distal scan), whose distance from the bifurcation is
/// closest to insertion_offset_mm.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "pipeline/method/merging.h"

namespace bifurc {

/// A qualifying pair.
struct BifurcationPair {
  int merged_track = 0;
  TrackPoint a, b;   ///< a.time_s <= b.time_s
  double distance_mm = 0;
  Eigen::Vector3d midpoint_W = Eigen::Vector3d::Zero();
  int group = -1;    ///< bifurcation index it belongs to; -1: none (a run's tail)
};

/// The needle insertion point of a bifurcation.
struct InsertionPoint {
  TrackPoint point;
  double distance_to_bifurcation_mm = 0;
};

/// One detected bifurcation.
struct Bifurcation {
  int merged_track = 0;
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();  ///< metres
  double time_s = 0;
  int source_track_a = 0, source_track_b = 0;            ///< of the earliest pair
  int pair_count = 0;
  std::optional<InsertionPoint> insertion;               ///< none if no cranial point exists
  /// How sure a method from outside is of it (predictions.json; higher: surer); BIFURC gives none.
  std::optional<double> confidence;
};

/// All pairs and the bifurcations they form, ordered by time.
struct BifurcationResult {
  std::vector<BifurcationPair> pairs;
  std::vector<Bifurcation> bifurcations;
};

BifurcationResult FindBifurcations(const std::vector<MergedTrack>& merged,
                                   const PipelineConfig& config);

}  // namespace bifurc
