#include "pipeline/method/merging.h"
#include "pipeline/core/small_helpers.h"

#include <algorithm>
#include <numeric>

namespace bifurc {

namespace {
double MeanDepthMm(const Track& t) {
  double sum = 0;
  int n = 0;
  for (const auto& p : t.points)
    if (!p.interpolated) sum += p.depth_mm, ++n;
  return n ? sum / n : 0;
}

using internal::FindRoot;
}  // namespace

MergeResult MergeTracks(const std::vector<Track>& tracks, const PipelineConfig& config) {
  MergeResult r;
  const int n = static_cast<int>(tracks.size());
  std::vector<double> depth(n);
  for (int i = 0; i < n; ++i) {
    r.lines.push_back(FitLine(tracks[i]));
    depth[i] = MeanDepthMm(tracks[i]);
    for (const auto& p : tracks[i].points)
      if (!p.interpolated) r.bbox.extend(p.p_W);
  }
  if (!r.bbox.isEmpty()) {
    const Eigen::Vector3d margin = Eigen::Vector3d::Constant(config.bbox_margin_mm * 1e-3);
    r.bbox = Eigen::AlignedBox3d(r.bbox.min() - margin, r.bbox.max() + margin);
  }

  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      MergeTest t;
      t.track_a = tracks[i].id;
      t.track_b = tracks[j].id;
      t.height_diff_mm = std::abs(depth[i] - depth[j]);
      t.height_ok = t.height_diff_mm < config.delta_h_mm;
      t.angle_deg = LineAngleDeg(r.lines[i], r.lines[j]);
      t.angle_ok = t.angle_deg >= config.delta_theta_deg;
      t.approach = ComputeClosestApproach(r.lines[i], r.lines[j], config.parallel_tolerance);
      t.in_bbox = !t.approach.parallel && r.bbox.contains(t.approach.midpoint);
      const double d_mm = t.approach.distance * 1e3;
      t.closest_value = config.closest_distance == ClosestDistance::kSquared ? d_mm * d_mm : d_mm;
      t.distance_ok = !t.approach.parallel && t.closest_value < config.delta_sd_mm;
      t.merged = t.height_ok && t.angle_ok && t.in_bbox && t.distance_ok;
      if (t.merged) parent[FindRoot(parent, i)] = FindRoot(parent, j);
      r.tests.push_back(t);
    }
  }

  // Connected components, in order of their smallest track index.
  std::vector<int> component_of_root(n, -1);
  for (int i = 0; i < n; ++i) {
    const int root = FindRoot(parent, i);
    if (component_of_root[root] < 0) {
      component_of_root[root] = static_cast<int>(r.merged.size());
      r.merged.push_back(MergedTrack{static_cast<int>(r.merged.size()), {}, {}});
    }
    MergedTrack& m = r.merged[component_of_root[root]];
    m.source_tracks.push_back(tracks[i].id);
    m.points.insert(m.points.end(), tracks[i].points.begin(), tracks[i].points.end());
  }
  for (auto& m : r.merged)
    std::stable_sort(m.points.begin(), m.points.end(),
                     [](const TrackPoint& a, const TrackPoint& b) { return a.time_s < b.time_s; });
  return r;
}

}  // namespace bifurc
