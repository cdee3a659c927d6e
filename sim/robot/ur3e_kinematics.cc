#include "sim/robot/ur3e_kinematics.h"
#include "pipeline/core/small_helpers.h"

#include <cmath>

namespace bifurc {

const std::array<Ur3eJoint, 6>& Ur3eJoints() {
  using internal::kDeg;
  using internal::kPi;
  // Universal Robots, "DH parameters for calculations of kinematics and dynamics" (UR3e);
  // limits: +-360 deg, elbow +-180 deg as for planning; speeds 180 / 360 deg/s.
  static const std::array<Ur3eJoint, 6> kJoints = {{
      {{0, 0.15185, kPi / 2}, 1.98, 2 * kPi, 180 * kDeg, 56},
      {{-0.24355, 0, 0}, 3.4445, 2 * kPi, 180 * kDeg, 56},
      {{-0.2132, 0, 0}, 1.437, kPi, 180 * kDeg, 28},
      {{0, 0.13105, kPi / 2}, 0.871, 2 * kPi, 360 * kDeg, 12},
      {{0, 0.08535, -kPi / 2}, 0.805, 2 * kPi, 360 * kDeg, 12},
      {{0, 0.0921, 0}, 0.261, 2 * kPi, 360 * kDeg, 12},
  }};
  return kJoints;
}

Eigen::Isometry3d Ur3eForwardKinematics(const JointVector& q_rad) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const auto& joints = Ur3eJoints();
  for (int i = 0; i < 6; ++i) {
    const DhRow& r = joints[i].dh;
    // T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha).
    X = X * Eigen::AngleAxisd(q_rad[i], Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(r.a_m, 0, r.d_m) *
        Eigen::AngleAxisd(r.alpha_rad, Eigen::Vector3d::UnitX());
  }
  return X;
}

}  // namespace bifurc
