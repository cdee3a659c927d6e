#include "pipeline/segmentation/segmentation.h"

#include <algorithm>

#include "pipeline/core/check.h"

namespace bifurc {

DegradedConfig DegradedProfileConfig(DegradedProfile profile) {
  DegradedConfig c;  // the struct defaults are the iou_only profile
  c.profile = profile;
  if (profile == DegradedProfile::kIouOnly) return c;
  // The paper's Table I, fitted (docs/results.md, "Segmentation errors calibrated to the paper"):
  // two Latin-hypercube rounds of 160 mixes on paper-like pigs (scenarios/pig_paper.yaml) seeds
  // 1001-1024 and 1001-1020 against the paper's success, false positives, error mean and sd and
  // IoU (bifurc sweep --match), the six best re-scored on seeds 1021-1050, the best of those kept.
  // Smooth, slightly under-segmented boundaries; no merges; rare short-lived blobs; rare missed
  // vessels; no late splits. The rates are per frame and not scaled: only the boundary is.
  c.scaling = DegradedScaling::kBoundary;
  if (profile == DegradedProfile::kPaperPhantom) {
    // The phantom row (one subject): 48 mixes on phantom anatomies (scenarios/phantom.yaml) seeds
    // 1001-1016 against its IoU, error and no false positive; the best kept. One subject pins
    // the mix only loosely (docs/results.md gives the residuals).
    c.boundary_noise_px = 3.07;
    c.boundary_noise_scale_px = 8.52;
    c.bias_px = 0.164;
    c.temporal_correlation = 0.927;
    c.merge_probability = 0;
    c.spurious_rate = 0.00247;
    c.spurious_lifetime_frames = 8;
    c.miss_vessel_probability = 0.03;
    c.miss_frame_probability = 0;
    c.split_lag_mm = 2;
    c.split_lag_sd_mm = 0;
    return c;
  }
  c.boundary_noise_px = 0.854;
  c.boundary_noise_scale_px = 14.6;
  c.bias_px = -1.37;
  c.temporal_correlation = 0.902;
  c.merge_probability = 0;
  c.spurious_rate = 0.00155;
  c.spurious_lifetime_frames = 6;
  c.miss_vessel_probability = 0.01;
  c.miss_frame_probability = 0;
  c.split_lag_mm = 0;
  c.split_lag_sd_mm = 0;
  return c;
}

void SegmentationConfig::Validate() const {
  if (classical.median_px % 2 == 0)
    throw ValidationError("classical.median_px", "must be odd", classical.median_px);
  if (classical.min_area_mm2 >= classical.max_area_mm2)
    throw ValidationError("classical.min_area_mm2", "must be below classical.max_area_mm2",
                          classical.min_area_mm2);
  if (classical.min_depth_mm >= classical.max_depth_mm)
    throw ValidationError("classical.min_depth_mm", "must be below classical.max_depth_mm",
                          classical.min_depth_mm);
}

cv::Mat ExactVesselMask(const cv::Mat& labels, SegmentationClasses classes,
                        const std::vector<int>& artery_ids) {
  BIFURC_CHECK(labels.type() == CV_16UC1);
  cv::Mat out(labels.size(), CV_8UC1);
  std::vector<uint8_t> keep(65536, 0);
  if (classes == SegmentationClasses::kVessels) {
    std::fill(keep.begin() + 1, keep.end(), 255);
  } else {
    for (int id : artery_ids)
      if (id > 0 && id < 65536) keep[id] = 255;
  }
  for (int v = 0; v < labels.rows; ++v) {
    const uint16_t* l = labels.ptr<uint16_t>(v);
    uint8_t* o = out.ptr<uint8_t>(v);
    for (int u = 0; u < labels.cols; ++u) o[u] = keep[l[u]];
  }
  return out;
}

SegmentationQuality EvaluateSegmentation(const std::vector<cv::Mat>& masks,
                                         const std::vector<cv::Mat>& exact) {
  BIFURC_CHECK(masks.size() == exact.size());
  SegmentationQuality q;
  double iou_sum = 0, dice_sum = 0;
  for (size_t f = 0; f < masks.size(); ++f) {
    BIFURC_CHECK(masks[f].size() == exact[f].size() && masks[f].type() == CV_8UC1 &&
                 exact[f].type() == CV_8UC1);
    int64_t inter = 0, a = 0, b = 0;
    for (int v = 0; v < masks[f].rows; ++v) {
      const uint8_t* m = masks[f].ptr<uint8_t>(v);
      const uint8_t* e = exact[f].ptr<uint8_t>(v);
      for (int u = 0; u < masks[f].cols; ++u) {
        const bool x = m[u] != 0, y = e[u] != 0;
        inter += x && y;
        a += x;
        b += y;
      }
    }
    const double iou = a + b == 0 ? 1.0 : double(inter) / double(a + b - inter);
    const double dice = a + b == 0 ? 1.0 : 2.0 * double(inter) / double(a + b);
    q.iou.push_back(iou);
    q.dice.push_back(dice);
    iou_sum += iou;
    dice_sum += dice;
  }
  if (!masks.empty()) {
    q.mean_iou = iou_sum / masks.size();
    q.mean_dice = dice_sum / masks.size();
  }
  return q;
}

}  // namespace bifurc
