/// @file
/// CGAL Surface_mesher behind phantoms/internal/mesher.h, with these departures from CGAL's
/// defaults (Surface_mesh_default_triangulation_3, Implicit_surface_3,
/// Surface_mesh_default_criteria_3, Complex_2_in_triangulation_3), each for a reason:
///  - Determinism: vertices and cells carry insertion time stamps (CGAL's Has_timestamp
///    protocol), so that every comparison and hash of handles inside CGAL (the std::set of bad
///    edges and vertices of the manifold mesher, facet keys, the output maps) orders by
///    insertion instead of by memory address. The same input then gives the same mesh in any
///    process and in any build within one process (docs/phantoms.md).
///  - Speed, root finding: CGAL's implicit-surface oracle finds where a Voronoi edge crosses
///    the surface by bisection on the sign of the function, about 20 evaluations per edge. The
///    oracle here (FieldOracle) brackets the same crossing and refines it with the Illinois
///    variant of regula falsi on the function values (the lumen field is nearly a signed
///    distance), to the same precision in about 5 evaluations.
///  - Speed, circumcentres: CGAL's Robust_circumcenter_traits_3 computes every circumcentre
///    with lazy exact arithmetic. FilteredCircumcenterTraits computes it in doubles when the
///    simplex is well enough conditioned for that to be accurate to about 1e-9 of its size, and
///    falls back to CGAL's exact construction otherwise.
///  - Speed without changing the mesh: the facet criteria are CGAL's arithmetic with a quality of
///    three doubles instead of a std::vector (FacetCriteria); the plain refinement runs on a
///    complex without CGAL's per-edge map of facet sets, which only the manifold mode reads
///    (FacetComplex), and its facets are extracted and oriented from the cells' sides of the
///    surface (ExtractOutward; CGAL's extraction remains the fallback).

#include "phantoms/internal/mesher.h"

#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_with_circumcenter_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Random.h>
#include <CGAL/Robust_circumcenter_traits_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_cell_base_3.h>
#include <CGAL/Surface_mesh_vertex_base_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/make_surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <map>
#include <set>
#include <tuple>

#include "pipeline/core/check.h"

namespace bifurc::internal {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

// Circumcentres (and their squared radii) of tetrahedra and triangles in doubles when the
// simplex is well conditioned, otherwise CGAL's exact construction (file comment). For a
// tetrahedron with edge vectors e1, e2, e3 from p the centre is p + x with
// x = (|e1|^2 e2 x e3 + |e2|^2 e3 x e1 + |e3|^2 e1 x e2) / (2 det[e1 e2 e3]); for a triangle
// with edges a, b and normal n = a x b, x = (|a|^2 b x n + |b|^2 n x a) / (2 |n|^2). The error
// of x is about 1e-16 |e| divided by the relative determinant, which is required to be >= 1e-7.
struct FilteredCircumcenterTraits : public Epick {
  using Point_3 = Epick::Point_3;
  using Vector_3 = Epick::Vector_3;
  using Exact = CGAL::Robust_circumcenter_traits_3<Epick>;
  static constexpr double kMinRelativeDeterminant = 1e-7;

  // The double-precision offset x of the centre from p, or false if ill-conditioned.
  static bool Offset(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s,
                     Vector_3* x) {
    const Vector_3 e1 = q - p, e2 = r - p, e3 = s - p;
    const Vector_3 c23 = CGAL::cross_product(e2, e3), c31 = CGAL::cross_product(e3, e1),
                   c12 = CGAL::cross_product(e1, e2);
    const double det = e1 * c23;
    const double l1 = e1.squared_length(), l2 = e2.squared_length(), l3 = e3.squared_length();
    if (!(std::abs(det) >= kMinRelativeDeterminant * std::sqrt(l1 * l2 * l3))) return false;
    *x = (l1 * c23 + l2 * c31 + l3 * c12) / (2 * det);
    return true;
  }
  static bool Offset(const Point_3& p, const Point_3& q, const Point_3& r, Vector_3* x) {
    const Vector_3 a = q - p, b = r - p;
    const Vector_3 n = CGAL::cross_product(a, b);
    const double n2 = n.squared_length(), la = a.squared_length(), lb = b.squared_length();
    if (!(n2 >= kMinRelativeDeterminant * kMinRelativeDeterminant * la * lb)) return false;
    *x = (la * CGAL::cross_product(b, n) + lb * CGAL::cross_product(n, a)) / (2 * n2);
    return true;
  }

