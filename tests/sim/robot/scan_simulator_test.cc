#include "pipeline/core/small_helpers.h"
#include "sim/robot/scan_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "pipeline/core/check.h"
#include "pipeline/core/pose.h"

namespace bifurc {
namespace {

using internal::kDeg;
using internal::kPi;

// The expected face orientation of a default sweep, from frame L's definition alone: x_S lateral
// (= x_L), y_S into the skin (= -z_L), z_S along the sweep (= y_L).
Eigen::Matrix3d ExpectedFaceRotation(const RobotConfig& robot) {
  Eigen::Matrix3d R_LS;
  R_LS << 1, 0, 0,  //
      0, 0, 1,      //
      0, -1, 0;
  return LegPoseInBase(robot.leg).linear() * R_LS;
}

ScanConfig ShortScan() {
  ScanConfig scan;
  scan.length_mm = 40;
  scan.approach_height_mm = 15;
  scan.lift_height_mm = 10;
  scan.approach_time_s = 0.6;
  return scan;
}

class ScanSimulatorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    default_ = new ScanResult(SimulateScan(RobotConfig{}, ScanConfig{}, 7));
    short_ = new ScanResult(SimulateScan(RobotConfig{}, ShortScan(), 7));
  }
  static void TearDownTestSuite() {
    delete default_;
    delete short_;
  }
  static ScanResult WithFaults(const ScanFaultsConfig& faults) {
    ScanConfig scan = ShortScan();
    scan.faults = faults;
    return SimulateScan(RobotConfig{}, scan, 7);
  }
  static ScanResult* default_;
  static ScanResult* short_;
};
ScanResult* ScanSimulatorTest::default_ = nullptr;
ScanResult* ScanSimulatorTest::short_ = nullptr;

// Done-means: from the reported poses of a default sweep, speed 0.05 m/s within 2 %, frame
// interval 1/30 s, orientation held within 1 deg, contact kept throughout.
TEST_F(ScanSimulatorTest, DefaultSweepFromReportedPoses) {
  const RobotConfig robot;
  const ScanResult& r = *default_;
  const RecordedSweep sweep = ToRecordedSweep(r, "unused");
  ASSERT_EQ(sweep.frames.size(), 73u);  // 120 mm at 50 mm/s and 30 Hz: 2.4 s, 73 images
  const Eigen::Vector3d dir_W = LegPoseInBase(robot.leg).linear() * Eigen::Vector3d::UnitY();
  const Eigen::Matrix3d R_WF_expected =
      ExpectedFaceRotation(robot) * FaceSiteInFlange(robot.probe).linear().transpose();
  for (size_t k = 0; k < sweep.frames.size(); ++k) {
    const SweepFrame& f = sweep.frames[k];
    EXPECT_EQ(f.frame, static_cast<int>(k));
    EXPECT_LT(Eigen::AngleAxisd(f.X_WP.linear().transpose() * R_WF_expected).angle(), 1 * kDeg)
        << "frame " << k;
    EXPECT_GT(r.frames[k].contact_force_n, 0.0) << "frame " << k;
    EXPECT_GT(r.frames[k].face_depth_mm, 0.0) << "frame " << k;
    if (k == 0) continue;
    const SweepFrame& prev = sweep.frames[k - 1];
    const double dt = f.time_s - prev.time_s;
    EXPECT_NEAR(dt, 1.0 / 30, 1e-9);
    const Eigen::Vector3d dp = f.X_WP.translation() - prev.X_WP.translation();
    EXPECT_NEAR(dp.dot(dir_W) / dt, 0.05, 0.02 * 0.05) << "frame " << k;
    EXPECT_LT((dp - dp.dot(dir_W) * dir_W).norm(), 0.05e-3) << "off-axis motion, frame " << k;
  }
  // The first image is at the start point (on the skin, at the commanded depth).
  const Eigen::Isometry3d X_LS = LegPoseInBase(robot.leg).inverse() * sweep.frames[0].X_WP *
                                 FaceSiteInFlange(robot.probe);
  EXPECT_NEAR(X_LS.translation().x(), 0, 0.5e-3);
  EXPECT_NEAR(X_LS.translation().y(), 0, 0.5e-3);
  EXPECT_NEAR(X_LS.translation().z(), -3e-3, 0.5e-3);
  EXPECT_LT(r.stats.max_orientation_error_deg, 1.0);
}

