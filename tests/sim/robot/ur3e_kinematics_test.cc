#include "pipeline/core/small_helpers.h"
#include "sim/robot/ur3e_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bifurc {
namespace {

using internal::kPi;

// Universal Robots' published UR3e values.
TEST(Ur3eKinematicsTest, TableHoldsOfficialValues) {
  const auto& j = Ur3eJoints();
  EXPECT_DOUBLE_EQ(j[0].dh.d_m, 0.15185);
  EXPECT_DOUBLE_EQ(j[1].dh.a_m, -0.24355);
  EXPECT_DOUBLE_EQ(j[2].dh.a_m, -0.2132);
  EXPECT_DOUBLE_EQ(j[3].dh.d_m, 0.13105);
  EXPECT_DOUBLE_EQ(j[4].dh.d_m, 0.08535);
  EXPECT_DOUBLE_EQ(j[5].dh.d_m, 0.0921);
  EXPECT_DOUBLE_EQ(j[1].link_mass_kg, 3.4445);
  EXPECT_DOUBLE_EQ(j[2].limit_rad, kPi);
}

// Zero configuration, worked out by hand from the table: the arm stretched along -x, the
// flange at (a2 + a3, -(d4 + d6), d1 - d5) with its z axis along -y.
TEST(Ur3eKinematicsTest, ZeroConfigurationClosedForm) {
  const Eigen::Isometry3d X = Ur3eForwardKinematics({0, 0, 0, 0, 0, 0});
  EXPECT_NEAR(X.translation().x(), -0.24355 - 0.2132, 1e-12);
  EXPECT_NEAR(X.translation().y(), -(0.13105 + 0.0921), 1e-12);
  EXPECT_NEAR(X.translation().z(), 0.15185 - 0.08535, 1e-12);
  EXPECT_TRUE(X.linear().col(2).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
  EXPECT_TRUE(X.linear().col(0).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
}

// Joint 1 turns everything about the base z axis.
TEST(Ur3eKinematicsTest, PanRotatesAboutBaseZ) {
  const JointVector q{0, -1.1, 0.7, -0.4, 0.9, 0.3};
  JointVector q_pan = q;
  q_pan[0] = 0.8;
  const Eigen::Isometry3d expected = Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()) *
                                     Ur3eForwardKinematics(q);
  EXPECT_TRUE(Ur3eForwardKinematics(q_pan).isApprox(expected, 1e-12));
}

// Home pose [0, -90, 90, -90, -90, 0] deg, worked out by hand: the upper arm points up (joint
// 2 turns x onto +z, so a2 < 0 raises the elbow by -a2), the forearm is horizontal (a3 along
// -x), wrist 1 turned by +90 deg about y sends d5 along -x, and wrist 2 sends d6 down.
TEST(Ur3eKinematicsTest, HomePoseClosedForm) {
  const double h = kPi / 2;
  const Eigen::Isometry3d X = Ur3eForwardKinematics({0, -h, h, -h, -h, 0});
  EXPECT_NEAR(X.translation().x(), -0.2132 - 0.08535, 1e-12);
  EXPECT_NEAR(X.translation().y(), -0.13105, 1e-12);
  EXPECT_NEAR(X.translation().z(), 0.15185 + 0.24355 - 0.0921, 1e-12);
  EXPECT_TRUE(X.linear().col(2).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
}

}  // namespace
}  // namespace bifurc