  struct Construct_circumcenter_3 {
    using result_type = Point_3;
    Point_3 operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const {
      Vector_3 x;
      return Offset(p, q, r, s, &x) ? p + x : Exact::Construct_circumcenter_3()(p, q, r, s);
    }
    Point_3 operator()(const Point_3& p, const Point_3& q, const Point_3& r) const {
      Vector_3 x;
      return Offset(p, q, r, &x) ? p + x : Exact::Construct_circumcenter_3()(p, q, r);
    }
    template <typename... Args>
    Point_3 operator()(const Args&... args) const {
      return Exact::Construct_circumcenter_3()(args...);
    }
  };
  struct Compute_squared_radius_3 {
    using result_type = double;
    double operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const {
      Vector_3 x;
      return Offset(p, q, r, s, &x) ? x.squared_length()
                                    : Exact::Compute_squared_radius_3()(p, q, r, s);
    }
    double operator()(const Point_3& p, const Point_3& q, const Point_3& r) const {
      Vector_3 x;
      return Offset(p, q, r, &x) ? x.squared_length() : Exact::Compute_squared_radius_3()(p, q, r);
    }
    template <typename... Args>
    double operator()(const Args&... args) const {
      return Exact::Compute_squared_radius_3()(args...);
    }
  };
  Construct_circumcenter_3 construct_circumcenter_3_object() const { return {}; }
  Compute_squared_radius_3 compute_squared_radius_3_object() const { return {}; }
};

// Adds an insertion time stamp to a triangulation vertex or cell base (CGAL's Has_timestamp
// protocol: Compact_container assigns it, CC_iterator's operator< and hash then use it).
template <typename Base>
class TimeStamped : public Base {
 public:
  using Base::Base;
  template <typename Tds2>
  struct Rebind_TDS {
    using Other = TimeStamped<typename Base::template Rebind_TDS<Tds2>::Other>;
  };
  using Has_timestamp = CGAL::Tag_true;
  std::size_t time_stamp() const { return time_stamp_; }
  void set_time_stamp(std::size_t ts) { time_stamp_ = ts; }

 private:
  std::size_t time_stamp_ = std::size_t(-1);
};

using GT = FilteredCircumcenterTraits;
using Vb = TimeStamped<CGAL::Surface_mesh_vertex_base_3<GT>>;
using Cb = TimeStamped<
    CGAL::Delaunay_triangulation_cell_base_with_circumcenter_3<GT, CGAL::Surface_mesh_cell_base_3<GT>>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Tr = CGAL::Delaunay_triangulation_3<GT, Tds>;
using C2t3 = CGAL::Complex_2_in_triangulation_3<Tr>;
using Point3 = GT::Point_3;
using Vector3 = GT::Vector_3;
using FT = GT::FT;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
namespace PMP = CGAL::Polygon_mesh_processing;

// CGAL's Surface_mesh_default_criteria_3 (angle, radius and distance bounds, in that order), with
// the same arithmetic and so the same facet qualities and refinement order, but a quality of
// three doubles in place of a std::vector<double>: the queue of bad facets (a CGAL Double_map
// ordered by quality) then allocates no vector per facet. Like CGAL's, the first bad criterion
// ends the test and leaves the later components 0; qualities compare lexicographically.
class FacetCriteria {
 public:
  using Facet = Tr::Facet;
  struct Quality {
    std::array<double, 3> q{};
    bool operator<(const Quality& o) const { return q < o.q; }
  };