// Without faults the reported pose times the assumed calibration is the true image pose.
TEST_F(ScanSimulatorTest, NoFaultsReportedEqualsTrue) {
  const ScanResult& r = *short_;
  const Eigen::Isometry3d X_PI = r.header.X_PI.ToPose();
  for (const ScanFrame& f : r.frames) {
    EXPECT_FALSE(f.dropped);
    EXPECT_DOUBLE_EQ(f.pose_time_s, f.image_time_s);
    EXPECT_TRUE((f.X_WP_reported * X_PI).isApprox(f.X_WI_true, 1e-9));
    EXPECT_TRUE(f.X_WL_true.isApprox(r.X_WL_nominal, 1e-12));
  }
  EXPECT_EQ(TrueImagePoseRows(r).size(), r.frames.size());
  EXPECT_EQ(r.header.image_width_px, 256);
  EXPECT_NEAR(r.header.pixel_spacing_mm[0], 38.0 / 256, 1e-12);
  EXPECT_NEAR(r.header.pixel_spacing_mm[1], 50.0 / 256, 1e-12);
}

TEST_F(ScanSimulatorTest, CalibrationErrorChangesOnlyTheTruePose) {
  ScanFaultsConfig faults;
  faults.calibration_translation_mm = {1.5, -2.0, 0.5};
  faults.calibration_rotation_deg = {0, 0, 2.0};
  const ScanResult r = WithFaults(faults);
  const Eigen::Isometry3d X_PI = r.header.X_PI.ToPose();
  EXPECT_TRUE(X_PI.isApprox(short_->header.X_PI.ToPose(), 1e-12));
  ASSERT_EQ(r.frames.size(), short_->frames.size());
  for (size_t k = 0; k < r.frames.size(); ++k) {
    EXPECT_TRUE(r.frames[k].X_WP_reported.isApprox(short_->frames[k].X_WP_reported, 1e-12));
    // Assumed image pose -> true image pose is exactly the configured error.
    const Eigen::Isometry3d E = (r.frames[k].X_WP_reported * X_PI).inverse() * r.frames[k].X_WI_true;
    EXPECT_NEAR(E.translation().norm() * 1e3, std::sqrt(1.5 * 1.5 + 4 + 0.25), 1e-6);
    EXPECT_TRUE(E.translation().isApprox(Eigen::Vector3d(1.5e-3, -2e-3, 0.5e-3), 1e-6));
    const Eigen::AngleAxisd aa(E.linear());
    EXPECT_NEAR(aa.angle(), 2 * kDeg, 1e-9);
    EXPECT_NEAR(std::abs(aa.axis().z()), 1, 1e-9);
  }
}

TEST_F(ScanSimulatorTest, PoseDelayShiftsReportedPosesAlongTheSweep) {
  ScanFaultsConfig faults;
  faults.pose_delay_ms = 20;
  const ScanResult r = WithFaults(faults);
  const Eigen::Vector3d dir_W = r.X_WL_nominal.linear() * Eigen::Vector3d::UnitY();
  for (size_t k = 0; k < r.frames.size(); ++k) {
    const ScanFrame& f = r.frames[k];
    const ScanFrame& base = short_->frames[k];
    EXPECT_NEAR(f.pose_time_s - f.image_time_s, 0.020, 1e-12);
    const Eigen::Vector3d dp = f.X_WP_reported.translation() - base.X_WP_reported.translation();
    EXPECT_NEAR(dp.dot(dir_W), 0.05 * 0.020, 0.02 * 1e-3) << "frame " << k;
    EXPECT_LT(RotationDistance(f.X_WP_reported, base.X_WP_reported), 0.01 * kDeg);
    EXPECT_TRUE(f.X_WI_true.isApprox(base.X_WI_true, 1e-12));
  }
}

