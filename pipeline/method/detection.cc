#include "pipeline/method/detection.h"

#include <map>
#include <opencv2/imgproc.hpp>

#include "pipeline/core/check.h"
#include "pipeline/method/erosion.h"
#include "pipeline/method/erosion_tree.h"

namespace bifurc {

namespace {
// Most frequent non-zero mask value under a segment (0 if none).
int DominantLabel(const cv::Mat& mask16, const ErodedSegment& s) {
  std::map<int, int> counts;
  for (int y = 0; y < s.roi.height; ++y) {
    const int fy = s.roi.y + y;
    if (fy < 0 || fy >= mask16.rows) continue;
    const uint8_t* seg = s.pixels.ptr<uint8_t>(y);
    const uint16_t* m = mask16.ptr<uint16_t>(fy);
    for (int x = 0; x < s.roi.width; ++x) {
      const int fx = s.roi.x + x;
      if (seg[x] && fx >= 0 && fx < mask16.cols && m[fx]) ++counts[m[fx]];
    }
  }
  int best = 0, best_n = 0;
  for (const auto& [label, n] : counts)
    if (n > best_n) best = label, best_n = n;
  return best;
}
}  // namespace

FrameDetections DetectVessels(const cv::Mat& mask, const PipelineConfig& config) {
  BIFURC_CHECK(mask.channels() == 1 && (mask.depth() == CV_16U || mask.depth() == CV_8U));
  cv::Mat mask16 = mask;
  if (mask.depth() == CV_8U) mask.convertTo(mask16, CV_16U);
  FrameDetections out;
  for (const ErodedSegment& s : ErodeSegments(mask16, config, &out.segments_before_erosion)) {
    if (s.mec.radius_px < config.delta_n_px) {
      ++out.dropped_as_noise;
      continue;
    }
    Detection d;
    d.u_px = s.mec.u_px;
    d.v_px = s.mec.v_px;
    d.radius_px = s.mec.radius_px;
    d.label = DominantLabel(mask16, s);
    d.erosion_iterations = s.iterations;
    d.converged = s.converged;
    out.detections.push_back(d);
  }
  return out;
}

FrameDetections DetectVessels(const ErosionTree& tree, const PipelineConfig& config) {
  BIFURC_CHECK(tree.BuiltFor(config));
  if (!tree.exact()) return DetectVessels(tree.mask(), config);
  FrameDetections out;
  out.segments_before_erosion = tree.segments_before();
  for (const ErosionTree::Stop& s : tree.Stops(config.delta_s_px, config.erosion_vanishing)) {
    const Circle& mec = s.at->mec;
    if (mec.radius_px < config.delta_n_px) {
      ++out.dropped_as_noise;
      continue;
    }
    Detection d;
    d.u_px = mec.u_px;
    d.v_px = mec.v_px;
    d.radius_px = mec.radius_px;
    d.label = s.at->label;
    d.erosion_iterations = s.iterations;
    d.converged = s.converged;
    out.detections.push_back(d);
  }
  return out;
}

}  // namespace bifurc
