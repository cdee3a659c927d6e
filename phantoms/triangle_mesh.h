#pragma once
/// @file
/// A plain indexed triangle mesh (metres) and its binary STL / PLY writers.

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace bifurc {

/// Indexed triangles; faces are counter-clockwise seen from outside (outward normals).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
};

/// Enclosed volume (m^3) by the divergence theorem; positive for an outward-oriented closed mesh.
double MeshVolume(const TriangleMesh& mesh);

/// Binary STL bytes (little-endian float32), coordinates scaled by `scale` (1000: millimetres,
/// what 3D Slicer and MeshLab expect).
std::string BinaryStl(const TriangleMesh& mesh, const std::string& header, double scale);

/// Binary little-endian PLY bytes (float vertices, int32 vertex indices), scaled by `scale`.
std::string BinaryPly(const TriangleMesh& mesh, const std::string& comment, double scale);

/// Result of CGAL's checks on one tree mesh.
struct MeshCheck {
  bool closed = false;              ///< no border edges
  bool manifold = false;            ///< no non-manifold vertices
  bool self_intersecting = true;    ///< CGAL::Polygon_mesh_processing::does_self_intersect
  bool outward = false;             ///< normals point out of the bounded volume
  int components = 0;               ///< connected components
  double volume_m3 = 0;
};

}  // namespace bifurc