  // Bounds in millimetres (the mesher's coordinates); the fine ones apply to facets whose
  // surface centre lies in a fine zone.
  explicit FacetCriteria(const MeshSizing& sizing)
      : radius_bound_sq_(Sq(sizing.facet_size_m * 1e3)),
        distance_bound_sq_(Sq(sizing.facet_distance_m * 1e3)),
        zones_(sizing.fine_zones) {
    for (FineZone& z : zones_) {
      z.p0 *= 1e3;
      z.p1 *= 1e3;
      z.radius_m *= 1e3;
      z.facet_size_m *= 1e3;
      z.facet_distance_m *= 1e3;
    }
    const double angle_bound_deg = sizing.facet_angle_deg;
    if (angle_bound_deg == 0) {
      sin_angle_sq_ = 0;
    } else {
      sin_angle_sq_ = std::sin(CGAL_PI * CGAL::to_double(angle_bound_deg) / 180);
      sin_angle_sq_ = sin_angle_sq_ * sin_angle_sq_;
    }
  }

  bool is_bad(const Facet& fh, Quality& quality) const {
    double* q = quality.q.data();
    double radius_bound_sq = radius_bound_sq_, distance_bound_sq = distance_bound_sq_;
    Bounds(fh.first->get_facet_surface_center(fh.second), &radius_bound_sq, &distance_bound_sq);
    return AspectRatioIsBad(fh, &q[0]) || UniformSizeIsBad(fh, radius_bound_sq, &q[1]) ||
           CurvatureSizeIsBad(fh, distance_bound_sq, &q[2]);
  }

 private:
  // CGAL::Surface_mesher::Aspect_ratio_criterion.
  bool AspectRatioIsBad(const Facet& fh, double* q) const {
    if (sin_angle_sq_ == 0) {
      *q = 1;
      return false;
    }
    GT gt;
    const Point3 p1 = fh.first->vertex((fh.second + 1) & 3)->point();
    const Point3 p2 = fh.first->vertex((fh.second + 2) & 3)->point();
    const Point3 p3 = fh.first->vertex((fh.second + 3) & 3)->point();
    const GT::Triangle_3 t = gt.construct_triangle_3_object()(p1, p2, p3);
    const double d12 = gt.compute_squared_distance_3_object()(p1, p2);
    const double d13 = gt.compute_squared_distance_3_object()(p1, p3);
    const double d23 = gt.compute_squared_distance_3_object()(p2, p3);
    const double min_d = (d12 <= d13 && d12 <= d23) ? d12 : (d13 <= d23 ? d13 : d23);
    const double aspect_ratio =
        4 * gt.compute_squared_area_3_object()(t) * min_d / (d12 * d13 * d23);
    *q = aspect_ratio;
    return aspect_ratio < sin_angle_sq_;
  }
  static double Sq(double x) { return x * x; }
  // The squared bounds at surface centre c: the least of the zones holding it.
  void Bounds(const Point3& c, double* radius_bound_sq, double* distance_bound_sq) const {
    const Eigen::Vector3d p(c.x(), c.y(), c.z());
    for (const FineZone& z : zones_)
      if (z.Contains(p)) {
        *radius_bound_sq = std::min(*radius_bound_sq, Sq(z.facet_size_m));
        *distance_bound_sq = std::min(*distance_bound_sq, Sq(z.facet_distance_m));
      }
  }
  // CGAL::Surface_mesher::Uniform_size_criterion.
  bool UniformSizeIsBad(const Facet& fh, double radius_bound_sq, double* q) const {
    if (radius_bound_sq == 0) {
      *q = 1;
      return false;
    }
    GT gt;
    const Point3& p1 = fh.first->vertex((fh.second + 1) & 3)->point();
    *q = radius_bound_sq /
         gt.compute_squared_distance_3_object()(p1, fh.first->get_facet_surface_center(fh.second));
    return *q < 1;
  }
  // CGAL::Surface_mesher::Curvature_size_criterion.
  bool CurvatureSizeIsBad(const Facet& fh, double distance_bound_sq, double* q) const {
    if (distance_bound_sq == 0) {
      *q = 1;
      return false;
    }
    GT gt;
    const Point3& p1 = fh.first->vertex((fh.second + 1) & 3)->point();
    const Point3& p2 = fh.first->vertex((fh.second + 2) & 3)->point();
    const Point3& p3 = fh.first->vertex((fh.second + 3) & 3)->point();
    const Point3 c = gt.construct_circumcenter_3_object()(p1, p2, p3);
    const double denom =
        gt.compute_squared_distance_3_object()(c, fh.first->get_facet_surface_center(fh.second));
    *q = denom == 0 ? 1 : distance_bound_sq / denom;
    return *q < 1;
  }

