#pragma once
/// @file
/// Internal: CGAL surface meshing of an implicit function and CGAL mesh checks, behind a plain
/// interface (implemented in mesher.cc, the only file besides phantom.cc that includes CGAL).

#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "phantoms/triangle_mesh.h"

namespace bifurc::internal {

/// A capsule (segment p0-p1 grown by radius_m, metres) where the mesh is refined to its own
/// facet size and distance bounds.
struct FineZone {
  Eigen::Vector3d p0, p1;
  double radius_m = 0;
  double facet_size_m = 0, facet_distance_m = 0;
  /// Whether p (metres) lies in the capsule.
  bool Contains(const Eigen::Vector3d& p) const;
};

/// The refinement criteria: facet angle everywhere; facet size (largest surface Delaunay ball
/// radius) and facet distance (CGAL's circumcentre-to-surface bound): a facet whose surface
/// centre lies in fine zones takes the least of their bounds, any other facet these.
struct MeshSizing {
  double facet_angle_deg = 25;
  double facet_size_m = 3e-3, facet_distance_m = 0.2e-3;
  std::vector<FineZone> fine_zones;
};

/// Meshes the zero level set of `f` (< 0 inside) with CGAL's Surface_mesher: refinement to
/// `sizing`, then the vertices moved outward along the surface normal so that the mesh
/// encloses the lumen, lying outside the surface by at most about 1.25 x the facet distance
/// (mesher.cc, EncloseSurface).
/// `centre` must be inside (f < 0) and the surface inside the ball (centre, radius_m).
/// `seed_points` (not empty) are points on the surface inserted before refinement, so that
/// every part of a long thin tree is found. Deterministic within and across processes: the
/// same arguments give the same mesh, vertices and faces in canonical order.
/// Returns an outward-oriented closed 2-manifold mesh (checked).
TriangleMesh MeshImplicit(const std::function<double(const Eigen::Vector3d&)>& f,
                          const Eigen::Vector3d& centre, double radius_m,
                          const std::vector<Eigen::Vector3d>& seed_points, const MeshSizing& sizing);

/// CGAL's checks of a triangle mesh.
MeshCheck CheckMesh(const TriangleMesh& mesh);

}  // namespace bifurc::internal
