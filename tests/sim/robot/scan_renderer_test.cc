#include "pipeline/core/small_helpers.h"
#include "sim/robot/scan_renderer.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/robot/scan_scene.h"
#include "sim/robot/ur3e_kinematics.h"

namespace bifurc {
namespace {

using internal::kPi;

// Done-means: a rendered frame differs from the empty-scene render where the arm is. "Where the
// arm is" comes from the DH chain (closed-form joint positions of the home pose) projected by
// the pinhole camera, not from the renderer.
TEST(ScanRendererTest, ArmAppearsWhereDhKinematicsPutsIt) {
  const int w = 320, h = 240;
  RobotConfig robot;
  SceneOptions scene;
  scene.leg_alpha = 0.35;
  scene.offscreen_width_px = w;
  scene.offscreen_height_px = h;
  ScanRenderer renderer(BuildScanSceneMjcf(robot, scene), w, h);
  const Eigen::Isometry3d X_WL = LegPoseInBase(robot.leg);
  const RenderCamera camera = CameraFromConfig(RenderConfig{}, X_WL);

  ScanStateSample state;
  const double r = kPi / 2;
  state.q_rad = {0, -r, r, -r, -r, 0};
  state.X_WL = X_WL;
  const cv::Mat with_arm = renderer.Render(state, camera, true);
  const cv::Mat empty = renderer.Render(state, camera, false);
  ASSERT_EQ(with_arm.size(), cv::Size(w, h));
  ASSERT_EQ(with_arm.type(), CV_8UC3);
  EXPECT_GT(cv::mean(empty)[0] + cv::mean(empty)[1] + cv::mean(empty)[2], 30.0);  // not black

  cv::Mat diff;
  cv::absdiff(with_arm, empty, diff);
  cv::Mat changed;
  cv::cvtColor(diff, changed, cv::COLOR_BGR2GRAY);
  changed = changed > 12;
  const double changed_fraction = cv::countNonZero(changed) / double(w * h);
  EXPECT_GT(changed_fraction, 0.002);
  EXPECT_LT(changed_fraction, 0.5);

  // Points on the arm at home [0, -90, 90, -90, -90, 0] deg: shoulder (0, 0, d1), elbow raised
  // by -a2 (upper arm vertical), the flange (DH FK) and the probe middle.
  const auto& j = Ur3eJoints();
  const Eigen::Isometry3d X_WF = Ur3eForwardKinematics(state.q_rad);
  const std::vector<Eigen::Vector3d> points = {
      {0, -0.06, j[0].dh.d_m},
      {0, -0.06, j[0].dh.d_m - j[1].dh.a_m},
      X_WF.translation(),
      X_WF * Eigen::Vector3d(0, 0, 0.075)};
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector2d px = ProjectToPixel(camera, w, h, p);
    ASSERT_TRUE(px.x() >= 4 && px.x() < w - 4 && px.y() >= 4 && px.y() < h - 4)
        << "point " << p.transpose() << " projects outside: " << px.transpose();
    const cv::Rect window(int(px.x()) - 3, int(px.y()) - 3, 7, 7);
    EXPECT_GT(cv::countNonZero(changed(window)), 0)
        << "no change near the arm point " << p.transpose() << " at pixel " << px.transpose();
  }
}

// A vessel mesh inside the translucent leg shows through it: rendering the same scene with and
// without a leg mesh differs where the mesh's centreline projects (pinhole camera, X_WL).
TEST(ScanRendererTest, VesselMeshShowsThroughTheTranslucentLeg) {
  const int w = 320, h = 240;
  RobotConfig robot;
  // A square tube (8 x 8 mm cross-section, 80 mm long along y_L) 15 mm below the skin.
  LegVisualMesh tube;
  tube.name = "test_vessel";
  const double a = 0.004, z = -0.015;
  for (double y : {0.0, 0.08})
    for (auto [dx, dz] : {std::pair{-a, -a}, {a, -a}, {a, a}, {-a, a}})
      tube.vertices_L_m.emplace_back(dx, y, z + dz);
  tube.faces = {{0, 1, 2}, {0, 2, 3}, {4, 6, 5}, {4, 7, 6}, {0, 4, 5}, {0, 5, 1},
                {1, 5, 6}, {1, 6, 2}, {2, 6, 7}, {2, 7, 3}, {3, 7, 4}, {3, 4, 0}};
  tube.rgba = {0.85, 0.1, 0.1, 1};
  auto render = [&](bool with_vessel) {
    SceneOptions scene;
    scene.leg_alpha = 0.35;
    scene.offscreen_width_px = w;
    scene.offscreen_height_px = h;
    if (with_vessel) scene.leg_meshes.push_back(tube);
    ScanRenderer renderer(BuildScanSceneMjcf(robot, scene), w, h);
    const Eigen::Isometry3d X_WL = LegPoseInBase(robot.leg);
    ScanStateSample state;
    state.q_rad = {0, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0};
    state.X_WL = X_WL;
    return renderer.Render(state, CameraFromConfig(RenderConfig{}, X_WL), false);
  };
  const cv::Mat with = render(true), without = render(false);
  cv::Mat diff, changed;
  cv::absdiff(with, without, diff);
  cv::cvtColor(diff, changed, cv::COLOR_BGR2GRAY);
  // Offscreen rendering is deterministic, so any difference above a few grey levels is the
  // vessel; through a 35 % opaque leg in this dim scene it is faint (about 11 levels).
  changed = changed > 5;
  const Eigen::Isometry3d X_WL = LegPoseInBase(robot.leg);
  const RenderCamera camera = CameraFromConfig(RenderConfig{}, X_WL);
  for (double y : {0.02, 0.04, 0.06}) {
    const Eigen::Vector2d px = ProjectToPixel(camera, w, h, X_WL * Eigen::Vector3d(0, y, z));
    ASSERT_TRUE(px.x() >= 4 && px.x() < w - 4 && px.y() >= 4 && px.y() < h - 4) << px.transpose();
    const cv::Rect window(int(px.x()) - 2, int(px.y()) - 2, 5, 5);
    EXPECT_GT(cv::countNonZero(changed(window)), 0)
        << "vessel not visible at y_L = " << y << " pixel " << px.transpose();
  }
  // Far from the vessel (the table corner region is unchanged).
  EXPECT_LT(cv::countNonZero(changed) / double(w * h), 0.1);
}

}  // namespace
}  // namespace bifurc