  double sin_angle_sq_ = 0, radius_bound_sq_ = 0, distance_bound_sq_ = 0;
  std::vector<FineZone> zones_;  // millimetres
};

// The implicit function in millimetres inside a ball: CGAL's predicates and our tolerances
// behave better on O(1..100) coordinates than on metres. < 0 inside the surface.
//
// Most oracle queries are dual segments of facets whose two ends are cell circumcentres, and
// each circumcentre ends the dual segments of four facets: values are remembered in a small
// direct-mapped table keyed by the exact coordinates (a cache of a pure function: it changes
// no result).
class FieldSurface {
 public:
  FieldSurface(const std::function<double(const Eigen::Vector3d&)>& f, const Point3& centre,
               double radius)
      : f_(&f), centre_(centre), radius_(radius), cache_(kCacheSize) {}
  const Point3& centre() const { return centre_; }
  double radius() const { return radius_; }
  /// Crossings are refined until the bracket is shorter than this (mm) ...
  double bracket_tolerance() const { return 1e-5 * radius_; }
  /// ... or |f| is below this (mm; f is about a signed distance): ~0.1 um.
  double value_tolerance() const { return 1e-4; }

  double operator()(const Point3& p) const {
    uint64_t bits[3];
    std::memcpy(&bits[0], &p.x(), 8);
    std::memcpy(&bits[1], &p.y(), 8);
    std::memcpy(&bits[2], &p.z(), 8);
    const uint64_t h = (bits[0] * 0x9E3779B97F4A7C15ull) ^ (bits[1] * 0xC2B2AE3D27D4EB4Full) ^
                       (bits[2] * 0x165667B19E3779F9ull);
    Entry& e = cache_[(h ^ (h >> 29)) & (kCacheSize - 1)];
    if (std::memcmp(e.bits, bits, sizeof(bits)) == 0 && !std::isnan(e.value)) return e.value;
    std::memcpy(e.bits, bits, sizeof(bits));
    e.value = (*f_)(Eigen::Vector3d(p.x(), p.y(), p.z()) * 1e-3) * 1e3;
    return e.value;
  }

 private:
  // 4096 entries of 32 bytes stay in the L2 cache; the hits are circumcentres asked for again
  // within a few insertions, so a larger table (tried: 65536) saves few evaluations and costs
  // more in cache misses than it saves.
  static constexpr size_t kCacheSize = size_t{1} << 12;
  struct Entry {
    uint64_t bits[3] = {0, 0, 0};
    double value = std::numeric_limits<double>::quiet_NaN();  // NaN: empty
  };
  const std::function<double(const Eigen::Vector3d&)>* f_;
  Point3 centre_;
  double radius_;
  mutable std::vector<Entry> cache_;
};

// The SurfaceMeshTraits_3 of FieldSurface for CGAL's Surface_mesher (file comment): where a
// segment, ray or line crosses the surface. No initial points: the caller seeds the
// triangulation with surface points of every vessel.
class FieldOracle {
 public:
  using Geom_traits = GT;
  using Point_3 = Point3;
  using Segment_3 = GT::Segment_3;
  using Ray_3 = GT::Ray_3;
  using Line_3 = GT::Line_3;
  using Intersection_point = Point3;
  using Surface_3 = FieldSurface;

  class Intersect_3 {
   public:
    CGAL::Object operator()(const FieldSurface& s, const Segment_3& seg) const {
      return Crossing(s, seg.source(), seg.target() - seg.source(), 0, 1);
    }
    CGAL::Object operator()(const FieldSurface& s, const Ray_3& ray) const {
      return Crossing(s, ray.source(), ray.to_vector(), 0, HUGE_VAL);
    }
    CGAL::Object operator()(const FieldSurface& s, const Line_3& line) const {
      return Crossing(s, line.point(), line.to_vector(), -HUGE_VAL, HUGE_VAL);
    }

