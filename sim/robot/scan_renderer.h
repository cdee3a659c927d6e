#pragma once
/// @file
/// Headless rendering of the simulated scan through OSMesa (software GL, no display). This is
/// the only part of sim/robot that touches GL; it lives in the separate library
/// bifurc::sim_render, which only the CLI and its own test link (never together with EGL or
/// GLFW: MuJoCo 2.2.2's GL loader then fails).

#include <Eigen/Geometry>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "sim/robot/robot_config.h"
#include "sim/robot/scan_simulator.h"

namespace bifurc {

/// A MuJoCo free camera: looks at `lookat_W` from `distance_m`, turned by azimuth (about z_W,
/// from x_W) and elevation (negative: looking down), vertical field of view fovy_deg.
struct RenderCamera {
  Eigen::Vector3d lookat_W = Eigen::Vector3d::Zero();
  double distance_m = 1;
  double azimuth_deg = 90;
  double elevation_deg = -30;
  double fovy_deg = 45;
};

/// The camera of a RenderConfig (its target is given in L; X_WL places it in W).
RenderCamera CameraFromConfig(const RenderConfig& config, const Eigen::Isometry3d& X_WL);

/// Pixel (column, row from the top) where the camera images the point p_W, for an image of
/// width x height pixels; the ideal pinhole of the camera above (for tests and overlays).
Eigen::Vector2d ProjectToPixel(const RenderCamera& camera, int width_px, int height_px,
                               const Eigen::Vector3d& p_W);

/// Offscreen renderer of one scene. Not copyable; one GL context per instance, made current on
/// every Render call (single thread).
class ScanRenderer {
 public:
  /// Compiles `mjcf` (from BuildScanSceneMjcf, whose SceneOptions must allow this size) and
  /// creates an OSMesa context of width x height pixels.
  /// @throws std::runtime_error if the scene does not compile or OSMesa/GL setup fails.
  ScanRenderer(const std::string& mjcf, int width_px, int height_px);
  ~ScanRenderer();
  ScanRenderer(const ScanRenderer&) = delete;
  ScanRenderer& operator=(const ScanRenderer&) = delete;

  /// Renders the scene at `state` (joint angles, leg pose): a CV_8UC3 BGR image, rows top-down.
  /// `show_robot` false hides the arm and probe (geom group 1).
  cv::Mat Render(const ScanStateSample& state, const RenderCamera& camera, bool show_robot = true);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bifurc
