// The UR3e at the needle's insertion pose: reached poses against the DH chain, unreachable and
// limit-bound poses refused, the guide's contact with the leg against its hand-computed depth,
// and the start state against a simulated sweep's last joints.
#include "pipeline/core/small_helpers.h"
#include "sim/robot/insertion_reach.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/robot/scan_scene.h"
#include "sim/robot/scan_simulator.h"
#include "sim/robot/ur3e_kinematics.h"

namespace bifurc {
namespace {

using internal::kPi;

double ReachAngleDeg(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return Eigen::AngleAxisd(A.transpose() * B).angle() * 180 / kPi;
}

// An insertion like the default sweep's (docs/robot.md): the face on the skin 3 mm deep at
// p_L = (0, 60, -3) mm, x_S = x_L, y_S = -z_L, z_S = +y_L (the sweep's direction, caudal); a
// retrograde out-of-plane needle at 45 deg to a target 20 mm below the face, entering 20 mm
// caudal of the image plane on the face plane.
InsertionReachInput SweepLikeInsertion(const RobotConfig& robot) {
  const Eigen::Isometry3d X_WL = LegPoseInBase(robot.leg);
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();
  X_LS.linear().col(0) = Eigen::Vector3d::UnitX();
  X_LS.linear().col(1) = -Eigen::Vector3d::UnitZ();
  X_LS.linear().col(2) = Eigen::Vector3d::UnitY();
  X_LS.translation() = Eigen::Vector3d(0, 0.060, -0.003);
  const Eigen::Isometry3d X_WS = X_WL * X_LS;
  InsertionReachInput in;
  in.X_WL = X_WL;
  in.X_WF_commanded = X_WS * FaceSiteInFlange(robot.probe).inverse();
  const double c = std::sqrt(0.5);
  in.direction_W = X_WS.linear() * Eigen::Vector3d(0, c, -c);
  in.entry_W = X_WS * Eigen::Vector3d(0, 0, 0.020);
  return in;
}

bool ReachHas(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }

TEST(InsertionReachTest, ReachesASweepLikePoseAndItsDhForwardKinematicsAgrees) {
  const RobotConfig robot;
  const InsertionReachInput in = SweepLikeInsertion(robot);
  const InsertionReach r = ReachInsertionPose(robot, in);
  ASSERT_TRUE(r.reachable);
  EXPECT_TRUE(r.joints_at_limit.empty());
  EXPECT_LT(r.position_error_m, kReachPositionToleranceM);
  EXPECT_LT(r.orientation_error_rad, kReachOrientationToleranceRad);
  // The controller's own DH chain at the joints reached: the commanded pose, and MuJoCo's site.
  const Eigen::Isometry3d X_dh = Ur3eForwardKinematics(r.q_rad);
  EXPECT_LT((X_dh.translation() - in.X_WF_commanded.translation()).norm(), 1e-6);
  EXPECT_LT(ReachAngleDeg(X_dh.linear(), in.X_WF_commanded.linear()), 1e-4);
  EXPECT_LT((X_dh.translation() - r.X_WF_reached.translation()).norm(), 1e-6);
  EXPECT_LT(ReachAngleDeg(X_dh.linear(), r.X_WF_reached.linear()), 1e-4);
  // The probe stands on the skin 3 mm deep (the lens's contact is not a fault); nothing else touches.
  EXPECT_TRUE(r.probe_on_skin);
  EXPECT_NEAR(r.probe_skin_depth_m, 0.003, 0.2e-3);
  EXPECT_TRUE(r.contacts.empty()) << r.contacts.front().robot_geom << "/" << r.contacts.front().other_geom;
}

TEST(InsertionReachTest, APoseOneMetreAwayIsUnreachable) {
  const RobotConfig robot;
  InsertionReachInput in = SweepLikeInsertion(robot);
  in.X_WF_commanded.translation() += Eigen::Vector3d(-1.0, 0, 0);  // 1.4 m from the base; the UR3e reaches 0.5 m
  const InsertionReach r = ReachInsertionPose(robot, in);
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.reachable);
  EXPECT_GT(r.position_error_m, 0.5);
  // What it reports is where its flange is: the DH chain at its joints.
  EXPECT_LT((Ur3eForwardKinematics(r.q_rad).translation() - r.X_WF_reached.translation()).norm(), 1e-6);
}

TEST(InsertionReachTest, APoseThatNeedsTheElbowBeyondItsLimitIsRefused) {
  const RobotConfig robot;
  InsertionReachInput in = SweepLikeInsertion(robot);
  const InsertionReach free = ReachInsertionPose(robot, in);
  ASSERT_TRUE(free.reachable);
  // The shoulder-to-wrist distance fixes how far the elbow bends (for each shoulder solution):
  // the arm would have to stretch nearly straight for a limit of 10 deg, which this pose, 0.4 m
  // from the base, does not allow.
  ASSERT_GT(std::abs(free.q_rad[2]), 40 * kPi / 180);
  std::array<double, 6> limits;
  for (int i = 0; i < 6; ++i) limits[i] = Ur3eJoints()[i].limit_rad;
  limits[2] = 10 * kPi / 180;
  in.joint_limit_rad = limits;
  const InsertionReach r = ReachInsertionPose(robot, in);
  EXPECT_FALSE(r.reachable);
  EXPECT_TRUE(ReachHas(r.joints_at_limit, "elbow"));
  EXPECT_LE(std::abs(r.q_rad[2]), limits[2] + 1e-9);
}

TEST(InsertionReachTest, AGuideDrivenIntoTheLegReportsItsContact) {
  const RobotConfig robot;
  InsertionReachInput in = SweepLikeInsertion(robot);
  // The guide's near end 6 mm up the 45 deg line from the entry on the face plane (3 mm below
  // the skin): its end sphere's centre 6 sin 45 - 3 = 1.24 mm above the skin, radius 4 mm, so
  // 2.76 mm into the leg.
  in.guide.standoff_m = 0.006;
  in.guide.radius_m = 0.004;
  const InsertionReach r = ReachInsertionPose(robot, in);
  ASSERT_TRUE(r.reachable);
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_EQ(r.contacts[0].robot_geom, "needle_guide");
  EXPECT_EQ(r.contacts[0].other_geom, scene_names::kLegGeom);
  EXPECT_NEAR(r.contacts[0].depth_m, 0.004 - (0.006 * std::sqrt(0.5) - 0.003), 0.05e-3);
  // The default guide, 20 mm up the line, clears the skin by 20 sin 45 - 4 - 3 = 7.1 mm.
  in.guide = NeedleGuideGeometry{};
  EXPECT_TRUE(ReachInsertionPose(robot, in).contacts.empty());
}

TEST(InsertionReachTest, AnArmDrivenIntoTheTableIsReported) {
  const RobotConfig robot;
  InsertionReachInput in = SweepLikeInsertion(robot);
  // The whole flange 200 mm lower: the probe through the leg, its housing in the leg, the lens in the table.
  in.X_WF_commanded.translation().z() -= 0.200;
  in.entry_W.z() -= 0.200;
  const InsertionReach r = ReachInsertionPose(robot, in);
  ASSERT_TRUE(r.reachable);
  bool housing_in_leg = false, in_table = false;
  for (const InsertionContact& c : r.contacts) {
    housing_in_leg |= c.robot_geom == "probe_housing" && c.other_geom == scene_names::kLegGeom;
    in_table |= c.other_geom == scene_names::kTableGeom;
  }
  EXPECT_TRUE(housing_in_leg);
  EXPECT_TRUE(in_table);
}

TEST(InsertionReachTest, StartsFromTheSweepsLastState) {
  // A short sweep; its first and last frames' reported flange poses give back its last joints
  // (its branch, wrist 3 included: the IK from home straight to the last pose turns it the other
  // way round).
  RobotConfig robot;
  ScanConfig scan;
  scan.length_mm = 10;
  scan.approach_time_s = 0.5;
  scan.settle_time_s = 0.1;
  ScanOptions options;
  const ScanResult sweep = SimulateScan(robot, scan, 1, options);
  ASSERT_FALSE(sweep.frames.empty());
  const ScanFrame& last = sweep.frames.back();
  InsertionReachInput in = SweepLikeInsertion(robot);
  in.X_WF_path = {sweep.frames.front().X_WP_reported, last.X_WP_reported};
  const InsertionReach r = ReachInsertionPose(robot, in);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(r.q_start_rad[i], last.q_measured_rad[i], 1e-6) << i;
  EXPECT_TRUE(r.reachable);
}

}  // namespace
}  // namespace bifurc