   private:
    // A crossing of the surface by o + t d, t in [t0, t1] clipped to the ball.
    static CGAL::Object Crossing(const FieldSurface& s, const Point3& o, const Vector3& d,
                                 double t0, double t1) {
      // Clip to the ball: |o + t d - c|^2 = r^2.
      const Vector3 oc = o - s.centre();
      const double a = d.squared_length();
      if (!(a > 0)) return CGAL::Object();
      const double b = oc * d, c = oc.squared_length() - s.radius() * s.radius();
      const double disc = b * b - a * c;
      if (disc <= 0) return CGAL::Object();
      const double root = std::sqrt(disc);
      t0 = std::max(t0, (-b - root) / a);
      t1 = std::min(t1, (-b + root) / a);
      if (!(t0 < t1)) return CGAL::Object();
      const Point3 p0 = o + t0 * d, p1 = o + t1 * d;
      double f0 = s(p0), f1 = s(p1);
      if ((f0 < 0) == (f1 < 0)) return CGAL::Object();

      // Illinois regula falsi on u in [0, 1] along p0 -> p1, bisection every fourth step.
      const Vector3 span = p1 - p0;
      const double length = std::sqrt(span.squared_length());
      double lo = 0, hi = 1;
      int stale = 0;  // last end kept twice in a row: -1 lo, +1 hi
      for (int it = 0; it < 200; ++it) {
        const double width = (hi - lo) * length;
        double u = it % 4 == 3 ? 0.5 * (lo + hi) : (lo * f1 - hi * f0) / (f1 - f0);
        if (!(u > lo && u < hi)) u = 0.5 * (lo + hi);
        const Point3 p = p0 + u * span;
        const double fu = s(p);
        if (std::abs(fu) < s.value_tolerance() || width < s.bracket_tolerance())
          return CGAL::make_object(p);
        if ((fu < 0) == (f0 < 0)) {
          lo = u;
          f0 = fu;
          if (stale == +1) f1 *= 0.5;
          stale = +1;
        } else {
          hi = u;
          f1 = fu;
          if (stale == -1) f0 *= 0.5;
          stale = -1;
        }
      }
      return CGAL::make_object(p0 + 0.5 * (lo + hi) * span);
    }
  };

  class Construct_initial_points {
   public:
    template <typename OutputIterator>
    OutputIterator operator()(const FieldSurface&, OutputIterator out, int = 0) const {
      return out;
    }
  };

  Intersect_3 intersect_3_object() const { return {}; }
  Construct_initial_points construct_initial_points_object() const { return {}; }
  bool is_in_volume(const FieldSurface& s, const Point3& p) const { return s(p) < 0; }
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

namespace {

// True if the triangles form a closed 2-manifold: every edge in exactly two triangles, and the
// triangles around every vertex one single fan (its link one cycle).
bool IsClosedManifold(const std::vector<std::array<int, 3>>& tris, int num_vertices) {
  if (tris.empty()) return false;
  // Undirected edges: each in exactly two triangles.
  std::vector<uint64_t> edges;
  edges.reserve(3 * tris.size());
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      edges.push_back((uint64_t(std::min(a, b)) << 32) | uint64_t(std::max(a, b)));
    }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i != 2) return false;
    i = j;
  }
  // Vertex links: the opposite edges of a vertex's triangles, grouped by vertex.
  std::vector<int> start(num_vertices + 1, 0);
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) ++start[t[k] + 1];
  for (int v = 0; v < num_vertices; ++v) start[v + 1] += start[v];
  std::vector<std::pair<int, int>> links(start.back());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) links[fill[t[k]]++] = {t[(k + 1) % 3], t[(k + 2) % 3]};
  // Each link vertex must have two link neighbours, and the walk from the first link edge must
  // come back after as many steps as the link has edges.
  std::vector<std::pair<int, std::vector<int>>> adjacent;  // small: a vertex has ~6 link vertices
  auto neighbours = [&](int v) -> std::vector<int>& {
    for (auto& [w, n] : adjacent)
      if (w == v) return n;
    adjacent.push_back({v, {}});
    return adjacent.back().second;
  };
  for (int v = 0; v < num_vertices; ++v) {
    const int b = start[v], e = start[v + 1];
    if (b == e) continue;
    adjacent.clear();
    for (int i = b; i < e; ++i) {
      neighbours(links[i].first).push_back(links[i].second);
      neighbours(links[i].second).push_back(links[i].first);
    }
    for (const auto& [w, n] : adjacent)
      if (n.size() != 2) return false;
    const int first = links[b].first;
    int prev = first, cur = links[b].second;
    int steps = 1;
    while (cur != first && steps <= e - b) {
      const auto& n = neighbours(cur);
      const int next = n[0] == prev ? n[1] : n[0];
      prev = cur;
      cur = next;
      ++steps;
    }
    if (cur != first || steps != e - b) return false;
  }
  return true;
}

