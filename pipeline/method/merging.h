#pragma once
/// @file
/// Track merging (paper section "Merging Tracks"): a pair of tracks is merged when
///  1. |mean depth difference| < delta_h (depth below the skin = below the probe face),
///  2. the angle between their lines >= delta_theta,
///  3. the lines "intersect within the frame of observation": not parallel, the midpoint of
///     the closest points lies inside the bounding box of all tracks' points (padded by
///     bbox_margin_mm, since a flat box would reject true bifurcations), and the closest
///     distance (plain or squared, per closest_distance) < delta_sd.
/// Tracks are graph nodes, passing pairs are edges, and each connected component becomes one
/// merged track (the union of its points, each keeping its source track).

#include <Eigen/Geometry>
#include <vector>

#include "pipeline/method/line_fit.h"
#include "pipeline/method/pipeline_config.h"

namespace bifurc {

/// Every test of one pair, for merges.csv.
struct MergeTest {
  int track_a = 0, track_b = 0;  ///< track ids
  double height_diff_mm = 0;
  bool height_ok = false;
  double angle_deg = 0;
  bool angle_ok = false;
  ClosestApproach approach;      ///< metres
  bool in_bbox = false;
  double closest_value = 0;      ///< mm, or mm^2 when squared
  bool distance_ok = false;
  bool merged = false;           ///< all tests passed
};

/// A merged track: the union of its source tracks' points, time-ordered.
struct MergedTrack {
  int id = 0;
  std::vector<int> source_tracks;  ///< track ids
  std::vector<TrackPoint> points;  ///< with interpolated points
};

/// Result of the merging stage.
struct MergeResult {
  std::vector<Line3> lines;       ///< per input track
  Eigen::AlignedBox3d bbox;       ///< of all measured points, padded by bbox_margin_mm
  std::vector<MergeTest> tests;   ///< every pair
  std::vector<MergedTrack> merged;
};

/// Fits lines, runs every pairwise test and merges connected components. Tracks must already
/// carry their interpolated points (they are merged too; lines use measured points only).
MergeResult MergeTracks(const std::vector<Track>& tracks, const PipelineConfig& config);

}  // namespace bifurc
