#include "sim/ultrasound/probe_pose.h"

#include <sstream>

#include "pipeline/core/check.h"

namespace bifurc {

Eigen::Isometry3d ImageInProbe(const ProbeGeometry& g) {
  Eigen::Isometry3d X_PI = Eigen::Isometry3d::Identity();
  X_PI.translation() = Eigen::Vector3d(-0.5 * (g.out_width - 1) * g.pixel_x_m, 0, 0);
  return X_PI;
}

Eigen::Isometry3d TransverseProbePose(const Eigen::Vector3d& face_centre_L,
                                      const Eigen::Vector3d& sweep_direction_L) {
  Eigen::Vector3d z(sweep_direction_L.x(), sweep_direction_L.y(), 0);
  if (z.norm() < 1e-9) {
    std::ostringstream os;
    os << "sweep direction must have a component in the skin plane (got " << sweep_direction_L.transpose()
       << ")";
    throw InputError(os.str());
  }
  z.normalize();
  const Eigen::Vector3d y(0, 0, -1);
  Eigen::Isometry3d X_LP = Eigen::Isometry3d::Identity();
  X_LP.linear().col(0) = y.cross(z);
  X_LP.linear().col(1) = y;
  X_LP.linear().col(2) = z;
  X_LP.translation() = face_centre_L;
  return X_LP;
}

Eigen::Isometry3d TransverseProbePose(const Eigen::Vector3d& face_centre_L, const Eigen::Vector3d& sweep_direction_L,
                                      double tilt_rad) {
  Eigen::Isometry3d X_LP = TransverseProbePose(face_centre_L, sweep_direction_L);
  if (tilt_rad != 0) X_LP.linear() = X_LP.linear() * Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return X_LP;
}

}  // namespace bifurc
