#include "sim/robot/internal/arm_control.h"

#include <algorithm>

namespace bifurc::arm_control {

Eigen::Isometry3d SitePose(const mjData* d, int site) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(d->site_xpos + 3 * site);
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
  return X;
}

Eigen::Vector3d RotationError(const Eigen::Matrix3d& R_des, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R_des * R.transpose());
  return aa.angle() * aa.axis();
}

Matrix6d SiteJacobian(const mjModel* m, const mjData* d, int site) {
  Eigen::Matrix<double, 3, 6, Eigen::RowMajor> jp, jr;
  mj_jacSite(m, d, jp.data(), jr.data(), site);
  Matrix6d J;
  J << jp, jr;
  return J;
}

Vector6d Dls(const Matrix6d& J, const Vector6d& e, double lambda) {
  const Matrix6d A = J * J.transpose() + lambda * lambda * Matrix6d::Identity();
  return J.transpose() * A.ldlt().solve(e);
}

std::pair<double, double> SolveIk(const mjModel* m, mjData* d, int site, const Eigen::Vector3d& p,
                                  const Eigen::Matrix3d& R, JointVector* q, const JointLimits* limits) {
  double ep = 0, er = 0;
  for (int it = 0; it < 300; ++it) {
    for (int i = 0; i < 6; ++i) d->qpos[i] = (*q)[i];
    mj_kinematics(m, d);
    mj_comPos(m, d);
    const Eigen::Isometry3d X = SitePose(d, site);
    Vector6d e;
    e << p - X.translation(), RotationError(R, X.linear());
    ep = e.head<3>().norm();
    er = e.tail<3>().norm();
    if (ep < 1e-7 && er < 1e-7) break;
    const Vector6d dq = Dls(SiteJacobian(m, d, site), e, 1e-3);
    for (int i = 0; i < 6; ++i)
      (*q)[i] = limits ? std::clamp((*q)[i] + dq[i], (*limits)[i].first, (*limits)[i].second)
                       : std::clamp((*q)[i] + dq[i], m->jnt_range[2 * i], m->jnt_range[2 * i + 1]);
  }
  return {ep, er};
}

void ServoStep(const mjModel* m, mjData* d, int face_site, const ServoTarget& target, double gain,
               double damping, double dt, JointVector* q_cmd) {
  JointVector qd_cmd{};
  if (target.joint_space) {
    for (int i = 0; i < 6; ++i) qd_cmd[i] = (target.q[i] - (*q_cmd)[i]) / dt;
    *q_cmd = target.q;
  } else {
    // q_cmd integrates J^+ (v_des + K e), e the actual face-pose error.
    const Eigen::Isometry3d X = SitePose(d, face_site);
    Vector6d xdot;
    xdot << target.v_W + gain * (target.p_W - X.translation()),
        target.w_W + gain * RotationError(target.R_WS, X.linear());
    const Vector6d dq = Dls(SiteJacobian(m, d, face_site), xdot * dt, damping);
    for (int i = 0; i < 6; ++i) {
      const double q_new = std::clamp((*q_cmd)[i] + dq[i], m->jnt_range[2 * i], m->jnt_range[2 * i + 1]);
      qd_cmd[i] = (q_new - (*q_cmd)[i]) / dt;
      (*q_cmd)[i] = q_new;
    }
  }
  for (int i = 0; i < 6; ++i) {
    d->ctrl[i] = (*q_cmd)[i];
    d->ctrl[6 + i] = qd_cmd[i];
    d->qfrc_applied[i] = d->qfrc_bias[i];
  }
}

}  // namespace bifurc::arm_control
