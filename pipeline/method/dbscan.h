#pragma once
/// @file
/// DBSCAN (Ester et al. 1996) on 3D points, used to denoise each track (paper "Vessel
/// Tracking"). A point is a core point if at least `min_points` points (itself included) lie
/// within distance `eps` (inclusive); clusters are the density-connected sets of core points
/// plus the border points reachable from them; everything else is noise.

#include <Eigen/Core>
#include <vector>

namespace bifurc {

/// Cluster id per point (0, 1, ...) or -1 for noise. Cluster ids are in order of first
/// appearance of their first core point.
std::vector<int> Dbscan(const std::vector<Eigen::Vector3d>& points, double eps, int min_points);

}  // namespace bifurc
