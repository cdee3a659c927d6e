/// @file
/// CGAL Surface_mesher behind phantoms/internal/mesher.h.

#include "phantoms/internal/mesher.h"

#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/make_surface_mesh.h>

#include <algorithm>
#include <map>
#include <tuple>
#include <set>

#include "pipeline/check.h"

namespace bifurc::internal {
namespace {

using Tr = CGAL::Surface_mesh_default_triangulation_3;
using C2t3 = CGAL::Complex_2_in_triangulation_3<Tr>;
using GT = Tr::Geom_traits;
using Point3 = GT::Point_3;
using Sphere3 = GT::Sphere_3;
using FT = GT::FT;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
namespace PMP = CGAL::Polygon_mesh_processing;

// The implicit function in millimetres: CGAL's relative error bounds and predicates behave
// better on O(1..100) coordinates than on metres.
struct MmFunction {
  const std::function<double(const Eigen::Vector3d&)>* f;
  FT operator()(const Point3& p) const {
    return (*f)(Eigen::Vector3d(p.x(), p.y(), p.z()) * 1e-3) * 1e3;
  }
};

SurfaceMesh ToSurfaceMesh(const TriangleMesh& mesh) {
  std::vector<Point3> points;
  points.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) polygons.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  return sm;
}

TriangleMesh FromSurfaceMesh(const SurfaceMesh& sm, double scale) {
  TriangleMesh out;
  std::map<SurfaceMesh::Vertex_index, int> index;
  for (auto v : sm.vertices()) {
    index[v] = static_cast<int>(out.vertices.size());
    const Point3& p = sm.point(v);
    out.vertices.emplace_back(p.x() * scale, p.y() * scale, p.z() * scale);
  }
  for (auto f : sm.faces()) {
    std::array<int, 3> tri{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      BIFURC_CHECK(k < 3);
      tri[k++] = index[v];
    }
    BIFURC_CHECK(k == 3);
    out.faces.push_back(tri);
  }
  return out;
}

// The same surface always in the same bytes: CGAL's output order follows memory addresses
// (maps keyed by handles), so vertices are sorted by coordinates, each face is rotated to
// start at its smallest index, and faces are sorted.
TriangleMesh Canonical(const TriangleMesh& in) {
  std::vector<int> order(in.vertices.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  auto less = [&](int a, int b) {
    const Eigen::Vector3d& p = in.vertices[a];
    const Eigen::Vector3d& q = in.vertices[b];
    return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z());
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> new_index(order.size());
  TriangleMesh out;
  for (size_t i = 0; i < order.size(); ++i) {
    new_index[order[i]] = static_cast<int>(i);
    out.vertices.push_back(in.vertices[order[i]]);
  }
  for (const auto& f : in.faces) {
    std::array<int, 3> g{new_index[f[0]], new_index[f[1]], new_index[f[2]]};
    while (g[0] > g[1] || g[0] > g[2]) g = {g[1], g[2], g[0]};
    out.faces.push_back(g);
  }
  std::sort(out.faces.begin(), out.faces.end());
  return out;
}

// Edge-based topology checks on the plain mesh: every directed edge once, its reverse once
// (closed and consistently oriented), and each vertex's faces form one fan (vertex-manifold).
void TopologyChecks(const TriangleMesh& mesh, bool* closed, bool* manifold) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) ++directed[{f[k], f[(k + 1) % 3]}];
  *closed = true;
  bool edge_manifold = true;
  for (const auto& [e, n] : directed) {
    if (n != 1) edge_manifold = false;
    auto it = directed.find({e.second, e.first});
    if (it == directed.end()) *closed = false;
  }
  // Vertex fans: walk around each vertex through opposite edges.
  std::vector<std::vector<std::pair<int, int>>> fans(mesh.vertices.size());
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) fans[f[k]].push_back({f[(k + 1) % 3], f[(k + 2) % 3]});
  bool vertex_manifold = true;
  for (const auto& fan : fans) {
    if (fan.empty()) continue;
    std::map<int, int> next;
    for (const auto& [a, b] : fan) next[a] = b;
    int start = fan.front().first, cur = start, steps = 0;
    do {
      auto it = next.find(cur);
      if (it == next.end()) break;
      cur = it->second;
      ++steps;
    } while (cur != start && steps <= static_cast<int>(fan.size()));
    if (steps != static_cast<int>(fan.size()) || cur != start) vertex_manifold = false;
  }
  *manifold = edge_manifold && vertex_manifold;
}

}  // namespace

TriangleMesh MeshImplicit(const std::function<double(const Eigen::Vector3d&)>& f,
                          const Eigen::Vector3d& centre, double radius_m,
                          const std::vector<Eigen::Vector3d>& seed_points,
                          double facet_angle_deg, double facet_size_m, double facet_distance_m) {
  BIFURC_CHECK_MSG(f(centre) < 0, "mesher centre must be inside the surface");
  // Same input, same mesh: CGAL draws its initial points from its default random.
  CGAL::get_default_random() = CGAL::Random(20240611u);

  const Eigen::Vector3d c_mm = centre * 1e3;
  const double r_mm = radius_m * 1e3;
  MmFunction fun{&f};
  // Relative bisection precision 1e-5 of the ball radius: ~1 um for a 100 mm ball.
  CGAL::Implicit_surface_3<GT, MmFunction> surface(
      fun, Sphere3(Point3(c_mm.x(), c_mm.y(), c_mm.z()), r_mm * r_mm), 1e-5);
  CGAL::Surface_mesh_default_criteria_3<Tr> criteria(facet_angle_deg, facet_size_m * 1e3,
                                                     facet_distance_m * 1e3);
  Tr tr;
  for (const auto& p : seed_points) tr.insert(Point3(p.x() * 1e3, p.y() * 1e3, p.z() * 1e3));
  C2t3 c2t3(tr);
  CGAL::make_surface_mesh(c2t3, surface, criteria, CGAL::Manifold_tag(), 20);

  SurfaceMesh sm;
  CGAL::facets_in_complex_2_to_triangle_mesh(c2t3, sm);
  BIFURC_CHECK_MSG(sm.number_of_faces() > 0, "CGAL produced an empty mesh");
  BIFURC_CHECK_MSG(CGAL::is_closed(sm), "CGAL produced an open mesh");
  if (!PMP::is_outward_oriented(sm)) PMP::reverse_face_orientations(sm);
  return Canonical(FromSurfaceMesh(sm, 1e-3));
}

MeshCheck CheckMesh(const TriangleMesh& mesh) {
  MeshCheck check;
  TopologyChecks(mesh, &check.closed, &check.manifold);
  if (!check.manifold) return check;
  SurfaceMesh sm = ToSurfaceMesh(mesh);
  check.closed = check.closed && CGAL::is_closed(sm);
  check.self_intersecting = PMP::does_self_intersect(sm);
  auto fccmap = sm.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:cc").first;
  check.components = static_cast<int>(PMP::connected_components(sm, fccmap));
  if (check.closed) {
    check.outward = PMP::is_outward_oriented(sm);
    check.volume_m3 = PMP::volume(sm);
  }
  return check;
}

}  // namespace bifurc::internal
