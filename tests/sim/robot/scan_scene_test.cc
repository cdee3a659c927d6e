#include "pipeline/core/small_helpers.h"
#include "sim/robot/scan_scene.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <random>

#include "sim/robot/internal/mujoco_support.h"
#include "sim/robot/ur3e_kinematics.h"

namespace bifurc {
namespace {

using internal::kPi;

Eigen::Isometry3d Site(const mjData* d, int id) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(d->site_xpos + 3 * id);
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * id);
  return X;
}

// Done-means: the MJCF flange equals the DH chain at 100 random configurations, to 0.1 mm and
// 0.1 deg. The documented base rotation between W and the DH base is the identity.
TEST(ScanSceneTest, FlangeMatchesDhForwardKinematics) {
  auto model = mujoco_support::LoadModelFromString(BuildScanSceneMjcf(RobotConfig{}));
  auto data = mujoco_support::MakeData(model.get());
  const int flange = mujoco_support::RequireId(model.get(), mjOBJ_SITE, scene_names::kFlangeSite);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  double worst_mm = 0, worst_deg = 0;
  for (int trial = 0; trial < 100; ++trial) {
    JointVector q;
    for (double& x : q) x = angle(rng);
    for (int i = 0; i < 6; ++i) data->qpos[i] = q[i];
    mj_kinematics(model.get(), data.get());
    const Eigen::Isometry3d X_mj = Site(data.get(), flange);
    const Eigen::Isometry3d X_dh = Ur3eForwardKinematics(q);
    const double e_mm = (X_mj.translation() - X_dh.translation()).norm() * 1e3;
    const double e_deg =
        Eigen::AngleAxisd(X_mj.linear().transpose() * X_dh.linear()).angle() * 180 / kPi;
    worst_mm = std::max(worst_mm, e_mm);
    worst_deg = std::max(worst_deg, e_deg);
  }
  EXPECT_LT(worst_mm, 0.1);
  EXPECT_LT(worst_deg, 0.1);
}

// The joints are in DH order with unit gear, and the joint limits and servos are in place.
TEST(ScanSceneTest, JointsLimitsAndServos) {
  auto model = mujoco_support::LoadModelFromString(BuildScanSceneMjcf(RobotConfig{}));
  ASSERT_EQ(model->nq, 6);
  ASSERT_EQ(model->nu, 12);  // position servos, then velocity (feedforward) servos
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(mj_name2id(model.get(), mjOBJ_JOINT, scene_names::kJoints[i]), i);
    EXPECT_NEAR(model->jnt_range[2 * i + 1], Ur3eJoints()[i].limit_rad, 1e-9);
    EXPECT_NEAR(model->actuator_forcerange[2 * i + 1], Ur3eJoints()[i].max_torque_nm, 1e-9);
    EXPECT_EQ(model->actuator_trnid[2 * i], i);
    EXPECT_EQ(model->actuator_trnid[2 * (6 + i)], i);
  }
  // Total moving mass: the six links plus the probe.
  double mass = 0;
  for (int b = 0; b < model->nbody; ++b)
    if (model->body_dofnum[b] > 0 || model->body_parentid[b] > 0) mass += model->body_mass[b];
  double expected = RobotConfig{}.probe.mass_kg;
  for (const auto& j : Ur3eJoints()) expected += j.link_mass_kg;
  EXPECT_NEAR(mass, expected, 1e-9);
}

// The face site sits probe.length_mm along the flange z axis, axes (x_F, z_F, -y_F); the leg's
// top face is the plane z_L = 0 of the configured X_WL.
TEST(ScanSceneTest, FaceSiteAndLegTopFace) {
  RobotConfig robot;
  robot.leg.origin_in_base_mm = {-300, 50, -20};
  robot.leg.rpy_deg = {0, 0, 30};
  auto model = mujoco_support::LoadModelFromString(BuildScanSceneMjcf(robot));
  auto data = mujoco_support::MakeData(model.get());
  const JointVector q{0.3, -1.2, 1.4, -1.7, -1.5, 0.4};
  for (int i = 0; i < 6; ++i) data->qpos[i] = q[i];
  mj_forward(model.get(), data.get());
  const int face = mujoco_support::RequireId(model.get(), mjOBJ_SITE, scene_names::kFaceSite);
  const Eigen::Isometry3d X_WF = Ur3eForwardKinematics(q);
  const Eigen::Isometry3d X_WS = Site(data.get(), face);
  EXPECT_TRUE(X_WS.translation().isApprox(X_WF * Eigen::Vector3d(0, 0, 0.150), 1e-9));
  EXPECT_TRUE(X_WS.linear().col(1).isApprox(X_WF.linear().col(2), 1e-9));
  EXPECT_TRUE(X_WS.linear().col(2).isApprox(-X_WF.linear().col(1), 1e-9));
  EXPECT_TRUE((FaceSiteInFlange(robot.probe).linear() * Eigen::Vector3d::UnitY())
                  .isApprox(Eigen::Vector3d::UnitZ(), 1e-12));

  // Leg top face: geom centre is size_z below L along z_L, at top_centre_in_L.
  const int leg = mujoco_support::RequireId(model.get(), mjOBJ_GEOM, scene_names::kLegGeom);
  const Eigen::Vector3d c_W(data->geom_xpos + 3 * leg);
  const double c = std::cos(30 * kPi / 180), s = std::sin(30 * kPi / 180);
  const Eigen::Vector3d c_L(20e-3, 100e-3, -70e-3);  // defaults: top centre (20, 100), 140 thick
  const Eigen::Vector3d expected = Eigen::Vector3d(-0.300, 0.050, -0.020) +
                                   Eigen::Vector3d(c * c_L.x() - s * c_L.y(),
                                                   s * c_L.x() + c * c_L.y(), c_L.z());
  EXPECT_TRUE(c_W.isApprox(expected, 1e-9)) << c_W.transpose();
  EXPECT_NEAR(model->geom_size[3 * leg + 2], 0.070, 1e-12);
}

// Image frame I: origin at pixel (0, 0)'s centre, (W - 1) / 2 pixels left of the face centre.
TEST(ScanSceneTest, NominalImageFrame) {
  ScanImageConfig image;  // 256 px over 38 mm
  const Eigen::Isometry3d X_PI = NominalImageInProbe(ProbeBodyConfig{}, image);
  const Eigen::Vector3d centre_px(127.5 * 38.0 / 256 * 1e-3, 0, 0);
  EXPECT_TRUE((X_PI * centre_px).isApprox(Eigen::Vector3d(0, 0, 0.150), 1e-12));
}

// MuJoCo errors become exceptions (no stdin, no exit).
TEST(ScanSceneTest, MujocoErrorsThrow) {
  mujoco_support::InstallHandlers();
  EXPECT_THROW(mju_error("provoked"), mujoco_support::MujocoError);
  EXPECT_THROW(mujoco_support::LoadModelFromString("<mujoco><worldbody><geom type=\"nosuch\"/>"
                                                   "</worldbody></mujoco>"),
               mujoco_support::MujocoError);
}

}  // namespace
}  // namespace bifurc
