#include "sim/ultrasound/acoustic_scene.h"

#include "pipeline/core/check.h"

namespace bifurc {

namespace {
constexpr const char* kTissueNames[kNumTissues] = {
    "gel",    "water",        "air",         "skin",          "fat",
    "muscle", "vessel_wall",  "blood",       "bone",          "plaque",
    "phantom_skin", "phantom_gel", "phantom_fluid", "phantom_inclusion",
    "lymph_node", "node_hilum", "nerve", "fascia", "steel"};
}  // namespace

const char* TissueName(Tissue t) {
  const int i = static_cast<int>(t);
  BIFURC_CHECK(i >= 0 && i < kNumTissues);
  return kTissueNames[i];
}

Tissue TissueFromName(const std::string& name, const std::string& context) {
  for (int i = 0; i < kNumTissues; ++i)
    if (name == kTissueNames[i]) return static_cast<Tissue>(i);
  std::string choices;
  for (int i = 0; i < kNumTissues; ++i) choices += std::string(i ? " | " : "") + kTissueNames[i];
  throw InputError(context + ": unknown material, must be one of " + choices + " (got " + name + ")");
}

cv::Mat AcousticScene::LabelMask(const Eigen::Isometry3d& X_LI, int width, int height,
                                 double sx, double sy) const {
  cv::Mat mask(height, width, CV_16UC1);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      mask.at<uint16_t>(v, u) =
          static_cast<uint16_t>(LabelAt(X_LI * Eigen::Vector3d(u * sx, v * sy, 0)));
  return mask;
}

const std::vector<PointTarget>& AcousticScene::PointTargets() const {
  static const std::vector<PointTarget> kNone;
  return kNone;
}

}  // namespace bifurc
