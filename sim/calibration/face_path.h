#pragma once
/// @file
/// The transducer face's path over the wire phantom that `calibration.trajectory` describes
/// (docs/calibration.md, "The trajectory"): from the start pose, one segment after the other,
/// each a smooth (quintic rest-to-rest) or linear move of the face centre to `start + offset_mm`
/// (in T) and of its orientation to the start orientation turned by `rotation_deg`. The robot's
/// calibration scan servos the UR3e along it (calibration_scan.h); a freehand recording is a hand
/// moving the probe along it (freehand_calibration.h).
///
/// The start face frame S0 looks down: y_S = -z_T (the beam), x_S = x_T (lateral), z_S = y_T
/// (elevation).

#include <Eigen/Geometry>
#include <vector>

#include "sim/calibration/calibration_config.h"

namespace bifurc {

/// A face pose with its velocity, in the frame the path was built in.
struct FacePose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();       ///< face centre (m)
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();   ///< face frame S
  Eigen::Vector3d v = Eigen::Vector3d::Zero();       ///< m/s
  Eigen::Vector3d w = Eigen::Vector3d::Zero();       ///< angular velocity (rad/s)
  int segment = -1;                                  ///< -1 before the first segment or after the last
};

/// The segments of a trajectory as a function of time.
class FacePath {
 public:
  /// `X_WT` places the tank in the frame the poses are wanted in; the first segment starts at
  /// `t0_s`. `segments` replaces the trajectory's own when not null (a validation recording's).
  FacePath(const CalibrationTrajectoryConfig& trajectory, const Eigen::Isometry3d& X_WT, double t0_s,
           const std::vector<TrajectorySegmentConfig>* segments = nullptr);

  /// The pose at t: the start pose before t0, the last segment's end after it.
  FacePose At(double t_s) const;

  const FacePose& start() const { return start_; }
  double t0_s() const { return seg_start_.empty() ? 0 : seg_start_.front(); }
  double end_s() const { return end_s_; }
  /// [start, end) of segment i (s), and whether it records images.
  double SegmentStart(int i) const { return seg_start_[i]; }
  double SegmentDuration(int i) const { return seg_duration_[i]; }
  bool Records(int i) const { return record_[i]; }
  int segments() const { return static_cast<int>(ends_.size()); }

 private:
  FacePose start_;
  std::vector<FacePose> ends_;
  std::vector<SegmentProfile> profiles_;
  std::vector<double> seg_start_, seg_duration_;
  std::vector<bool> record_;
  double end_s_ = 0;
};

/// The start face frame S0's rotation in T.
Eigen::Matrix3d StartFaceRotation();

}  // namespace bifurc
