// Queries of the erosion tree. ErosionTree::Build lives in erosion.cc, beside the fast
// per-segment erosion whose walk it records.
#include "pipeline/method/erosion_tree.h"

#include "pipeline/core/check.h"

namespace bifurc {

bool ErosionTree::BuiltFor(const PipelineConfig& config) const {
  return config.erosion_rule == rule_ && config.erosion_stop == stop_ &&
         config.max_erosion_iterations == cap_;
}

// The walk of FastPerSegment::Process over recorded MECs: stop at the node's first level if it
// is below delta_s, else at the binary search's level in (level, hi] if hi is, else at the cap,
// else continue in the pieces it splits into.
void ErosionTree::Walk(int index, double delta_s_px, bool keep_last, std::vector<Stop>* out) const {
  const Node& n = nodes_[index];
  const Level* at = &levels_[n.levels_begin];  // at[j - n.level]
  if (at[0].mec.radius_px < delta_s_px) {
    out->push_back({index, n.level, true, &at[0]});
    return;
  }
  const Level& top = at[n.hi - n.level];
  if (top.mec.radius_px < delta_s_px) {
    int lo = n.level, up = n.hi;
    while (up - lo > 1) {
      const int mid = (lo + up) / 2;
      if (at[mid - n.level].mec.radius_px < delta_s_px) up = mid;
      else lo = mid;
    }
    out->push_back({index, up, true, &at[up - n.level]});
    return;
  }
  if (n.capped) {
    out->push_back({index, n.hi, false, &top});
    return;
  }
  if (keep_last && n.children_begin == n.children_end) {  // it vanishes at hi + 1
    out->push_back({index, n.hi, false, &top});
    return;
  }
  for (int c = n.children_begin; c < n.children_end; ++c) Walk(c, delta_s_px, keep_last, out);
}

std::vector<ErosionTree::Stop> ErosionTree::Stops(double delta_s_px, ErosionVanishing vanishing) const {
  BIFURC_CHECK(exact_);
  std::vector<Stop> out;
  out.reserve(segments_before_);
  for (int s = 0; s < segments_before_; ++s) Walk(s, delta_s_px, vanishing == ErosionVanishing::kKeepLast, &out);
  return out;
}

cv::Mat ErosionTree::StopPixels(const Stop& stop, cv::Rect* roi) const {
  BIFURC_CHECK(exact_);
  const Node& n = nodes_[stop.node];
  const Segment& seg = segments_[n.segment];
  const int w = seg.width;
  // The segment's distances on its grid (0 on background and the border).
  std::vector<uint16_t> grid(static_cast<size_t>(w) * seg.height, 0);
  size_t k = 0;
  for (size_t r = 0; r < seg.runs.size(); r += 3)
    for (int x = seg.runs[r + 1]; x < seg.runs[r + 2]; ++x) grid[seg.runs[r] * w + x] = seg.dist[k++];
  // The piece: the 8-connected component of {dist > level} holding its seed, then its pixels
  // above the stop level.
  cv::Mat pixels = cv::Mat::zeros(seg.height, w, CV_8U);
  std::vector<uint8_t> seen(grid.size(), 0);
  std::vector<int> queue{n.seed};
  seen[n.seed] = 1;
  for (size_t q = 0; q < queue.size(); ++q) {
    const int i = queue[q];
    if (grid[i] > stop.iterations) pixels.data[i] = 255;
    static const int kDy[] = {-1, -1, -1, 0, 0, 1, 1, 1}, kDx[] = {-1, 0, 1, -1, 1, -1, 0, 1};
    for (int d = 0; d < 8; ++d) {
      const int j = i + kDy[d] * w + kDx[d];
      if (!seen[j] && grid[j] > n.level) seen[j] = 1, queue.push_back(j);
    }
  }
  *roi = cv::Rect(seg.origin, cv::Size(w, seg.height));
  return pixels;
}

std::vector<ErodedSegment> ErodeSegments(const ErosionTree& tree, const PipelineConfig& config,
                                         int* segments_before) {
  BIFURC_CHECK(tree.BuiltFor(config));
  if (!tree.exact()) return ErodeSegments(tree.mask(), config, segments_before);
  if (segments_before) *segments_before = tree.segments_before();
  std::vector<ErodedSegment> out;
  for (const ErosionTree::Stop& stop : tree.Stops(config.delta_s_px, config.erosion_vanishing)) {
    ErodedSegment s;
    s.pixels = tree.StopPixels(stop, &s.roi);
    s.mec = stop.at->mec;
    s.iterations = stop.iterations;
    s.converged = stop.converged;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace bifurc
