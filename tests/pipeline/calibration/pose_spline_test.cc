#include "pipeline/calibration/pose_spline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/core/pose.h"

namespace bifurc {
namespace {

// A smooth closed-form motion: translation on an accelerating arc, rotation about a tilted
// axis with a quadratic angle.
Eigen::Isometry3d Motion(double t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const double a = 0.8 * t + 0.6 * t * t;
  X.translation() = Eigen::Vector3d(0.05 * std::cos(a), 0.05 * std::sin(a), 0.02 * t * t);
  X.linear() = Eigen::AngleAxisd(0.3 * t + 0.4 * t * t, Eigen::Vector3d(1, 2, 0.5).normalized())
                   .toRotationMatrix();
  return X;
}

TEST(PoseSpline, ExactAtSamplesAndThirdOrderBetween) {
  // Samples at 30 Hz with one gap (a dropped frame).
  std::vector<double> t;
  std::vector<Eigen::Isometry3d> X;
  for (int k = 0; k <= 45; ++k) {
    if (k == 20) continue;
    t.push_back(k / 30.0);
    X.push_back(Motion(k / 30.0));
  }
  const PoseSpline spline(t, X);
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_LT((spline.At(t[k]).translation() - X[k].translation()).norm(), 1e-12);
    EXPECT_LT(RotationDistance(spline.At(t[k]), X[k]), 1e-9);
  }
  // Between samples (away from the ends): far below linear interpolation's a h^2 / 8; next to
  // the gap (its tangents span the gap) still no worse than linear.
  double worst_spline = 0, worst_linear = 0, worst_rot = 0, worst_rot_linear = 0;
  for (size_t k = 2; k + 3 < t.size(); ++k) {
    const double tm = 0.5 * (t[k] + t[k + 1]);
    const Eigen::Isometry3d truth = Motion(tm);
    const Eigen::Isometry3d lin = InterpolatePose(X[k], X[k + 1], 0.5);
    const double e_spline = (spline.At(tm).translation() - truth.translation()).norm();
    const double e_linear = (lin.translation() - truth.translation()).norm();
    const double r_spline = RotationDistance(spline.At(tm), truth),
                 r_linear = RotationDistance(lin, truth);
    if (std::abs(tm - 20 / 30.0) < 0.07) {
      EXPECT_LT(e_spline, e_linear) << "t " << tm;
      EXPECT_LT(r_spline, r_linear) << "t " << tm;
      continue;
    }
    worst_spline = std::max(worst_spline, e_spline);
    worst_linear = std::max(worst_linear, e_linear);
    worst_rot = std::max(worst_rot, r_spline);
    worst_rot_linear = std::max(worst_rot_linear, r_linear);
  }
  EXPECT_LT(worst_spline, 0.01 * worst_linear) << worst_spline << " vs linear " << worst_linear;
  EXPECT_LT(worst_spline, 2e-7);  // metres
  EXPECT_LT(worst_rot, 0.01 * worst_rot_linear) << worst_rot << " vs linear " << worst_rot_linear;
}

TEST(PoseSpline, ExtrapolatesSmoothlyAndFlagsOutside) {
  std::vector<double> t;
  std::vector<Eigen::Isometry3d> X;
  for (int k = 0; k < 10; ++k) {
    t.push_back(0.1 * k);
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    x.translation() = Eigen::Vector3d(0.01 * k, 0, 0);  // 0.1 m/s
    X.push_back(x);
  }
  const PoseSpline spline(t, X);
  bool outside = false;
  EXPECT_NEAR(spline.At(-0.05, &outside).translation().x(), -0.005, 1e-12);
  EXPECT_TRUE(outside);
  EXPECT_NEAR(spline.At(0.95, &outside).translation().x(), 0.095, 1e-12);
  EXPECT_TRUE(outside);
  EXPECT_NEAR(spline.At(0.45, &outside).translation().x(), 0.045, 1e-12);
  EXPECT_FALSE(outside);
}

}  // namespace
}  // namespace bifurc

namespace bifurc {
namespace {

// The noise gain is the sum of the squared weights the interpolation gives the samples: measured
// here by moving each sample by 1 mm and seeing how far the interpolated position moves.
TEST(PoseSpline, NoiseGainIsTheSumOfTheSquaredSampleWeights) {
  std::vector<double> t;
  std::vector<Eigen::Isometry3d> X;
  for (int k = 0; k < 8; ++k) {
    t.push_back(0.1 * k + (k == 4 ? 0.03 : 0));  // one uneven interval
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    x.translation() = Eigen::Vector3d(0.01 * k * k, 0, 0);
    X.push_back(x);
  }
  const PoseSpline spline(t, X);
  EXPECT_NEAR(spline.NoiseGain(0.2), 1, 1e-12);
  EXPECT_NEAR(spline.NoiseGain(0.15), 164.0 / 256, 1e-12);  // half-way, uniform: (-1, 9, 9, -1) / 16
  EXPECT_EQ(spline.NoiseGain(-1), 1);
  for (const double at : {0.05, 0.25, 0.37, 0.41, 0.66}) {
    double gain = 0;
    for (size_t j = 0; j < X.size(); ++j) {
      std::vector<Eigen::Isometry3d> moved = X;
      moved[j].translation().y() += 1e-3;
      const double w = (PoseSpline(t, moved).At(at).translation().y() - spline.At(at).translation().y()) / 1e-3;
      gain += w * w;
    }
    EXPECT_NEAR(spline.NoiseGain(at), gain, 1e-9) << at;
  }
}

}  // namespace
}  // namespace bifurc
