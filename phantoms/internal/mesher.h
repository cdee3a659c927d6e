#pragma once
/// @file
/// Internal: CGAL surface meshing of an implicit function and CGAL mesh checks, behind a plain
/// interface (implemented in mesher.cc, the only file besides phantom.cc that includes CGAL).

#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "phantoms/phantom.h"
#include "phantoms/triangle_mesh.h"

namespace bifurc::internal {

/// Meshes the zero level set of `f` (< 0 inside) with CGAL's Surface_mesher (Manifold_tag).
/// `centre` must be inside (f < 0) and the surface inside the ball (centre, radius_m).
/// `seed_points` are points on the surface inserted before refinement, so that thin parts far
/// from the centre are found. Deterministic: CGAL's default random is reseeded first.
/// Returns an outward-oriented closed mesh (checked).
TriangleMesh MeshImplicit(const std::function<double(const Eigen::Vector3d&)>& f,
                          const Eigen::Vector3d& centre, double radius_m,
                          const std::vector<Eigen::Vector3d>& seed_points,
                          double facet_angle_deg, double facet_size_m, double facet_distance_m);

/// CGAL's checks of a triangle mesh.
MeshCheck CheckMesh(const TriangleMesh& mesh);

}  // namespace bifurc::internal