// CGAL's Complex_2_in_triangulation_3 keeps, for every edge of the complex, the std::set of its
// facets in a std::map, updated on every facet change; the plain (non-manifold) Surface_mesher
// never reads it. This complex keeps only what that mesher reads: the facet flags and count
// (the same bookkeeping as CGAL's change_in_complex_status otherwise). Its facets are read with
// ExtractOutward, not with CGAL's extraction, which walks the edge map.
class FacetComplex : public C2t3 {
 public:
  using C2t3::C2t3;
  void add_to_complex(const Facet& f) { Change(f.first, f.second, true); }
  void add_to_complex(Cell_handle c, int i) { Change(c, i, true); }
  void set_in_complex(const Facet& f) { Change(f.first, f.second, true); }
  void set_in_complex(Cell_handle c, int i) { Change(c, i, true); }
  void remove_from_complex(const Facet& f) { Change(f.first, f.second, false); }
  void remove_from_complex(Cell_handle c, int i) { Change(c, i, false); }

 private:
  void Change(Cell_handle c, int i, bool in_complex) {
    if (c->is_facet_on_surface(i) == in_complex) return;
    if (in_complex) {
      ++m_number_of_facets;
    } else {
      --m_number_of_facets;
    }
    c->set_facet_on_surface(i, in_complex);
    if (tr.dimension() == 3) {
      const Cell_handle c2 = c->neighbor(i);
      c2->set_facet_on_surface(c2->index(c), in_complex);
    }
    for (int j = 0; j < tr.dimension() + 1; ++j)
      if (j != i) c->vertex(j)->invalidate_c2t3_cache();
  }
};

// The facets of the complex as triangles oriented outward, with their vertices (mm scaled by
// `scale`). Each facet separates two cells whose dual-segment ends the oracle found on opposite
// sides of the surface; the facet is oriented away from the inside cell (its fourth vertex on
// the negative side). A cell is inside when its circumcentre lies in the ball and the field is
// negative there (infinite cells and circumcentres outside the ball are outside: the surface
// keeps a margin from the ball). Returns false when that does not give every facet one inside
// and one outside cell or a facet is flat: the triangles are all there, but their orientation
// is not to be trusted (the caller then uses CGAL's extraction).
bool ExtractOutward(const Tr& tr, const FieldSurface& surface, double scale,
                    std::vector<Eigen::Vector3d>* vertices, std::vector<std::array<int, 3>>* tris) {
  const double r2 = surface.radius() * surface.radius();
  auto inside = [&](const Tr::Cell_handle& c) {
    if (tr.is_infinite(c)) return false;
    const Point3& cc = c->circumcenter(tr.geom_traits());
    if (!(CGAL::squared_distance(cc, surface.centre()) < r2)) return false;
    return surface(cc) < 0;
  };
  std::size_t max_stamp = 0;
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    max_stamp = std::max(max_stamp, v->time_stamp());
  std::vector<int> index(max_stamp + 1, -1);
  auto id = [&](const Tr::Vertex_handle& v) {
    int& i = index[v->time_stamp()];
    if (i < 0) {
      i = static_cast<int>(vertices->size());
      const Point3& p = v->point();
      vertices->emplace_back(p.x() * scale, p.y() * scale, p.z() * scale);
    }
    return i;
  };
  bool oriented = true;
  for (auto f = tr.finite_facets_begin(); f != tr.finite_facets_end(); ++f) {
    if (!f->first->is_facet_on_surface(f->second)) continue;
    const Tr::Cell_handle c1 = f->first, c2 = c1->neighbor(f->second);
    const bool in1 = inside(c1), in2 = inside(c2);
    if (in1 == in2) oriented = false;
    const Tr::Cell_handle c = in1 ? c1 : c2;
    const int i = in1 ? f->second : c2->index(c1);
    Tr::Vertex_handle a = c->vertex((i + 1) & 3), b = c->vertex((i + 2) & 3), d = c->vertex((i + 3) & 3);
    if (tr.is_infinite(c)) {
      oriented = false;
    } else {
      const CGAL::Orientation o =
          CGAL::orientation(a->point(), b->point(), d->point(), c->vertex(i)->point());
      if (o == CGAL::COPLANAR) oriented = false;
      if (o == CGAL::POSITIVE) std::swap(b, d);
    }
    tris->push_back({id(a), id(b), id(d)});
  }
  return oriented;
}

