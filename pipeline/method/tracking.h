#pragma once
/// @file
/// Vessel tracking (paper section "Vessel Tracking"): the first frame's points start tracks;
/// each later frame's points are assigned to the active tracks by the Hungarian algorithm on
/// the Euclidean distance to each track's last point (at most one point per track per frame);
/// an assignment farther than delta_td is refused and the point starts a new track; a track
/// unassigned for max_missed_frames consecutive frames terminates; tracks shorter than
/// min_track_points are discarded; each track is denoised with DBSCAN, removing its outliers.

#include <Eigen/Core>
#include <vector>

#include "pipeline/method/lifting.h"
#include "pipeline/method/pipeline_config.h"

namespace bifurc {

/// A point of a track.
struct TrackPoint {
  int frame_index = 0;
  double time_s = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< metres
  double depth_mm = 0;
  int source_track = -1;     ///< the tracking track it came from (kept through merging)
  int detection_index = -1;  ///< -1 for interpolated points
  bool interpolated = false;
};

/// A track: time-ordered points.
struct Track {
  int id = 0;
  std::vector<TrackPoint> points;
};

/// Counts of what tracking did, for the report.
struct TrackingStats {
  int tracks_started = 0;
  int tracks_discarded_short = 0;      ///< fewer than min_track_points before denoising
  int tracks_discarded_denoised = 0;   ///< fewer than min_track_points after DBSCAN
  int gated_assignments = 0;           ///< Hungarian pairs refused by delta_td
  int outliers_removed = 0;            ///< DBSCAN noise points
};

/// Groups the lifted points of all frames into tracks (before discarding and denoising).
/// Track ids are 0, 1, ... in order of creation.
std::vector<Track> TrackVessels(const std::vector<std::vector<LiftedPoint>>& frames,
                                const PipelineConfig& config, TrackingStats* stats);

/// Discards short tracks, removes DBSCAN outliers, and discards tracks left too short.
std::vector<Track> DenoiseTracks(std::vector<Track> tracks, const PipelineConfig& config,
                                 TrackingStats* stats);

}  // namespace bifurc
