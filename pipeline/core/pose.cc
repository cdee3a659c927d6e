#include "pipeline/core/pose.h"

namespace bifurc {

Eigen::Isometry3d MakePose(const Eigen::Vector3d& p_m, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = p_m;
  return X;
}

Eigen::Isometry3d InterpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                  double s) {
  const Eigen::Quaterniond qa(a.rotation()), qb(b.rotation());
  return MakePose((1 - s) * a.translation() + s * b.translation(), qa.slerp(s, qb));
}

Eigen::Quaterniond CanonicalQuaternion(const Eigen::Isometry3d& X) {
  Eigen::Quaterniond q(X.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1;
  return q;
}

double RotationDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle();
}

}  // namespace bifurc
