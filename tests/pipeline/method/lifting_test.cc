#include "pipeline/method/lifting.h"

#include <gtest/gtest.h>

#include "pipeline/core/pose.h"
#include "sim/analytic_tubes.h"

namespace bifurc {
namespace {

TEST(PoseInterpolator, InterpolatesAndClamps) {
  const Eigen::Isometry3d a = MakePose({0, 0, 0}, Eigen::Quaterniond::Identity());
  const Eigen::Isometry3d b =
      MakePose({1, 2, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ())));
  const PoseInterpolator interp({1.0, 3.0}, {a, b});
  bool clamped = true;
  const Eigen::Isometry3d m = interp.At(1.5, &clamped);
  EXPECT_FALSE(clamped);
  EXPECT_NEAR((m.translation() - Eigen::Vector3d(0.25, 0.5, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(m.rotation()).angle(), 0.1, 1e-12);
  EXPECT_TRUE(interp.At(3.5, &clamped).isApprox(b));
  EXPECT_TRUE(clamped);
}

// An oblique tube, a tilted probe, a non-identity calibration and a pose/image clock offset:
// lifted detection centres must lie on the tube's axis (they would be shifted along the sweep,
// i.e. off an oblique axis, if the offset or the calibration were misapplied).
TEST(Lifting, DetectionCentresLieOnTheTrueAxis) {
  Tube tube;
  tube.a_W = Eigen::Vector3d(-0.016, -0.02, -0.022);
  tube.b_W = tube.a_W + 0.2 * Eigen::Vector3d(std::sin(0.3), std::cos(0.3), 0);
  tube.radius_lateral_m = tube.radius_depth_m = 0.003;
  AnalyticSweepSpec spec;
  spec.frames = 30;  // the tube stays inside the field of view
  spec.tilt_deg = 8;
  spec.pose_time_offset_s = 0.1;
  AnalyticSweep s = MakeAnalyticSweep({tube}, spec);
  std::vector<FrameDetections> dets;
  for (const auto& m : s.masks) dets.push_back(DetectVessels(m, PipelineConfig{}));
  // The last 3 images (0.1 s) need poses after the last recorded one: held and counted.
  int clamped = 0;
  const auto lifted = LiftDetections(s.sweep, dets, &clamped);
  EXPECT_EQ(clamped, 3);
  const Eigen::Vector3d u = (tube.b_W - tube.a_W).normalized();
  int n = 0;
  for (const auto& frame : lifted)
    for (const auto& p : frame) {
      if (p.frame_index >= 27) continue;
      const Eigen::Vector3d d = p.p_W - tube.a_W;
      EXPECT_LT((d - d.dot(u) * u).norm(), 0.25e-3) << "frame " << p.frame_index;
      ++n;
    }
  EXPECT_EQ(n, 27);

  // Ignoring the time offset moves the planes by 5 mm along the sweep: far off the axis.
  s.sweep.header.pose_time_offset_s = 0;
  const auto wrong = LiftDetections(s.sweep, dets);
  const Eigen::Vector3d d = wrong[10][0].p_W - tube.a_W;
  EXPECT_GT((d - d.dot(u) * u).norm(), 1e-3);
}

}  // namespace
}  // namespace bifurc
