#pragma once
/// @file
/// The probe pose as a smooth function of time from the recorded samples, for the calibration
/// solver, which evaluates poses between samples (image time + pose_time_offset_s) and
/// differentiates through them. Linear interpolation (pipeline/method/lifting.h) has a kink at every
/// sample and an error of a h^2 / 8 for an acceleration a and sample interval h; over an
/// accelerating calibration trajectory at 30 Hz that is tens of micrometres, all in one
/// direction, which would bias the estimated delay. Here: cubic Hermite (Catmull-Rom tangents
/// on non-uniform times) in translation and in the rotation's tangent space at the interval's
/// start, R(t) = R_k Exp(phi(t)); error O(h^3) (measured in tests/pipeline/calibration).

#include <Eigen/Geometry>
#include <vector>

namespace bifurc {

class PoseSpline {
 public:
  /// Times strictly increasing, at least two samples.
  PoseSpline(std::vector<double> times_s, std::vector<Eigen::Isometry3d> X_WP);

  /// The pose at t. Before the first or after the last sample the end pose is extrapolated
  /// with the end tangents (smooth), and `outside` (optional) is set.
  Eigen::Isometry3d At(double t_s, bool* outside = nullptr) const;

  /// Noise gain of the interpolated position at t: its variance for independent unit-variance
  /// noise on every sample's position (the sum of the squared weights of the samples it blends;
  /// 1 at a sample, about 0.64 half-way between uniform samples; 1 outside the span). Noisy
  /// poses look less noisy between samples than at them, which would pull a time offset towards
  /// half-frame shifts; the calibration solver weights its residuals by it (wire_calibration.h).
  double NoiseGain(double t_s) const;

  double start_s() const { return times_.front(); }
  double end_s() const { return times_.back(); }

 private:
  std::vector<double> times_;
  std::vector<Eigen::Vector3d> p_;
  std::vector<Eigen::Matrix3d> R_;
  std::vector<Eigen::Vector3d> v_;  ///< translation tangent at each sample
};

}  // namespace bifurc
