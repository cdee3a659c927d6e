#pragma once
/// @file
/// Track lines and closest approach (paper section "Merging Tracks"): a least-squares 3D line
/// P(t) = S + t V per track (S the mean, V the first principal component by SVD), gap filling
/// by linear interpolation, and the paper's closed-form closest approach of two lines.

#include <Eigen/Core>
#include <vector>

#include "pipeline/method/tracking.h"

namespace bifurc {

/// P(t) = S + t V; V is a unit vector pointing forward in time along the track.
struct Line3 {
  Eigen::Vector3d S = Eigen::Vector3d::Zero();
  Eigen::Vector3d V = Eigen::Vector3d::UnitX();
};

/// Least-squares line of the track's measured points (>= 2 points required).
Line3 FitLine(const Track& track);

/// Adds an interpolated point at every frame index between the track's first and last that has
/// no point, linear in time between the neighbouring points. `frame_times_s` are the sweep's.
void InterpolateGaps(Track* track, const std::vector<double>& frame_times_s);

/// Closest approach of two lines, in the paper's form:
///   [t1*, t2*] = 1/D [[-|V2|^2, V1.V2], [-V1.V2, |V1|^2]] [(S2-S1).V1, (S2-S1).V2],
///   D = (V1.V2)^2 - |V1|^2 |V2|^2.
/// D is never positive, so the paper's "D <= eps means parallel" is read as |D| <= eps.
struct ClosestApproach {
  double denominator = 0;  ///< D
  bool parallel = false;   ///< |D| <= tolerance
  double t1 = 0, t2 = 0;   ///< line parameters (metres along unit V) of the closest points
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero(), p2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d midpoint = Eigen::Vector3d::Zero();  ///< the "intersection"
  double distance = 0;     ///< |p1 - p2| (metres)
};
ClosestApproach ComputeClosestApproach(const Line3& a, const Line3& b, double parallel_tolerance);

/// Angle between two lines in degrees, in [0, 90].
double LineAngleDeg(const Line3& a, const Line3& b);

}  // namespace bifurc
