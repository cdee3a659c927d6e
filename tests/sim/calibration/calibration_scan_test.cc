#include "pipeline/core/small_helpers.h"
#include "sim/calibration/calibration_scan.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/core/check.h"
#include "pipeline/core/pose.h"
#include "sim/calibration/wire_phantom.h"
#include "sim/robot/scan_scene.h"

namespace bifurc {
namespace {

using internal::kDeg;

ScanOptions Options() {
  ScanOptions o;
  o.image = ScanImageConfig{};
  return o;
}

// The face frame S of an image pose: I shifted back by half the image width.
Eigen::Isometry3d FaceOf(const Eigen::Isometry3d& X_WI, const ScanImageConfig& image) {
  return X_WI *
         Eigen::Translation3d(0.5 * (image.width_px - 1) * image.lateral_spacing_mm() * 1e-3, 0, 0);
}

class CalibrationScanTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    result_ = new ScanResult(SimulateCalibrationScan(RobotConfig{}, CalibrationSectionConfig{},
                                                     ScanConfig{}, 3, Options()));
  }
  static void TearDownTestSuite() { delete result_; }
  static ScanResult* result_;
};
ScanResult* CalibrationScanTest::result_ = nullptr;

// The face reaches every segment's end pose (start + offset in T, start orientation turned by
// the rotation vector) at the segment's end time, within 0.5 mm and 0.2 deg.
TEST_F(CalibrationScanTest, FaceFollowsTheSegments) {
  const CalibrationSectionConfig cal;
  const ScanResult& r = *result_;
  const Eigen::Isometry3d X_WT = TankPoseInBase(cal.phantom);
  Eigen::Matrix3d R_TS0;
  R_TS0.col(0) = Eigen::Vector3d::UnitX();
  R_TS0.col(1) = -Eigen::Vector3d::UnitZ();
  R_TS0.col(2) = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d start(cal.trajectory.start_in_T_mm[0], cal.trajectory.start_in_T_mm[1],
                              cal.trajectory.start_in_T_mm[2]);
  double t = 0;
  int checked = 0;
  for (const TrajectorySegmentConfig& s : cal.trajectory.segments) {
    t += s.duration_s;  // every default duration is a whole number of 1/30 s frames
    const int k = static_cast<int>(std::lround(t * 30));
    ASSERT_LT(k, static_cast<int>(r.frames.size()));
    const Eigen::Isometry3d X_TS =
        X_WT.inverse() * FaceOf(r.frames[k].X_WI_true, ScanImageConfig{});
    const Eigen::Vector3d p_expected =
        start + Eigen::Vector3d(s.offset_mm[0], s.offset_mm[1], s.offset_mm[2]);
    EXPECT_LT((X_TS.translation() * 1e3 - p_expected).norm(), 0.5) << "segment end " << checked;
    const Eigen::Vector3d rv(s.rotation_deg[0], s.rotation_deg[1], s.rotation_deg[2]);
    Eigen::Matrix3d R = R_TS0;
    if (rv.norm() > 0)
      R = R_TS0 * Eigen::AngleAxisd(rv.norm() * kDeg, rv.normalized()).toRotationMatrix();
    EXPECT_LT(Eigen::AngleAxisd(R.transpose() * X_TS.linear()).angle() / kDeg, 0.2)
        << "segment end " << checked;
    ++checked;
  }
  // Images every 1/30 s from the first segment to the last.
  EXPECT_EQ(r.frames.size(), static_cast<size_t>(std::lround(t * 30)) + 1);
  for (size_t k = 1; k < r.frames.size(); ++k)
    EXPECT_NEAR(r.frames[k].image_time_s - r.frames[k - 1].image_time_s, 1 / 30.0, 1e-9);
  EXPECT_LT(r.stats.max_tracking_error_mm, 0.5);
}

// Without faults the reported flange pose (DH forward kinematics) times the assumed X_PI is the
// true image pose (the MuJoCo model), within the model agreement.
TEST_F(CalibrationScanTest, WithoutFaultsReportedAndTruePosesAgree) {
  const ScanResult& r = *result_;
  const Eigen::Isometry3d X_PI = r.header.X_PI.ToPose();
  for (const ScanFrame& f : r.frames) {
    const Eigen::Isometry3d X_WI = f.X_WP_reported * X_PI;
    EXPECT_LT((X_WI.translation() - f.X_WI_true.translation()).norm(), 0.1e-3) << f.frame;
    EXPECT_LT(RotationDistance(X_WI, f.X_WI_true), 0.05 * kDeg) << f.frame;
    EXPECT_DOUBLE_EQ(f.pose_time_s, f.image_time_s);
  }
}

// The faults act as configured: the true X_PI is the assumed one times the error, the pose is
// sampled `pose_delay_ms` after the image.
TEST_F(CalibrationScanTest, FaultsAreTheConfiguredOnes) {
  ScanConfig scan;
  scan.faults.calibration_translation_mm = {2, -1, 3};
  scan.faults.calibration_rotation_deg = {1, 2, -2};
  scan.faults.pose_delay_ms = 40;
  CalibrationSectionConfig cal;
  cal.trajectory.segments = {{{0, 10, 0}, {0, 0, 0}, 0.5, SegmentProfile::kSmooth, true}};
  const ScanResult r = SimulateCalibrationScan(RobotConfig{}, cal, scan, 3, Options());
  const Eigen::Isometry3d X_PI_assumed = r.header.X_PI.ToPose();
  Eigen::Isometry3d X_err = Eigen::Isometry3d::Identity();
  X_err.translation() = Eigen::Vector3d(2, -1, 3) * 1e-3;
  X_err.linear() =
      Eigen::AngleAxisd(3 * kDeg, Eigen::Vector3d(1, 2, -2).normalized()).toRotationMatrix();
  const Eigen::Isometry3d expected = X_PI_assumed * X_err;
  EXPECT_LT((r.X_PI_true.translation() - expected.translation()).norm(), 1e-12);
  EXPECT_LT(RotationDistance(r.X_PI_true, expected), 1e-12);
  for (const ScanFrame& f : r.frames) EXPECT_NEAR(f.pose_time_s - f.image_time_s, 0.040, 1e-12);
  // The reported pose of a frame is the true pose 40 ms later: moving, so not the image's.
  double moved = 0;
  for (const ScanFrame& f : r.frames)
    moved = std::max(
        moved, ((f.X_WP_reported * r.X_PI_true).translation() - f.X_WI_true.translation()).norm());
  EXPECT_GT(moved, 0.5e-3);
}

TEST(CalibrationScan, UnreachableSegmentNamesItAndThePose) {
  CalibrationSectionConfig cal;
  cal.trajectory.segments = {{{0, 0, 0}, {0, 0, 0}, 0.5, SegmentProfile::kSmooth, true},
                             {{0, 400, 0}, {0, 0, 0}, 1.0, SegmentProfile::kSmooth, true}};
  try {
    SimulateCalibrationScan(RobotConfig{}, cal, ScanConfig{}, 3, Options());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("calibration.trajectory: the UR3e cannot reach the segments[1] pose: face "
                      "centre at p_W = ",
                      0),
              0u)
        << m;
    EXPECT_NE(m.find("p_T = "), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace bifurc