TEST_F(ScanSimulatorTest, PoseJitterIsItsConfiguredSpread) {
  ScanFaultsConfig faults;
  faults.pose_jitter_ms = 5;
  const ScanResult r = WithFaults(faults);
  const Eigen::Vector3d dir_W = r.X_WL_nominal.linear() * Eigen::Vector3d::UnitY();
  double sum2 = 0;
  for (size_t k = 0; k < r.frames.size(); ++k) {
    const ScanFrame& f = r.frames[k];
    const double lag = f.pose_time_s - f.image_time_s;
    sum2 += lag * lag;
    const Eigen::Vector3d dp =
        f.X_WP_reported.translation() - short_->frames[k].X_WP_reported.translation();
    EXPECT_NEAR(dp.dot(dir_W), 0.05 * lag, 0.02e-3) << "frame " << k;
  }
  const double sd_ms = std::sqrt(sum2 / r.frames.size()) * 1e3;
  EXPECT_NEAR(sd_ms, 5, 1.5);  // 25 samples: the sample sd is within 30 % with high probability
}

TEST_F(ScanSimulatorTest, EncoderNoiseIsItsConfiguredSpreadThroughDhFk) {
  ScanFaultsConfig faults;
  faults.encoder_noise_deg = 0.05;
  const ScanResult r = WithFaults(faults);
  double sum2 = 0;
  int n = 0;
  for (size_t k = 0; k < r.frames.size(); ++k) {
    const ScanFrame& f = r.frames[k];
    for (int j = 0; j < 6; ++j) {
      EXPECT_DOUBLE_EQ(f.q_true_rad[j], short_->frames[k].q_true_rad[j]);
      const double e = (f.q_measured_rad[j] - f.q_true_rad[j]) / kDeg;
      sum2 += e * e;
      ++n;
    }
    EXPECT_TRUE(f.X_WP_reported.isApprox(Ur3eForwardKinematics(f.q_measured_rad), 1e-12));
    EXPECT_TRUE(f.X_WI_true.isApprox(short_->frames[k].X_WI_true, 1e-12));
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.05, 0.01);  // 150 samples
}

TEST_F(ScanSimulatorTest, PeriodicSubjectMotionMovesOnlyTheLeg) {
  ScanFaultsConfig faults;
  faults.subject_motion = SubjectMotion::kPeriodic;
  faults.motion_direction_in_L = {1, 0, 0};
  faults.amplitude_mm = 2;
  faults.period_s = 0.5;
  const ScanResult r = WithFaults(faults);
  for (size_t k = 0; k < r.frames.size(); ++k) {
    const ScanFrame& f = r.frames[k];
    const double expected_mm = 2 * std::sin(2 * kPi * (k / 30.0) / 0.5);
    const Eigen::Vector3d d_L =
        r.X_WL_nominal.inverse() * f.X_WL_true.translation();  // displacement in L
    EXPECT_NEAR(d_L.x() * 1e3, expected_mm, 1e-9);
    EXPECT_NEAR(d_L.y(), 0, 1e-12);
    EXPECT_NEAR(d_L.z(), 0, 1e-12);
    // The robot does not know: reported poses stay (friction drag well under 0.1 mm).
    EXPECT_LT((f.X_WP_reported.translation() - short_->frames[k].X_WP_reported.translation()).norm(),
              0.1e-3);
    EXPECT_GT(f.contact_force_n, 0);
  }
}

TEST_F(ScanSimulatorTest, DroppedFramesAreAbsentAndTheRestUnchanged) {
  ScanFaultsConfig faults;
  faults.drop_probability = 0.3;
  const ScanResult r = WithFaults(faults);
  const RecordedSweep sweep = ToRecordedSweep(r, "unused");
  const auto truth = TrueImagePoseRows(r);
  int dropped = 0;
  for (const ScanFrame& f : r.frames) dropped += f.dropped;
  EXPECT_GT(dropped, 0);
  EXPECT_LT(dropped, static_cast<int>(r.frames.size()));
  ASSERT_EQ(sweep.frames.size(), r.frames.size() - dropped);
  ASSERT_EQ(truth.size(), sweep.frames.size());
  for (size_t i = 0; i < sweep.frames.size(); ++i) {
    const int k = sweep.frames[i].frame;
    EXPECT_FALSE(r.frames[k].dropped);
    EXPECT_TRUE(sweep.frames[i].X_WP.isApprox(short_->frames[k].X_WP_reported, 1e-12));
    EXPECT_DOUBLE_EQ(sweep.frames[i].time_s, short_->frames[k].image_time_s);
    EXPECT_EQ(truth[i].frame, k);
  }
}

