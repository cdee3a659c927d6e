// MakeAnalyticSweep asks only the pixels a tube can reach (per-image boxes): its masks must be
// those of asking every tube at every pixel (Tube::Contains), on tilted sweeps, ellipses,
// tubes along the sweep, across it and oblique, cut by the image edges and beside it.
#include <gtest/gtest.h>

#include <random>

#include "pipeline/core/pose.h"
#include "sim/analytic_tubes.h"

namespace bifurc {
namespace {

cv::Mat BruteForceMask(const std::vector<Tube>& tubes, const AnalyticSweepSpec& spec,
                       const Eigen::Isometry3d& X_WI) {
  const double sx = spec.aperture_mm / spec.width_px * 1e-3, sy = spec.depth_mm / spec.height_px * 1e-3;
  cv::Mat mask = cv::Mat::zeros(spec.height_px, spec.width_px, CV_16U);
  for (int v = 0; v < spec.height_px; ++v)
    for (int u = 0; u < spec.width_px; ++u) {
      const Eigen::Vector3d p =
          X_WI.translation() + u * X_WI.linear().col(0) * sx + v * X_WI.linear().col(1) * sy;
      for (const Tube& t : tubes)
        if (t.Contains(p)) {
          mask.at<uint16_t>(v, u) = static_cast<uint16_t>(t.label);
          break;
        }
    }
  return mask;
}

TEST(AnalyticSweep, MasksEqualAskingEveryTubeAtEveryPixel) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-0.03, 0.03), y(-0.02, 0.12), z(-0.06, 0.01),
      r(0.0005, 0.008), unit(-1, 1);
  long inside = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<Tube> tubes = MakeY(YSpec{}, 1, 2);
    for (int k = 0; k < 5; ++k) {
      Tube t;
      t.a_W = {x(rng), y(rng), z(rng)};
      t.b_W = k == 0 ? t.a_W : Eigen::Vector3d(x(rng), y(rng), z(rng));  // a sphere too
      t.radius_lateral_m = r(rng);
      t.radius_depth_m = r(rng);
      t.lateral_W = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
      t.label = 3 + k;
      tubes.push_back(t);
    }
    AnalyticSweepSpec spec;
    spec.frames = 12;
    spec.width_px = 96;
    spec.height_px = 80;
    spec.tilt_deg = trial * 9.0 - 20;
    spec.probe_x_mm = trial * 3.0 - 6;
    const AnalyticSweep s = MakeAnalyticSweep(tubes, spec);
    for (int i = 0; i < spec.frames; ++i) {
      const cv::Mat want = BruteForceMask(tubes, spec, s.X_WI[i]);
      ASSERT_EQ(cv::countNonZero(want != s.masks[i]), 0) << "trial " << trial << " frame " << i;
      inside += cv::countNonZero(want);
    }
  }
  EXPECT_GT(inside, 10000) << "the tubes must cross the images for the test to mean anything";
}

}  // namespace
}  // namespace bifurc
