#pragma once
/// @file
/// Lifting detections to time-stamped 3D points in the robot base frame W (paper section
/// "Vessel Tracking", first step): p_W = X_WP(t + pose_time_offset) * X_PI * p_I with
/// p_I = (u * lateral, v * axial, 0). Probe poses are interpolated between recorded samples
/// (linear translation, slerp rotation) where image and pose times differ.

#include <Eigen/Geometry>
#include <vector>

#include "pipeline/method/detection.h"
#include "pipeline/core/recorded_sweep.h"

namespace bifurc {

/// Probe pose as a function of time from recorded samples (times strictly increasing).
class PoseInterpolator {
 public:
  PoseInterpolator(std::vector<double> times_s, std::vector<Eigen::Isometry3d> X_WP);
  /// X_WP at time t; outside the recorded span the end pose is held and `clamped` set.
  Eigen::Isometry3d At(double t_s, bool* clamped = nullptr) const;

 private:
  std::vector<double> times_s_;
  std::vector<Eigen::Isometry3d> X_WP_;
};

/// A detection lifted to W.
struct LiftedPoint {
  int frame_index = 0;     ///< index into the sweep's frames
  double time_s = 0;       ///< image time
  Eigen::Vector3d p_W;     ///< metres
  double depth_mm = 0;     ///< depth below the probe face (v * axial spacing)
  int detection_index = 0; ///< index into that frame's detections
};

/// Lifts every frame's detections. `frames_clamped` (optional) counts frames whose pose time
/// fell outside the recorded pose span.
std::vector<std::vector<LiftedPoint>> LiftDetections(
    const RecordedSweep& sweep, const std::vector<FrameDetections>& detections,
    int* frames_clamped = nullptr);

}  // namespace bifurc