TEST_F(ScanSimulatorTest, SameSeedSameResult) {
  ScanFaultsConfig faults;
  faults.pose_jitter_ms = 3;
  faults.encoder_noise_deg = 0.02;
  faults.drop_probability = 0.1;
  const ScanResult a = WithFaults(faults), b = WithFaults(faults);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t k = 0; k < a.frames.size(); ++k) {
    EXPECT_EQ(a.frames[k].dropped, b.frames[k].dropped);
    EXPECT_TRUE(a.frames[k].X_WP_reported.isApprox(b.frames[k].X_WP_reported, 0));
  }
}

// L 900 mm from the base; the approach pose is 15 mm above the lead-in start, 7.5 mm (half the
// 0.3 s smooth ramp at 50 mm/s) before the start along y_L = +x_W (yaw -90 deg).
// scan.press_depth_mm: the face goes d (1 - cos(2 pi tau / P)) / 2 deeper (tau from the first
// image) and the contact force swings with it; without it both stay put. The force follows the
// press loosely (the servo against the soft skin contact, solref 0.2 s): measured 0 to 19 N over
// this swing, against 4.67-4.72 N without it.
TEST_F(ScanSimulatorTest, PressAndReleaseSwingsTheFaceDepthAndTheContactForce) {
  ScanConfig scan = ShortScan();
  scan.press_depth_mm = 3;
  scan.press_period_s = 0.8;  // one swing over the 0.8 s sweep
  const ScanResult pressed = SimulateScan(RobotConfig{}, scan, 7);
  const ScanResult& still = *short_;
  ASSERT_EQ(pressed.frames.size(), still.frames.size());
  double f_lo = 1e9, f_hi = 0, still_lo = 1e9, still_hi = 0;
  for (size_t k = 0; k < pressed.frames.size(); ++k) {
    const double tau = pressed.frames[k].image_time_s - pressed.frames[0].image_time_s;
    const double extra = 3 * 0.5 * (1 - std::cos(2 * M_PI * tau / 0.8));
    // The servo follows the press within 1 mm (measured: up to 0.74 mm past it at the peak).
    EXPECT_NEAR(pressed.frames[k].face_depth_mm - still.frames[k].face_depth_mm, extra, 1.0) << "frame " << k;
    f_lo = std::min(f_lo, pressed.frames[k].contact_force_n);
    f_hi = std::max(f_hi, pressed.frames[k].contact_force_n);
    still_lo = std::min(still_lo, still.frames[k].contact_force_n);
    still_hi = std::max(still_hi, still.frames[k].contact_force_n);
  }
  std::printf("press: force %.2f..%.2f N, still %.2f..%.2f N\n", f_lo, f_hi, still_lo, still_hi);
  EXPECT_GT(f_hi - f_lo, 4.0);
  EXPECT_LT(still_hi - still_lo, 1.0);
  EXPECT_GT(f_hi, still_hi + 3.0);
}

TEST(ScanSimulatorErrorsTest, UnreachableTargetNamesThePose) {
  RobotConfig robot;
  robot.leg.origin_in_base_mm = {-900, 0, 0};
  try {
    SimulateScan(robot, ShortScan(), 1);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "scan: the UR3e cannot reach the approach (above the start) pose: face centre "
                  "at p_W = (-907.5, 0.0, 15.0) mm, p_L = (0.0, -7.5, 15.0) mm (IK residual ",
                  0),
              0u)
        << e.what();
  }
}

TEST(ScanSimulatorErrorsTest, LeavingTheSkinIsAnError) {
  ScanConfig scan = ShortScan();
  scan.direction_in_L = {1, 0, 0};  // lateral: off the leg's edge at x_L = 100 mm
  scan.length_mm = 130;
  try {
    SimulateScan(RobotConfig{}, scan, 1);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("scan: the probe left skin contact at t = ", 0), 0u)
        << e.what();
  }
}

TEST(ScanSimulatorErrorsTest, FrameRateMustDivideThePhysicsRate) {
  ScanConfig scan = ShortScan();
  scan.frame_rate_hz = 35;
  try {
    SimulateScan(RobotConfig{}, scan, 1);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "robot.physics_rate_hz: must be a multiple of scan.frame_rate_hz (got 600 and "
                 "35.000000)");
  }
}

}  // namespace
}  // namespace bifurc