// True if every directed edge of the triangles appears once and its reverse once (a closed
// surface oriented consistently), and the signed volume is positive (outward).
bool IsConsistentlyOutward(const std::vector<Eigen::Vector3d>& vertices,
                           const std::vector<std::array<int, 3>>& tris) {
  std::vector<uint64_t> directed, reversed;
  directed.reserve(3 * tris.size());
  reversed.reserve(3 * tris.size());
  double six_volume = 0;
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k) {
      const uint64_t a = uint64_t(t[k]), b = uint64_t(t[(k + 1) % 3]);
      directed.push_back((a << 32) | b);
      reversed.push_back((b << 32) | a);
    }
    six_volume += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]]));
  }
  std::sort(directed.begin(), directed.end());
  std::sort(reversed.begin(), reversed.end());
  return std::adjacent_find(directed.begin(), directed.end()) == directed.end() &&
         directed == reversed && six_volume > 0;
}

// Unit gradient of f (metres) at p by central differences.
Eigen::Vector3d UnitGradient(const std::function<double(const Eigen::Vector3d&)>& f,
                             const Eigen::Vector3d& p, double* norm) {
  const double h = 1e-6;
  Eigen::Vector3d g;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[k] = h;
    g[k] = (f(p + d) - f(p - d)) / (2 * h);
  }
  *norm = g.norm();
  return *norm > 0 ? Eigen::Vector3d(g / *norm) : Eigen::Vector3d::Zero();
}

// Moves the mesh just outside the surface, so that it encloses the lumen. With its vertices on
// the surface, a mesh lies inside it where the surface is convex (deepest inside each facet,
// between its vertices) and outside where it is concave. Each facet's deviation is sampled at
// its centroid and edge midpoints (signed distance f / |grad f|); each vertex moves outward
// along the surface normal by kEncloseMargin times the deepest inside sample of its facets
// (0 when none is inside), plus kEncloseSlack. Every facet then moves outward by at least its
// own deepest sample, so the mesh contains the lumen: a ray that passes through the lumen
// crosses the mesh (Phantom projects the crossings onto the surface, docs/phantoms.md).
constexpr double kEncloseMargin = 1.25, kEncloseSlack = 1e-6;

void EncloseSurface(const std::function<double(const Eigen::Vector3d&)>& f, TriangleMesh* mesh) {
  const size_t n = mesh->vertices.size();
  std::vector<double> most_inside(n, 0.0);
  for (const auto& t : mesh->faces) {
    const Eigen::Vector3d& a = mesh->vertices[t[0]];
    const Eigen::Vector3d& b = mesh->vertices[t[1]];
    const Eigen::Vector3d& c = mesh->vertices[t[2]];
    const Eigen::Vector3d centroid = (a + b + c) / 3.0;
    double norm = 0;
    UnitGradient(f, centroid, &norm);
    if (norm <= 0) continue;
    double lo = 0;
    // Barycentric samples on a grid of spacing 1/4 (the vertices excluded).
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; i + j <= 4; ++j) {
        if ((i == 4) || (j == 4) || (i + j == 0)) continue;
        const Eigen::Vector3d q = a + (i / 4.0) * (b - a) + (j / 4.0) * (c - a);
        lo = std::min(lo, f(q) / norm);
      }
    for (int k = 0; k < 3; ++k) most_inside[t[k]] = std::min(most_inside[t[k]], lo);
  }
  for (size_t i = 0; i < n; ++i) {
    double norm = 0;
    const Eigen::Vector3d normal = UnitGradient(f, mesh->vertices[i], &norm);
    if (norm <= 0) continue;
    mesh->vertices[i] += (kEncloseSlack - kEncloseMargin * most_inside[i]) * normal;
  }
}

}  // namespace

