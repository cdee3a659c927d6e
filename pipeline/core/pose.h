#pragma once
/// @file
/// Rigid poses and their interpolation. Poses are Eigen::Isometry3d in SI units (metres);
/// names follow Drake's monogram notation: X_WP is the pose of frame P measured in frame W,
/// p_WQ the position of point Q in W.

#include <Eigen/Geometry>

namespace bifurc {

/// Pose from a translation in metres and a (not necessarily normalised) quaternion w,x,y,z.
Eigen::Isometry3d MakePose(const Eigen::Vector3d& p_m, const Eigen::Quaterniond& q);

/// Interpolates between two poses: linear in translation, slerp in rotation; s in [0, 1].
Eigen::Isometry3d InterpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                  double s);

/// Unit quaternion of a pose's rotation, with w >= 0 (a canonical sign for files).
Eigen::Quaterniond CanonicalQuaternion(const Eigen::Isometry3d& X);

/// Angle in radians between the rotations of two poses.
double RotationDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

}  // namespace bifurc
