#pragma once
/// @file
/// The UR3e face-site control both MuJoCo sweeps use (sim/robot/scan_simulator.cc, the leg
/// scan; sim/calibration/calibration_scan.cc, the wire-phantom scan): site poses and Jacobians
/// from MuJoCo, damped least squares, kinematic IK, and one step of the joint servo that
/// follows a face trajectory by differential IK. Internal to bifurc::sim.

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <array>
#include <utility>

#include "sim/robot/ur3e_kinematics.h"

namespace bifurc::arm_control {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Site pose in W from MuJoCo's site_xpos / site_xmat (row-major).
Eigen::Isometry3d SitePose(const mjData* d, int site);

/// Rotation vector of R_des * R^T (world frame), the orientation error to correct.
Eigen::Vector3d RotationError(const Eigen::Matrix3d& R_des, const Eigen::Matrix3d& R);

/// The 6 x 6 Jacobian of a site (translation rows, then rotation), world frame.
Matrix6d SiteJacobian(const mjModel* m, const mjData* d, int site);

/// Damped least squares: dq = J^T (J J^T + lambda^2 I)^-1 e.
Vector6d Dls(const Matrix6d& J, const Vector6d& e, double lambda);

/// Joint position limits (rad), lower and upper per joint.
using JointLimits = std::array<std::pair<double, double>, 6>;

/// Kinematic IK for a site pose from q (in place, every step clamped to `limits`, or to the
/// model's joint ranges when null); returns the residual (m, rad).
std::pair<double, double> SolveIk(const mjModel* m, mjData* d, int site, const Eigen::Vector3d& p,
                                  const Eigen::Matrix3d& R, JointVector* q, const JointLimits* limits = nullptr);

/// Where the face should be at the end of the next step.
struct ServoTarget {
  bool joint_space = false;  ///< follow `q` directly (joint-space phases)
  JointVector q{};
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< Cartesian phases: face position,
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  ///< velocity,
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero();  ///< angular velocity
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();  ///< and orientation
};

/// One servo step (between mj_step1 and mj_step2): the commanded joint angles q_cmd move to the
/// target (differential IK on the face site: feedforward velocity plus `gain` x pose error,
/// damped by `damping`, clamped to the joint ranges), and the PD servo of the six arm joints
/// gets (angle, velocity) targets and the controller's gravity and Coriolis compensation.
void ServoStep(const mjModel* m, mjData* d, int face_site, const ServoTarget& target, double gain,
               double damping, double dt, JointVector* q_cmd);

}  // namespace bifurc::arm_control