bool FineZone::Contains(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d a = p1 - p0;
  const double len2 = a.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - p0).dot(a) / len2, 0.0, 1.0) : 0.0;
  return (p - (p0 + s * a)).squaredNorm() <= radius_m * radius_m;
}

TriangleMesh MeshImplicit(const std::function<double(const Eigen::Vector3d&)>& f,
                          const Eigen::Vector3d& centre, double radius_m,
                          const std::vector<Eigen::Vector3d>& seed_points, const MeshSizing& sizing) {
  BIFURC_CHECK_MSG(f(centre) < 0, "mesher centre must be inside the surface");
  BIFURC_CHECK_MSG(!seed_points.empty(), "the mesher needs surface seed points");
  const Eigen::Vector3d c_mm = centre * 1e3;
  const FieldSurface surface(f, Point3(c_mm.x(), c_mm.y(), c_mm.z()), radius_m * 1e3);
  const FacetCriteria criteria(sizing);

  // The plain restricted-Delaunay refinement is almost always a closed manifold at these
  // resolutions; CGAL's manifold mode guarantees it but scans every edge of the 3D
  // triangulation (a fifth of the time). So: the plain mode first, the manifold mode from
  // scratch only if the result is not a closed manifold.
  for (const bool manifold_mode : {false, true}) {
    // Same input, same mesh: CGAL's default random (used by point location) is reseeded.
    CGAL::get_default_random() = CGAL::Random(20240611u);
    Tr tr;
    for (const auto& p : seed_points) tr.insert(Point3(p.x() * 1e3, p.y() * 1e3, p.z() * 1e3));
    SurfaceMesh sm;
    if (manifold_mode) {
      C2t3 c2t3(tr);
      CGAL::make_surface_mesh(c2t3, surface, FieldOracle(), criteria, CGAL::Manifold_tag(), 0);
      CGAL::facets_in_complex_2_to_triangle_mesh(c2t3, sm);
    } else {
      FacetComplex complex(tr);
      CGAL::make_surface_mesh(complex, surface, FieldOracle(), criteria, CGAL::Non_manifold_tag(), 0);
      TriangleMesh mesh;
      const bool oriented = ExtractOutward(tr, surface, 1e-3, &mesh.vertices, &mesh.faces);
      if (!IsClosedManifold(mesh.faces, static_cast<int>(mesh.vertices.size()))) continue;
      if (oriented && IsConsistentlyOutward(mesh.vertices, mesh.faces)) {
        // Canonical order before and after the offset: the result depends on the surface only.
        mesh = Canonical(mesh);
        EncloseSurface(f, &mesh);
        return Canonical(mesh);
      }
      // The cells did not orient the facets: CGAL's extraction, from a complex with edges.
      C2t3 c2t3(tr);
      for (auto fit = tr.finite_facets_begin(); fit != tr.finite_facets_end(); ++fit)
        if (fit->first->is_facet_on_surface(fit->second)) {
          fit->first->set_facet_on_surface(fit->second, false);
          c2t3.set_in_complex(*fit);
        }
      CGAL::facets_in_complex_2_to_triangle_mesh(c2t3, sm);
    }
    BIFURC_CHECK_MSG(sm.number_of_faces() > 0, "CGAL produced an empty mesh");
    BIFURC_CHECK_MSG(CGAL::is_closed(sm), "CGAL produced an open mesh");
    if (!PMP::is_outward_oriented(sm)) PMP::reverse_face_orientations(sm);
    // Canonical order before and after the offset: the result depends on the surface only.
    TriangleMesh mesh = Canonical(FromSurfaceMesh(sm, 1e-3));
    EncloseSurface(f, &mesh);
    return Canonical(mesh);
  }
  BIFURC_CHECK_MSG(false, "unreachable");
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
