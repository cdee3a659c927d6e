#pragma once
/// @file
/// Internal: CGAL surface meshing of an implicit function and CGAL mesh checks, behind a plain
/// interface (implemented in mesher.cc, the only file besides phantom.cc that includes CGAL).

#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "phantoms/triangle_mesh.h"

namespace bifurc::internal {

/// The facet distance CGAL refines to, as a multiple of the asked one. Refined meshes with
/// their vertices on the surface deviate one way by up to about the refinement distance;
/// centring them on the surface (mesher.cc) splits that both ways. Measured on round tubes of
/// 2.5 to 4 mm radius at the default 0.05 mm: with 1.7 the largest deviation is 0.062 mm and
/// the largest imaged-diameter error 0.08 mm, against 0.084 and 0.09 mm for the uncentred
/// mesh refined at 0.05 mm, with 40 % fewer vertices (docs/phantoms.md).
inline constexpr double kRefinementDistanceFactor = 1.7;

/// Meshes the zero level set of `f` (< 0 inside) with CGAL's Surface_mesher: refinement to
/// facet angle, facet size and kRefinementDistanceFactor x facet distance, then the vertices
/// moved along the surface normal so that the mesh straddles the surface (mesher.cc).
/// `centre` must be inside (f < 0) and the surface inside the ball (centre, radius_m).
/// `seed_points` (not empty) are points on the surface inserted before refinement, so that
/// every part of a long thin tree is found. Deterministic within and across processes: the
/// same arguments give the same mesh, vertices and faces in canonical order.
/// Returns an outward-oriented closed 2-manifold mesh (checked).
TriangleMesh MeshImplicit(const std::function<double(const Eigen::Vector3d&)>& f,
                          const Eigen::Vector3d& centre, double radius_m,
                          const std::vector<Eigen::Vector3d>& seed_points,
                          double facet_angle_deg, double facet_size_m, double facet_distance_m);

/// CGAL's checks of a triangle mesh.
MeshCheck CheckMesh(const TriangleMesh& mesh);

}  // namespace bifurc::internal
