#pragma once
/// @file
/// Universal Robots' official UR3e kinematic and dynamic data and a plain Denavit-Hartenberg
/// forward kinematics. This is what the robot controller itself computes, so the simulator uses
/// it for the *reported* probe pose (FK of the measured joint angles); the MuJoCo model
/// (scan_scene.cc) is written independently and checked against it in tests.
///
/// Frames: B is the DH base frame (UR's "base" frame: z up along joint 1, x such that at zero
/// joint angles the arm stretches along -x); F is the flange frame (DH frame 6, ROS "tool0":
/// z out of the flange). The simulator's world W coincides with B (base rotation = identity,
/// see docs/robot.md).

#include <Eigen/Geometry>
#include <array>

namespace bifurc {

/// One row of the standard (distal) DH table: T_i = Rz(theta_i) Tz(d) Tx(a) Rx(alpha).
struct DhRow {
  double a_m;
  double d_m;
  double alpha_rad;
};

/// Joint data of one UR3e joint.
struct Ur3eJoint {
  DhRow dh;
  double link_mass_kg;
  double limit_rad;          ///< symmetric position limit (+-)
  double max_speed_rad_s;
  double max_torque_nm;
};

/// The UR3e table (Universal Robots' DH parameters, masses, limits), joints 1..6.
const std::array<Ur3eJoint, 6>& Ur3eJoints();

/// Mass of the UR3e base (kg).
constexpr double kUr3eBaseMassKg = 2.0;

/// Joint angles in radians, pan, lift, elbow, wrist 1, 2, 3.
using JointVector = std::array<double, 6>;

/// Flange pose X_BF for joint angles `q_rad` by the DH chain (metres).
Eigen::Isometry3d Ur3eForwardKinematics(const JointVector& q_rad);

}  // namespace bifurc
