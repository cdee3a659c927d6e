#include "pipeline/method/tracking.h"

#include "pipeline/method/dbscan.h"
#include "pipeline/method/hungarian.h"

namespace bifurc {

std::vector<Track> TrackVessels(const std::vector<std::vector<LiftedPoint>>& frames,
                                const PipelineConfig& config, TrackingStats* stats) {
  const double gate_m = config.delta_td_mm * 1e-3;
  std::vector<Track> tracks;
  std::vector<int> active;  // indices into tracks
  std::vector<int> missed;  // per track: consecutive unassigned frames

  auto start_track = [&](const LiftedPoint& lp) {
    Track t;
    t.id = static_cast<int>(tracks.size());
    TrackPoint p{lp.frame_index, lp.time_s, lp.p_W, lp.depth_mm, t.id, lp.detection_index, false};
    t.points.push_back(p);
    tracks.push_back(std::move(t));
    missed.push_back(0);
    active.push_back(static_cast<int>(tracks.size()) - 1);
    ++stats->tracks_started;
  };

  for (const auto& points : frames) {
    const int n_tracks = static_cast<int>(active.size());
    const int n_points = static_cast<int>(points.size());
    std::vector<int> point_track(n_points, -1);
    std::vector<char> track_hit(n_tracks, false);
    if (n_tracks > 0 && n_points > 0) {
      Eigen::MatrixXd cost(n_tracks, n_points);
      for (int r = 0; r < n_tracks; ++r)
        for (int c = 0; c < n_points; ++c)
          cost(r, c) = (tracks[active[r]].points.back().p_W - points[c].p_W).norm();
      Eigen::MatrixXd solve_cost = cost;
      if (config.gating == TrackGating::kForbidInCost) {
        // Beyond the gate: a cost larger than any sum of admissible ones.
        const double big = 1.0 + gate_m * (n_tracks + n_points + 1);
        for (int r = 0; r < n_tracks; ++r)
          for (int c = 0; c < n_points; ++c)
            if (cost(r, c) > gate_m) solve_cost(r, c) = big + cost(r, c);
      }
      const std::vector<int> assign = SolveAssignment(solve_cost);
      for (int r = 0; r < n_tracks; ++r) {
        const int c = assign[r];
        if (c < 0) continue;
        if (cost(r, c) > gate_m) {
          ++stats->gated_assignments;
          continue;
        }
        point_track[c] = active[r];
        track_hit[r] = true;
      }
    }
    // Extend assigned tracks; count misses; terminate tracks missed too often.
    for (int c = 0; c < n_points; ++c) {
      if (point_track[c] < 0) continue;
      const LiftedPoint& lp = points[c];
      Track& t = tracks[point_track[c]];
      t.points.push_back({lp.frame_index, lp.time_s, lp.p_W, lp.depth_mm, t.id, lp.detection_index,
                          false});
      missed[point_track[c]] = 0;
    }
    std::vector<int> still_active;
    for (int r = 0; r < n_tracks; ++r) {
      const int ti = active[r];
      if (!track_hit[r] && ++missed[ti] >= config.max_missed_frames) continue;
      still_active.push_back(ti);
    }
    active = std::move(still_active);
    // Unassigned points start new tracks.
    for (int c = 0; c < n_points; ++c)
      if (point_track[c] < 0) start_track(points[c]);
  }
  return tracks;
}

std::vector<Track> DenoiseTracks(std::vector<Track> tracks, const PipelineConfig& config,
                                 TrackingStats* stats) {
  std::vector<Track> kept;
  for (Track& t : tracks) {
    if (static_cast<int>(t.points.size()) < config.min_track_points) {
      ++stats->tracks_discarded_short;
      continue;
    }
    std::vector<Eigen::Vector3d> pts;
    for (const auto& p : t.points) pts.push_back(p.p_W);
    const std::vector<int> label = Dbscan(pts, config.dbscan_eps_mm * 1e-3, config.dbscan_min_points);
    Track clean;
    clean.id = t.id;
    for (size_t i = 0; i < t.points.size(); ++i) {
      if (label[i] < 0) {
        ++stats->outliers_removed;
      } else {
        clean.points.push_back(t.points[i]);
      }
    }
    if (static_cast<int>(clean.points.size()) < config.min_track_points) {
      ++stats->tracks_discarded_denoised;
      continue;
    }
    kept.push_back(std::move(clean));
  }
  return kept;
}

}  // namespace bifurc
