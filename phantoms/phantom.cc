/// @file
/// Phantom: meshing through internal/mesher.h, and CGAL AABB-tree queries (rays, inside,
/// distance, slicing). CGAL stays in this file and mesher.cc.

#include "phantoms/phantom.h"
#include "phantoms/scanline_labeller.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Surface_mesh.h>

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <thread>
#include <unordered_map>

#include "phantoms/internal/mesher.h"
#include "phantoms/vessel_tree.h"
#include "pipeline/core/check.h"

namespace bifurc {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = K::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
using AabbTraits = CGAL::AABB_traits<K, Primitive>;
using AabbTree = CGAL::AABB_tree<AabbTraits>;
using Slicer = CGAL::Polygon_mesh_slicer<SurfaceMesh, K>;

Point3 ToCgal(const Eigen::Vector3d& p) { return Point3(p.x(), p.y(), p.z()); }
Eigen::Vector3d ToEigen(const Point3& p) { return {p.x(), p.y(), p.z()}; }

const std::string kAir = "air";

// Per-face data for exact-enough ray-triangle intersection (Moller-Trumbore): the face normal
// n (which side a ray comes from) and the lumen's unit normals at the three vertices (from the
// gradient of the tree's field), interpolated for the reported hit normal.
struct Tri {
  Eigen::Vector3d a, e1, e2, n;
  Eigen::Vector3d na, nb, nc;
};

// Unit outward normal of the lumen at p: the normalised gradient of the field (central
// differences); zero where the gradient vanishes.
Eigen::Vector3d FieldNormal(const TreeField& field, const Eigen::Vector3d& p) {
  const double h = 1e-6;
  Eigen::Vector3d g;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[k] = h;
    g[k] = field(p + d) - field(p - d);
  }
  const double norm = g.norm();
  return norm > 0 ? Eigen::Vector3d(g / norm) : Eigen::Vector3d::Zero();
}

}  // namespace

namespace {

uint64_t NextPhantomUid() {
  static std::atomic<uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

// The result of Moller-Trumbore for one triangle (ok: accepted with its small inclusive
// tolerance; edge hits are deduplicated by the caller).
struct TriHit {
  bool ok = false;
  double u = 0, v = 0, t = 0, det = 0;
};

TriHit IntersectTri(const Tri& tri, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_t) {
  TriHit r;
  const Eigen::Vector3d pv = d.cross(tri.e2);
  r.det = tri.e1.dot(pv);
  if (std::abs(r.det) < 1e-30) return r;
  const double inv = 1.0 / r.det;
  const Eigen::Vector3d tv = o - tri.a;
  r.u = tv.dot(pv) * inv;
  const Eigen::Vector3d qv = tv.cross(tri.e1);
  r.v = d.dot(qv) * inv;
  const double eps = 1e-9;
  if (r.u < -eps || r.v < -eps || r.u + r.v > 1 + eps) return r;
  r.t = tri.e2.dot(qv) * inv;
  if (r.t <= 0 || r.t > max_t) return r;
  r.ok = true;
  return r;
}

// True when an accepted hit is far enough inside the triangle, in front of the origin and
// short of max_t that CGAL's exact ray (segment) test surely intersects it too: the
// barycentric margins dwarf Moller-Trumbore's rounding unless the ray grazes the plane.
bool SurelyInside(const Tri& tri, const TriHit& h, double max_t) {
  const double margin = 1e-7, margin_t = 1e-9;
  return std::abs(h.det) >= 1e-6 * tri.e1.norm() * tri.e2.norm() && h.u >= margin && h.v >= margin &&
         h.u + h.v <= 1 - margin && h.t >= margin_t && (!std::isfinite(max_t) || h.t <= max_t - margin_t);
}

// Moves a tree's mesh crossings along the ray onto its lumen surface (the field's zero set):
// the mesh encloses the lumen (internal/mesher.h), so between a mesh entry and the next exit
// the field dips below zero where the ray passes through the lumen, and each of its two roots
// there is found by bracketing and the Illinois variant of regula falsi to kRootTolerance;
// a pair whose interval never reaches the lumen (a ray grazing the mesh outside the lumen's
// silhouette) is dropped. A crossing without its partner (the ray starts inside the mesh, or
// its exit lies beyond max_t) is moved to the root next to it. Where no root is found within
// kRootSearch of a crossing (beyond a cut mesh's caps, outside the extent it was meshed for)
// the mesh crossing is kept. `hits` holds the tree's crossings sorted by distance; the
// result is sorted too. Normals stay those interpolated on the mesh face.
class RayOnField {
 public:
  RayOnField(const TreeField& field, const Eigen::Vector3d& o, const Eigen::Vector3d& d)
      : field_(field), o_(o), d_(d) {}
  double operator()(double t) const { return field_(o_ + t * d_); }

  // A root of F in [lo, hi] given F(lo) = flo, F(hi) = fhi of opposite signs.
  double Root(double lo, double flo, double hi, double fhi) const {
    int stale = 0;  // last end kept twice in a row: -1 lo, +1 hi
    for (int it = 0; it < 60; ++it) {
      double t = it % 4 == 3 ? 0.5 * (lo + hi) : (lo * fhi - hi * flo) / (fhi - flo);
      if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
      const double ft = (*this)(t);
      if (std::abs(ft) < kRootTolerance || hi - lo < kRootTolerance) return t;
      if ((ft < 0) == (flo < 0)) {
        lo = t;
        flo = ft;
        if (stale == +1) fhi *= 0.5;
        stale = +1;
      } else {
        hi = t;
        fhi = ft;
        if (stale == -1) flo *= 0.5;
        stale = -1;
      }
    }
    return 0.5 * (lo + hi);
  }

  // The root next to t0 (F(t0) = f0) searched in direction `dir` (+1 / -1) within kRootSearch,
  // or NaN. First the Newton step from the slope |n . d| the mesh normal gives (a sign change
  // there brackets an odd number of roots, in practice the one), then steps that cannot jump
  // over a root: the field changes by at most kLipschitz per metre (about a signed distance;
  // the gradient of an elliptical lumen's field is at most sqrt(a_w / a_h) < 2 along its
  // short axis), so no root lies within |F| / kLipschitz of a point.
  double RootFrom(double t0, double f0, int dir, double slope) const {
    const double newton = t0 + dir * 1.1 * std::abs(f0) / std::max(slope, 0.1);
    if (std::abs(newton - t0) < kRootSearch) {
      const double fn = (*this)(newton);
      if ((fn < 0) != (f0 < 0)) return dir > 0 ? Root(t0, f0, newton, fn) : Root(newton, fn, t0, f0);
    }
    double t_prev = t0, f_prev = f0;
    for (int it = 0; it < 200 && std::abs(t_prev - t0) < kRootSearch; ++it) {
      const double t = t_prev + dir * std::max(std::abs(f_prev) / kLipschitz, 2 * kRootTolerance);
      const double f = (*this)(t);
      if ((f < 0) != (f_prev < 0)) return dir > 0 ? Root(t_prev, f_prev, t, f) : Root(t, f, t_prev, f_prev);
      t_prev = t;
      f_prev = f;
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

  static constexpr double kRootTolerance = 1e-7;  // 0.1 um, on the field (about a distance) or the bracket
  static constexpr double kRootSearch = 2e-3;     // how far from a mesh crossing a root is sought
  static constexpr double kLipschitz = 2;

 private:
  const TreeField& field_;
  Eigen::Vector3d o_, d_;
};

// The lumen crossings of F on [a, b] (F(a) = fa, F(b) = fb) by a march whose steps cannot
// jump over a dip deeper than kStep kLipschitz / 2 (0.05 mm): max(|F| / kLipschitz, kStep),
// each sign change then refined by regula falsi. Appends (t, entering) to `out`.
void MarchCrossings(const RayOnField& F, double a, double fa, double b, std::vector<std::pair<double, bool>>* out) {
  constexpr double kStep = 0.05e-3;
  double t = a, f = fa;
  while (t < b) {
    const double tn = std::min(b, t + std::max(std::abs(f) / RayOnField::kLipschitz, kStep));
    const double fn = F(tn);
    if ((fn < 0) != (f < 0)) out->push_back({F.Root(t, f, tn, fn), fn < 0});
    t = tn;
    f = fn;
  }
}

// The entry of the lumen on [a, b] from a (dir +1) or its exit from b (dir -1): F(t0) = f0 >= 0
// at that end, steps toward the lumen until F changes sign, each the secant of the last two
// values (the first from the slope |n . d| of the mesh normal), each at most half the way to
// the far end; then regula falsi in the last step. False when that does not reach the lumen
// in 6 steps.
bool NewtonCrossing(const RayOnField& F, double a, double b, double t0, double f0, double slope, int dir,
                    double* t) {
  double tp = t0, fp = f0, step = f0 / std::max(slope, 0.05);
  for (int it = 0; it < 6; ++it) {
    // At most half the way to the interval's far end.
    const double room = dir > 0 ? b - tp : tp - a;
    const double tn = tp + dir * std::min(step, 0.5 * room);
    const double fn = F(tn);
    if (fn < 0) {
      *t = dir > 0 ? F.Root(tp, fp, tn, fn) : F.Root(tn, fn, tp, fp);
      return true;
    }
    if (fn < RayOnField::kRootTolerance) {  // on the surface, reached from outside
      *t = tn;
      return true;
    }
    if (!(fn < fp)) return false;
    step = std::abs(tn - tp) * fn / (fp - fn);
    tp = tn;
    fp = fn;
  }
  return false;
}

void ProjectOntoField(const TreeField& field, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_t,
                      std::vector<RayHit>* hits, size_t first) {
  const RayOnField F(field, o, d);
  constexpr double kOn = RayOnField::kRootTolerance;
  // The field at each mesh crossing; an exit followed by an entry both inside the lumen is a
  // fold of the mesh into it (a coarse mesh at a junction's crotch), not a gap: both dropped.
  // Per-thread scratch (no allocation per ray).
  thread_local std::vector<RayHit> in;
  thread_local std::vector<double> fin;
  thread_local std::vector<std::pair<double, bool>> marched;
  in.clear();
  fin.clear();
  for (size_t k = first; k < hits->size(); ++k) {
    const RayHit& h = (*hits)[k];
    const double f = F(h.distance_m);
    if (h.entering && f < -kOn && !in.empty() && !in.back().entering && fin.back() < -kOn) {
      in.pop_back();
      fin.pop_back();
      continue;
    }
    in.push_back(h);
    fin.push_back(f);
  }
  hits->resize(first);
  auto keep = [&](const RayHit& h, double t) {
    if (std::isnan(t)) {
      hits->push_back(h);  // no root near it: the mesh crossing
      return;
    }
    if (!(t > 0 && t <= max_t)) return;
    RayHit moved = h;
    moved.distance_m = t;
    moved.point_L = o + t * d;
    hits->push_back(moved);
  };
  auto single = [&](const RayHit& h, double f) {
    // Entering: the lumen lies ahead (f >= 0 here) or behind (f < 0); leaving, the reverse.
    const int dir = (f >= 0) == h.entering ? +1 : -1;
    keep(h, F.RootFrom(h.distance_m, f, dir, std::abs(h.normal_L.dot(d))));
  };
  for (size_t i = 0; i < in.size();) {
    const RayHit& a = in[i];
    if (!(a.entering && i + 1 < in.size() && !in[i + 1].entering)) {
      single(a, fin[i]);
      ++i;
      continue;
    }
    const RayHit& b = in[i + 1];
    const double ta = a.distance_m, tb = b.distance_m;
    double fa = fin[i], fb = fin[i + 1];
    i += 2;
    const double sa = std::abs(a.normal_L.dot(d)), sb = std::abs(b.normal_L.dot(d));
    // An end inside the lumen (the mesh does not quite enclose it there): its root lies beyond
    // that end, the other between the two ends if that one is outside. An end on the surface
    // to the root tolerance counts as outside.
    if (fa < -kOn || fb < -kOn) {
      keep(a, fa < 0 ? F.RootFrom(ta, fa, -1, sa) : F.Root(ta, fa, tb, fb));
      keep(b, fb < 0 ? F.RootFrom(tb, fb, +1, sb) : F.Root(ta, fa, tb, fb));
      continue;
    }
    fa = std::max(fa, 0.0);
    fb = std::max(fb, 0.0);
    // Entered and left through faces of one vessel: one lumen chord, its ends found from the
    // mesh crossings. Otherwise (or when that fails) the mesh chord may hold two lumens of the
    // tree with a gap between them (near a junction, where one enclosing mesh chord can span
    // both): the march finds every crossing.
    double e = 0, x = 0;
    if (a.structure_id == b.structure_id && NewtonCrossing(F, ta, tb, ta, fa, sa, +1, &e) &&
        NewtonCrossing(F, ta, tb, tb, fb, sb, -1, &x) && e < x) {
      keep(a, e);
      keep(b, x);
      continue;
    }
    marched.clear();
    MarchCrossings(F, ta, fa, tb, &marched);
    for (size_t k = 0; k < marched.size(); ++k) {
      const auto& [t, entering] = marched[k];
      RayHit h = entering ? a : b;
      if (k > 0 && k + 1 < marched.size()) {
        // A crossing between the mesh's two: the vessel and the normal from the field there.
        const Eigen::Vector3d p = o + t * d;
        h.structure_id = field.NearestVesselId(p);
        h.normal_L = FieldNormal(field, p);
        h.entering = entering;
      }
      keep(h, t);
    }
  }
  std::stable_sort(hits->begin() + first, hits->end(),
                   [](const RayHit& x, const RayHit& y) { return x.distance_m < y.distance_m; });
}

// The triangles of each vessel tree that cross one image plane (z_I = 0 of X_LI), in the order
// of the tree's primitives, binned by their extent along x_I. Per thread (PrepareSlice).
struct SliceIndex {
  uint64_t owner = 0;  // Impl::uid, 0: none
  Eigen::Matrix<double, 3, 4> key = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Vector3d c = Eigen::Vector3d::Zero(), ex = Eigen::Vector3d::Zero(),
                  ey = Eigen::Vector3d::Zero(), ez = Eigen::Vector3d::Zero();
  struct Tree {
    std::vector<int> faces;       // candidate faces, in primitive order
    std::vector<double> lo, hi;   // x_I extent of each, padded
    std::vector<int> bin_begin;   // CSR: bin b holds items[bin_begin[b] .. bin_begin[b + 1])
    std::vector<int> items;       // indices into faces, ascending within a bin
    double x0 = 0, x1 = 0, inv_w = 0;
    int bins = 0;
    int BinOf(double x) const {
      return std::clamp(static_cast<int>(std::floor((x - x0) * inv_w)), 0, bins - 1);
    }
  };
  std::vector<Tree> trees;
  // The vessel crossings of the plane's lines cast so far (Impl::AddVesselHits), by x_I in
  // nanometres: distances from the line's start above the vessels, line_hits[begin, end).
  struct Line {
    static constexpr int kTrees = 4;  // lines of phantoms with more trees are not kept
    size_t begin[kTrees] = {}, end[kTrees] = {};
    bool cast[kTrees] = {};
  };
  std::unordered_map<int64_t, Line> lines;
  std::vector<RayHit> line_hits;
};
thread_local SliceIndex t_slice;
thread_local bool t_slice_enabled = true;

// Rays this close to the plane and to y_I (over the length they can meet a mesh) are answered
// from the index; a triangle is a candidate when it comes within kSlicePad of the plane and its
// padded x_I extent holds the ray's.
constexpr double kSlicePad = 1e-9, kSliceRayTolerance = 1e-10;

}  // namespace

struct Phantom::Impl {
  struct TreeData {
    TriangleMesh mesh;
    std::vector<Eigen::Vector3d> vertex_normals;
    std::vector<int> face_vessel;
    std::vector<Tri> tris;
    SurfaceMesh sm;
    std::unique_ptr<AabbTree> aabb;
    std::unique_ptr<TreeField> field;
  };
  PhantomScene scene;
  MeshExtent extent;
  std::vector<std::unique_ptr<TreeData>> trees;
  std::vector<StructureInfo> structures;
  Eigen::AlignedBox3d bounds;
  // Names this Impl for the per-thread slice index (an address could be reused).
  const uint64_t uid = NextPhantomUid();

  // The vessel crossings of tree `only_tree` (all: -1).
  void AddVesselHits(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_t,
                     std::vector<RayHit>* hits, int only_tree = -1) const;
  // The vessel crossings of one ray (AddVesselHits without the slice cache): the slice index's
  // candidates when `slice` is set (the ray in its plane at x_I = x_ray), else the AABB trees.
  void RayHits(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_t, const SliceIndex* slice,
               double x_ray, std::vector<RayHit>* hits, int only_tree = -1) const;
  void AddAnalyticHits(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_t,
                       unsigned targets, std::vector<RayHit>* hits) const;
  int TreeContaining(const Eigen::Vector3d& p) const;
};

namespace {

// Points on the lumen surface, spaced along each vessel, by bisection of the tree field along
// radial lines: they seed the mesher so that no part of a long thin tree is missed.
std::vector<Eigen::Vector3d> SurfaceSeeds(const VesselTree& tree, const TreeField& field,
                                          double spacing_m) {
  std::vector<Eigen::Vector3d> seeds;
  for (const Vessel& v : tree.vessels) {
    for (size_t i = 0; i + 1 < v.nodes.size(); ++i) {
      const CentrelineNode& a = v.nodes[i];
      const CentrelineNode& b = v.nodes[i + 1];
      const Eigen::Vector3d seg = b.p_L - a.p_L;
      const Eigen::Vector3d t = seg.normalized();
      const Eigen::Vector3d w = t.cross(Eigen::Vector3d::UnitZ()).normalized();
      const Eigen::Vector3d h = w.cross(t);
      const int n = std::max(1, static_cast<int>(std::ceil(seg.norm() / spacing_m)));
      for (int k = 0; k < n; ++k) {
        const double s = (k + 0.5) / n;
        const Eigen::Vector3d c = a.p_L + s * seg;
        const double r = 3 * std::max({a.semi_width_m, a.semi_height_m, b.semi_width_m,
                                       b.semi_height_m});
        if (field(c) >= 0) continue;
        for (int j = 0; j < 3; ++j) {
          const double ang = 2 * M_PI * (j + 0.37 * (k % 3)) / 3.0;
          const Eigen::Vector3d dir = std::cos(ang) * w + std::sin(ang) * h;
          double lo = 0, hi = r;
          if (field(c + hi * dir) <= 0) continue;
          for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            (field(c + mid * dir) < 0 ? lo : hi) = mid;
          }
          seeds.push_back(c + 0.5 * (lo + hi) * dir);
        }
      }
    }
  }
  return seeds;
}

// The tree cut to y_L in [lo, hi]: every vessel polyline clipped there (nodes interpolated at
// the cuts), each part inside the range a vessel of its own with the original's id; parts
// shorter than 1 um are dropped.
VesselTree ClipTree(const VesselTree& tree, double lo, double hi) {
  VesselTree out = tree;
  out.vessels.clear();
  auto lerp = [](const CentrelineNode& a, const CentrelineNode& b, double y) {
    const double f = (y - a.p_L.y()) / (b.p_L.y() - a.p_L.y());
    return CentrelineNode{a.p_L + f * (b.p_L - a.p_L),
                          a.semi_width_m + f * (b.semi_width_m - a.semi_width_m),
                          a.semi_height_m + f * (b.semi_height_m - a.semi_height_m)};
  };
  auto inside = [&](const CentrelineNode& n) { return n.p_L.y() >= lo && n.p_L.y() <= hi; };
  for (const Vessel& v : tree.vessels) {
    Vessel part = v;
    part.nodes.clear();
    auto flush = [&]() {
      double length = 0;
      for (size_t i = 1; i < part.nodes.size(); ++i)
        length += (part.nodes[i].p_L - part.nodes[i - 1].p_L).norm();
      if (part.nodes.size() >= 2 && length > 1e-6) out.vessels.push_back(part);
      part.nodes.clear();
    };
    auto add = [&](const CentrelineNode& n) {
      if (part.nodes.empty() || (n.p_L - part.nodes.back().p_L).norm() > 1e-9) part.nodes.push_back(n);
    };
    for (size_t i = 0; i < v.nodes.size(); ++i) {
      const CentrelineNode& n = v.nodes[i];
      if (i > 0) {
        // Cuts of the segment from the previous node, in order along it.
        const CentrelineNode& m = v.nodes[i - 1];
        std::vector<double> cuts;
        for (const double y : {lo, hi})
          if ((m.p_L.y() - y) * (n.p_L.y() - y) < 0) cuts.push_back(y);
        if (cuts.size() == 2 && std::abs(cuts[1] - m.p_L.y()) < std::abs(cuts[0] - m.p_L.y()))
          std::swap(cuts[0], cuts[1]);
        for (const double y : cuts) {
          const bool entering = part.nodes.empty();
          add(lerp(m, n, y));
          if (!entering) flush();
        }
      }
      if (inside(n)) add(n);
    }
    flush();
  }
  BIFURC_CHECK_MSG(!out.vessels.empty(), "tree '" << tree.name << "' has no part in the mesh extent");
  return out;
}

// The number of processors this process may run on.
int UsableProcessors() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return 1;
  return std::max(1, CPU_COUNT(&set));
}

// Closest distance between segments p0-p1 and q0-q1 (Ericson, Real-Time Collision Detection,
// 5.1.9).
double SegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                       const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-30 && e <= 1e-30) return r.norm();
  if (a <= 1e-30) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-30) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

// The fine zones of a tree (internal/mesher.h): around every centreline segment that comes
// within `gap_m` (wall to wall, by the segments' largest semi-axes) of a segment of another
// vessel of the tree, or whose lumen is thinner than `thin_m` (a semi-axis), a capsule of its
// largest semi-axis plus the gap and the blend radius: the junctions (a branch's first segment
// touches its parent's last), the stretch where two branches run side by side, and thin
// vessels, where a coarse mesh could join, cut or miss lumens.
std::vector<internal::FineZone> FineZones(const VesselTree& tree, const MeshConfig& mesh) {
  std::vector<internal::FineZone> zones;
  const double gap_m = mesh.fine_gap_mm * 1e-3, size_m = mesh.facet_size_mm * 1e-3;
  const double distance_m = mesh.facet_distance_mm * 1e-3;
  auto semi = [](const CentrelineNode& a, const CentrelineNode& b) {
    return std::max({a.semi_width_m, a.semi_height_m, b.semi_width_m, b.semi_height_m});
  };
  for (size_t va = 0; va < tree.vessels.size(); ++va) {
    const std::vector<CentrelineNode>& na = tree.vessels[va].nodes;
    for (size_t i = 0; i + 1 < na.size(); ++i) {
      const double ra = semi(na[i], na[i + 1]);
      bool crowded = false;
      for (size_t vb = 0; vb < tree.vessels.size() && !crowded; ++vb) {
        if (vb == va) continue;
        const std::vector<CentrelineNode>& nb = tree.vessels[vb].nodes;
        for (size_t j = 0; j + 1 < nb.size() && !crowded; ++j)
          crowded = SegmentDistance(na[i].p_L, na[i + 1].p_L, nb[j].p_L, nb[j + 1].p_L) - ra -
                        semi(nb[j], nb[j + 1]) <
                    gap_m;
      }
      const double radius = ra + gap_m + tree.blend_m;
      if (crowded)
        zones.push_back({na[i].p_L, na[i + 1].p_L, radius, mesh.fine_facet_size_mm * 1e-3,
                         mesh.fine_facet_distance_mm * 1e-3});
      // A thin lumen: facets no larger than its smallest semi-axis.
      const double thinnest = std::min({na[i].semi_width_m, na[i].semi_height_m, na[i + 1].semi_width_m,
                                        na[i + 1].semi_height_m});
      if (thinnest < size_m) zones.push_back({na[i].p_L, na[i + 1].p_L, radius, thinnest, distance_m});
    }
  }
  return zones;
}

// Meshes one tree (its part inside `extent`): the implicit function inside a ball around it,
// seeded with surface points along every vessel.
TriangleMesh MeshTree(const VesselTree& tree, const TreeField& full_field, const MeshConfig& mesh,
                      const MeshExtent& extent, const std::atomic<bool>* cancel) {
  // Cut the tree a margin beyond the extent: segments that far away change no field value
  // near the surface inside it, so the meshed surface there is the whole tree's.
  std::unique_ptr<VesselTree> clipped;
  std::unique_ptr<TreeField> clipped_field;
  const VesselTree* t = &tree;
  const TreeField* field = &full_field;
  if (!extent.IsWhole()) {
    const double margin = full_field.cut_margin_m();
    clipped = std::make_unique<VesselTree>(
        ClipTree(tree, extent.y_min_m - margin, extent.y_max_m + margin));
    clipped_field = std::make_unique<TreeField>(*clipped);
    t = clipped.get();
    field = clipped_field.get();
  }
  const Vessel& root = t->vessels.front();
  const Eigen::Vector3d centre = root.nodes[root.nodes.size() / 2].p_L;
  const Eigen::Vector3d lo = field->box_min(), hi = field->box_max();
  double radius = 0;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                                 (c & 4) ? hi.z() : lo.z());
    radius = std::max(radius, (corner - centre).norm());
  }
  radius += 0.005 + t->blend_m;
  internal::MeshSizing sizing;
  sizing.facet_angle_deg = mesh.facet_angle_deg;
  sizing.facet_size_m = mesh.facet_size_mm * 1e-3;
  sizing.facet_distance_m = mesh.facet_distance_mm * 1e-3;
  sizing.fine_zones = FineZones(*t, mesh);
  const double size_m = std::min(sizing.facet_size_m, mesh.fine_facet_size_mm * 1e-3);
  const auto seeds = SurfaceSeeds(*t, *field, std::max(4 * size_m, 0.004));
  // The mesher's only callback is the field: it checks `cancel` every 4096 evaluations (well
  // under a millisecond) and unwinds the mesher with PhantomBuildCancelled.
  unsigned evaluations = 0;
  return internal::MeshImplicit(
      [field, cancel, &evaluations](const Eigen::Vector3d& p) {
        if (cancel != nullptr && (++evaluations & 4095u) == 0 && cancel->load(std::memory_order_relaxed))
          throw PhantomBuildCancelled();
        return (*field)(p);
      },
      centre, radius, seeds, sizing);
}

}  // namespace

bool MeshExtent::IsWhole() const { return !std::isfinite(y_min_m) && !std::isfinite(y_max_m); }

Phantom Phantom::Build(const PhantomScene& scene, const MeshConfig& mesh, const MeshExtent& extent,
                       const std::atomic<bool>* cancel) {
  return Assemble(scene, extent, [&](int ti, const TreeField& field) {
    TreeSurface t;
    t.mesh = MeshTree(scene.trees[ti], field, mesh, extent, cancel);
    return t;
  });
}

Phantom Phantom::FromSurfaces(const PhantomScene& scene, const MeshExtent& extent,
                              std::vector<TreeSurface> trees) {
  BIFURC_CHECK_MSG(trees.size() == scene.trees.size(),
                   trees.size() << " tree surfaces for " << scene.trees.size() << " vessel trees");
  for (const TreeSurface& t : trees) {
    const TriangleMesh& m = t.mesh;
    BIFURC_CHECK_MSG(!m.vertices.empty() && !m.faces.empty(), "an empty tree mesh");
    for (const auto& f : m.faces)
      for (int v : f)
        BIFURC_CHECK_MSG(v >= 0 && static_cast<size_t>(v) < m.vertices.size(),
                         "face vertex " << v << " of a mesh with " << m.vertices.size() << " vertices");
    BIFURC_CHECK_MSG(t.vertex_normals.empty() || t.vertex_normals.size() == m.vertices.size(),
                     t.vertex_normals.size() << " vertex normals for " << m.vertices.size() << " vertices");
    BIFURC_CHECK_MSG(t.face_vessel_ids.empty() || t.face_vessel_ids.size() == m.faces.size(),
                     t.face_vessel_ids.size() << " face vessel ids for " << m.faces.size() << " faces");
  }
  return Assemble(scene, extent, [&](int ti, const TreeField&) { return std::move(trees[ti]); });
}

TreeSurface Phantom::tree_surface(int i) const {
  const Impl::TreeData& t = *impl_->trees.at(i);
  return {t.mesh, t.vertex_normals, t.face_vessel};
}

Phantom Phantom::Assemble(const PhantomScene& scene, const MeshExtent& extent,
                          const std::function<TreeSurface(int, const TreeField&)>& mesh_tree) {
  BIFURC_CHECK_MSG(!(extent.y_min_m >= extent.y_max_m),
                   "empty mesh extent [" << extent.y_min_m << ", " << extent.y_max_m << "]");
  auto impl = std::make_unique<Impl>();
  impl->scene = scene;
  impl->extent = extent;
  impl->bounds.setEmpty();
  const int num_trees = static_cast<int>(scene.trees.size());
  std::vector<std::unique_ptr<TreeField>> fields;
  for (const VesselTree& tree : scene.trees) fields.push_back(std::make_unique<TreeField>(tree));

  // Mesh each tree and build its query structures, one thread per tree when more than one
  // processor is usable. Each tree's mesh depends on its tree only (internal/mesher.h), so the
  // bytes do not depend on the threads.
  std::vector<std::unique_ptr<Impl::TreeData>> trees(num_trees);
  auto build_tree = [&](int ti) {
    auto td = std::make_unique<Impl::TreeData>();
    TreeSurface surface = mesh_tree(ti, *fields[ti]);
    td->mesh = std::move(surface.mesh);
    td->field = std::move(fields[ti]);
    const TreeField& field = *td->field;

    // Per-vertex lumen normal and per-face vessel id (from the field unless given), triangle
    // data, CGAL structures.
    td->vertex_normals = std::move(surface.vertex_normals);
    const bool given_normals = !td->vertex_normals.empty();
    td->vertex_normals.reserve(td->mesh.vertices.size());
    // Room for the whole mesh at once (a closed triangle mesh has 3/2 edges per face).
    td->sm.reserve(td->mesh.vertices.size(), 3 * td->mesh.faces.size() / 2, td->mesh.faces.size());
    for (const auto& v : td->mesh.vertices) {
      td->sm.add_vertex(ToCgal(v));
      if (!given_normals) td->vertex_normals.push_back(FieldNormal(field, v));
    }
    td->face_vessel = std::move(surface.face_vessel_ids);
    const bool given_ids = !td->face_vessel.empty();
    const std::vector<Eigen::Vector3d>& vertex_normals = td->vertex_normals;
    td->tris.reserve(td->mesh.faces.size());
    if (!given_ids) td->face_vessel.reserve(td->mesh.faces.size());
    for (const auto& f : td->mesh.faces) {
      const Eigen::Vector3d& a = td->mesh.vertices[f[0]];
      const Eigen::Vector3d& b = td->mesh.vertices[f[1]];
      const Eigen::Vector3d& c = td->mesh.vertices[f[2]];
      if (!given_ids) td->face_vessel.push_back(field.NearestVesselId((a + b + c) / 3.0));
      const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
      auto or_face = [&n](const Eigen::Vector3d& m) { return m.squaredNorm() > 0 ? m : n; };  // degenerate gradient
      Tri tri{a, b - a, c - a, n, or_face(vertex_normals[f[0]]), or_face(vertex_normals[f[1]]),
              or_face(vertex_normals[f[2]])};
      td->tris.push_back(tri);
      const auto fi = td->sm.add_face(SurfaceMesh::Vertex_index(f[0]),
                                      SurfaceMesh::Vertex_index(f[1]),
                                      SurfaceMesh::Vertex_index(f[2]));
      BIFURC_CHECK(fi != SurfaceMesh::null_face());
      BIFURC_CHECK(static_cast<size_t>(fi.idx()) + 1 == td->tris.size());
    }
    td->aabb = std::make_unique<AabbTree>(faces(td->sm).first, faces(td->sm).second, td->sm);
    td->aabb->build();
    td->aabb->accelerate_distance_queries();
    trees[ti] = std::move(td);
  };
  if (num_trees > 1 && UsableProcessors() > 1) {
    std::vector<std::exception_ptr> errors(num_trees);
    std::vector<std::thread> threads;
    for (int ti = 0; ti < num_trees; ++ti)
      threads.emplace_back([&, ti]() {
        try {
          build_tree(ti);
        } catch (...) {
          errors[ti] = std::current_exception();
        }
      });
    for (std::thread& th : threads) th.join();
    for (const auto& e : errors)
      if (e) std::rethrow_exception(e);
  } else {
    for (int ti = 0; ti < num_trees; ++ti) build_tree(ti);
  }

  for (int ti = 0; ti < num_trees; ++ti) {
    for (const auto& v : trees[ti]->mesh.vertices) impl->bounds.extend(v);
    for (const Vessel& v : scene.trees[ti].vessels)
      impl->structures.push_back({v.id, v.name, StructureKind::kVessel, v.material, ti, v.kind});
    impl->trees.push_back(std::move(trees[ti]));
  }
  for (const TissueLayer& l : scene.layers)
    impl->structures.push_back({l.id, l.name, StructureKind::kLayer, l.material, -1, {}});
  for (const SphereStructure& b : scene.bones)
    impl->structures.push_back({b.id, b.name, StructureKind::kBone, b.material, -1, {}});
  for (const SphereStructure& p : scene.plaques)
    impl->structures.push_back({p.id, p.name, StructureKind::kPlaque, p.material, -1, {}});
  std::sort(impl->structures.begin(), impl->structures.end(),
            [](const StructureInfo& a, const StructureInfo& b) { return a.id < b.id; });
  for (size_t i = 1; i < impl->structures.size(); ++i)
    BIFURC_CHECK_MSG(impl->structures[i].id != impl->structures[i - 1].id,
                     "duplicate structure id " << impl->structures[i].id);
  return Phantom(std::move(impl));
}

Phantom::Phantom(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Phantom::Phantom(Phantom&&) noexcept = default;
Phantom& Phantom::operator=(Phantom&&) noexcept = default;
Phantom::~Phantom() = default;

const PhantomScene& Phantom::scene() const { return impl_->scene; }
const MeshExtent& Phantom::mesh_extent() const { return impl_->extent; }
const std::vector<StructureInfo>& Phantom::structures() const { return impl_->structures; }
const StructureInfo& Phantom::structure(int id) const {
  for (const auto& s : impl_->structures)
    if (s.id == id) return s;
  BIFURC_CHECK_MSG(false, "no structure with id " << id);
}
const TriangleMesh& Phantom::tree_mesh(int i) const { return impl_->trees.at(i)->mesh; }
const std::vector<int>& Phantom::face_vessel_ids(int i) const {
  return impl_->trees.at(i)->face_vessel;
}
int Phantom::num_trees() const { return static_cast<int>(impl_->trees.size()); }
Eigen::AlignedBox3d Phantom::vessel_bounds() const { return impl_->bounds; }

void Phantom::Impl::AddVesselHits(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                  double max_t, std::vector<RayHit>* hits, int only_tree) const {
  // The slice index of this thread, if it is this phantom's and the ray lies in its plane
  // along y_I (PrepareSlice): then only the triangles whose x_I extent holds the ray's are
  // tested, in the tree's primitive order (the order in which CGAL lists them), and a hit near
  // a triangle's edge or the ray's ends is confirmed by CGAL's exact test as before. Same hits.
  const int num_trees = static_cast<int>(trees.size());
  if (t_slice.owner == uid && !bounds.isEmpty() && num_trees <= SliceIndex::Line::kTrees) {
    const double reach = std::min(max_t, (o - bounds.center()).norm() + 0.5 * bounds.diagonal().norm());
    const Eigen::Vector3d oc = o - t_slice.c;
    if (std::abs(oc.dot(t_slice.ez)) + reach * std::abs(d.dot(t_slice.ez)) <= kSliceRayTolerance &&
        reach * std::abs(d.dot(t_slice.ex)) <= kSliceRayTolerance && d.dot(t_slice.ey) > 0) {
      // Such rays along one line of the plane (a scanline and the label-mask column on it)
      // share its crossings: they are cast once per tree, from above the vessels along the
      // plane's line at that x_I (to 1 nm), and kept per thread with the slice; each ray takes
      // those past its origin and within its length.
      const int64_t key = std::llround(oc.dot(t_slice.ex) * 1e9);
      const Eigen::Vector3d ey = t_slice.ey;
      const Eigen::Vector3d line = t_slice.c + (static_cast<double>(key) * 1e-9) * t_slice.ex;
      SliceIndex::Line& entry = t_slice.lines[key];
      const double s_start = (bounds.center() - line).dot(ey) - 0.5 * bounds.diagonal().norm() - 1e-3;
      const double s0 = (o - line).dot(ey) - s_start;  // the ray's origin on the cached ray
      for (int ti = 0; ti < num_trees; ++ti) {
        if (only_tree >= 0 && ti != only_tree) continue;
        if (!entry.cast[ti]) {
          entry.begin[ti] = t_slice.line_hits.size();
          RayHits(line + s_start * ey, ey, std::numeric_limits<double>::infinity(), &t_slice,
                  static_cast<double>(key) * 1e-9, &t_slice.line_hits, ti);
          entry.end[ti] = t_slice.line_hits.size();
          entry.cast[ti] = true;
        }
        for (size_t k = entry.begin[ti]; k < entry.end[ti]; ++k) {
          const RayHit& h = t_slice.line_hits[k];
          const double t = h.distance_m - s0;
          if (!(t > 0 && t <= max_t)) continue;
          RayHit r = h;
          r.distance_m = t;
          r.point_L = o + t * d;
          hits->push_back(r);
        }
      }
      return;
    }
  }
  RayHits(o, d, max_t, nullptr, 0, hits, only_tree);
}

void Phantom::Impl::RayHits(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_t,
                            const SliceIndex* slice, double x_ray, std::vector<RayHit>* hits,
                            int only_tree) const {
  thread_local std::vector<SurfaceMesh::Face_index> faces_hit;
  for (int ti = 0; ti < static_cast<int>(trees.size()); ++ti) {
    if (only_tree >= 0 && ti != only_tree) continue;
    const TreeData& td = *trees[ti];
    const size_t first = hits->size();
    auto add = [&](int f, const TriHit& r) {
      const Tri& tri = td.tris[f];
      RayHit h;
      h.distance_m = r.t;
      h.point_L = o + r.t * d;
      h.normal_L = ((1 - r.u - r.v) * tri.na + r.u * tri.nb + r.v * tri.nc).normalized();
      h.structure_id = td.face_vessel[f];
      h.tree = ti;
      h.entering = d.dot(tri.n) < 0;
      hits->push_back(h);
    };
    if (slice != nullptr) {
      const SliceIndex::Tree& st = slice->trees[ti];
      if (st.bins > 0 && x_ray >= st.x0 && x_ray <= st.x1) {
        const int b = st.BinOf(x_ray);
        for (int k = st.bin_begin[b]; k < st.bin_begin[b + 1]; ++k) {
          const int c = st.items[k];
          if (x_ray < st.lo[c] || x_ray > st.hi[c]) continue;
          const int f = st.faces[c];
          const Tri& tri = td.tris[f];
          const TriHit r = IntersectTri(tri, o, d, max_t);
          if (!r.ok) continue;
          if (!SurelyInside(tri, r, max_t)) {
            // CGAL's exact test decides, as in the tree query below.
            const auto& fv = td.mesh.faces[f];
            const K::Triangle_3 t3(ToCgal(td.mesh.vertices[fv[0]]), ToCgal(td.mesh.vertices[fv[1]]),
                                   ToCgal(td.mesh.vertices[fv[2]]));
            const bool exact = std::isfinite(max_t)
                                   ? CGAL::do_intersect(K::Segment_3(ToCgal(o), ToCgal(o + max_t * d)), t3)
                                   : CGAL::do_intersect(K::Ray_3(ToCgal(o), K::Vector_3(d.x(), d.y(), d.z())), t3);
            if (!exact) continue;
          }
          add(f, r);
        }
      }
    } else {
      faces_hit.clear();
      if (std::isfinite(max_t)) {
        td.aabb->all_intersected_primitives(K::Segment_3(ToCgal(o), ToCgal(o + max_t * d)),
                                            std::back_inserter(faces_hit));
      } else {
        td.aabb->all_intersected_primitives(K::Ray_3(ToCgal(o), K::Vector_3(d.x(), d.y(), d.z())),
                                            std::back_inserter(faces_hit));
      }
      for (const auto f : faces_hit) {
        const TriHit r = IntersectTri(td.tris[f.idx()], o, d, max_t);
        if (r.ok) add(static_cast<int>(f.idx()), r);
      }
    }
    // Sort this tree's hits and drop duplicates (same crossing found on adjacent faces).
    std::sort(hits->begin() + first, hits->end(),
              [](const RayHit& a, const RayHit& b) { return a.distance_m < b.distance_m; });
    size_t out = first;
    for (size_t i = first; i < hits->size(); ++i) {
      if (out > first) {
        const RayHit& prev = (*hits)[out - 1];
        if ((*hits)[i].distance_m - prev.distance_m < 1e-9 &&
            (*hits)[i].entering == prev.entering)
          continue;
      }
      (*hits)[out++] = (*hits)[i];
    }
    hits->resize(out);
    ProjectOntoField(*td.field, o, d, max_t, hits, first);
  }
}

namespace {

// CGAL traversal traits listing, in primitive order, the faces that come within `pad` of the
// plane ez . (p - c) = 0, with their padded extent along ex.
template <typename TreeData>
struct SlabLister {
  const TreeData& td;
  Eigen::Vector3d c, ex, ez;
  double pad;
  SliceIndex::Tree* out;
  bool go_further() const { return true; }
  template <typename Query, typename Node>
  bool do_intersect(const Query&, const Node& node) const {
    const CGAL::Bbox_3 b = node.bbox();
    double lo = -ez.dot(c), hi = lo;
    for (int k = 0; k < 3; ++k) {
      const double a = ez[k] * b.min(k), z = ez[k] * b.max(k);
      lo += std::min(a, z);
      hi += std::max(a, z);
    }
    return lo <= pad && hi >= -pad;
  }
  template <typename Query, typename Primitive>
  void intersection(const Query&, const Primitive& primitive) {
    const int f = static_cast<int>(primitive.id().idx());
    const auto& fv = td.mesh.faces[f];
    double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin, xmin = zmin, xmax = -zmin;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d q = td.mesh.vertices[fv[k]] - c;
      const double z = q.dot(ez), x = q.dot(ex);
      zmin = std::min(zmin, z);
      zmax = std::max(zmax, z);
      xmin = std::min(xmin, x);
      xmax = std::max(xmax, x);
    }
    if (zmin > pad || zmax < -pad) return;
    out->faces.push_back(f);
    out->lo.push_back(xmin - pad);
    out->hi.push_back(xmax + pad);
  }
};

}  // namespace

void Phantom::UseSliceIndex(bool enabled) {
  t_slice_enabled = enabled;
  if (!enabled) t_slice.owner = 0;
}

void Phantom::PrepareSlice(const Eigen::Isometry3d& X_LI) const {
  if (!t_slice_enabled) return;
  SliceIndex& s = t_slice;
  if (s.owner == impl_->uid && s.key == X_LI.matrix().topRows<3>()) return;
  s.owner = 0;
  s.lines.clear();
  s.line_hits.clear();
  s.key = X_LI.matrix().topRows<3>();
  s.c = X_LI.translation();
  s.ex = X_LI.linear().col(0).normalized();
  s.ey = X_LI.linear().col(1).normalized();
  s.ez = X_LI.linear().col(2).normalized();
  s.trees.resize(impl_->trees.size());
  for (size_t ti = 0; ti < impl_->trees.size(); ++ti) {
    const Impl::TreeData& td = *impl_->trees[ti];
    SliceIndex::Tree& st = s.trees[ti];
    st.faces.clear();
    st.lo.clear();
    st.hi.clear();
    st.bins = 0;
    SlabLister<Impl::TreeData> lister{td, s.c, s.ex, s.ez, kSlicePad, &st};
    td.aabb->traversal(0, lister);
    const int n = static_cast<int>(st.faces.size());
    if (n == 0) continue;
    st.x0 = *std::min_element(st.lo.begin(), st.lo.end());
    st.x1 = *std::max_element(st.hi.begin(), st.hi.end());
    st.bins = std::clamp(n / 2, 1, 4096);
    st.inv_w = st.x1 > st.x0 ? st.bins / (st.x1 - st.x0) : 0.0;
    st.bin_begin.assign(st.bins + 1, 0);
    for (int k = 0; k < n; ++k)
      for (int b = st.BinOf(st.lo[k]), e = st.BinOf(st.hi[k]); b <= e; ++b) ++st.bin_begin[b + 1];
    for (int b = 0; b < st.bins; ++b) st.bin_begin[b + 1] += st.bin_begin[b];
    st.items.resize(st.bin_begin[st.bins]);
    std::vector<int> fill(st.bin_begin.begin(), st.bin_begin.end() - 1);
    for (int k = 0; k < n; ++k)
      for (int b = st.BinOf(st.lo[k]), e = st.BinOf(st.hi[k]); b <= e; ++b) st.items[fill[b]++] = k;
  }
  s.owner = impl_->uid;
}

void Phantom::Impl::AddAnalyticHits(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                    double max_t, unsigned targets,
                                    std::vector<RayHit>* hits) const {
  // Layer interfaces z_L = -top_depth: reported as the deeper layer's top (normal +z_L).
  if ((targets & kRayLayers) && std::abs(d.z()) > 0) {
    for (const TissueLayer& l : scene.layers) {
      const double t = (-l.top_depth_m - o.z()) / d.z();
      if (t <= 0 || t > max_t) continue;
      RayHit h;
      h.distance_m = t;
      h.point_L = o + t * d;
      h.normal_L = Eigen::Vector3d::UnitZ();
      h.structure_id = l.id;
      h.entering = d.z() < 0;
      hits->push_back(h);
    }
  }
  // Spheres: bone, plaques.
  auto spheres = [&](const std::vector<SphereStructure>& list) {
    for (const SphereStructure& s : list) {
      const Eigen::Vector3d oc = o - s.centre_L;
      const double b = oc.dot(d);
      const double c = oc.squaredNorm() - s.radius_m * s.radius_m;
      const double disc = b * b - c;
      if (disc <= 0) continue;
      const double sq = std::sqrt(disc);
      for (const double t : {-b - sq, -b + sq}) {
        if (t <= 0 || t > max_t) continue;
        RayHit h;
        h.distance_m = t;
        h.point_L = o + t * d;
        h.normal_L = (h.point_L - s.centre_L) / s.radius_m;
        h.structure_id = s.id;
        h.entering = d.dot(h.normal_L) < 0;
        hits->push_back(h);
      }
    }
  };
  if (targets & kRayBones) spheres(scene.bones);
  if (targets & kRayPlaques) spheres(scene.plaques);
}

std::vector<RayHit> Phantom::CastRay(const Eigen::Vector3d& origin_L, const Eigen::Vector3d& dir_L,
                                     double max_distance_m, unsigned targets, int tree) const {
  BIFURC_CHECK_MSG(dir_L.norm() > 0, "ray direction must be non-zero");
  const Eigen::Vector3d d = dir_L.normalized();
  std::vector<RayHit> hits;
  if (targets & kRayVessels) impl_->AddVesselHits(origin_L, d, max_distance_m, &hits, tree);
  impl_->AddAnalyticHits(origin_L, d, max_distance_m, targets, &hits);
  std::stable_sort(hits.begin(), hits.end(), [](const RayHit& a, const RayHit& b) {
    return a.distance_m < b.distance_m;
  });
  return hits;
}

int Phantom::Impl::TreeContaining(const Eigen::Vector3d& p) const {
  if (!bounds.contains(p)) return -1;
  for (int ti = 0; ti < static_cast<int>(trees.size()); ++ti)
    if (trees[ti]->field->IsInside(p)) return ti;
  return -1;
}

bool Phantom::Inside(const Eigen::Vector3d& p_L) const { return impl_->TreeContaining(p_L) >= 0; }

int Phantom::LabelAt(const Eigen::Vector3d& p_L) const {
  const int ti = impl_->TreeContaining(p_L);
  return ti < 0 ? 0 : impl_->trees[ti]->field->NearestVesselId(p_L);
}

const std::string& Phantom::MaterialAt(const Eigen::Vector3d& p_L) const {
  const int label = LabelAt(p_L);
  if (label > 0) return structure(label).material;
  for (const SphereStructure& s : impl_->scene.plaques)
    if ((p_L - s.centre_L).norm() < s.radius_m) return s.material;
  for (const SphereStructure& s : impl_->scene.bones)
    if ((p_L - s.centre_L).norm() < s.radius_m) return s.material;
  const double depth = -p_L.z();
  for (const TissueLayer& l : impl_->scene.layers)
    if (depth >= l.top_depth_m && depth < l.bottom_depth_m) return l.material;
  return kAir;
}

double Phantom::SignedDistance(const Eigen::Vector3d& p_L) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& td : impl_->trees) {
    const double d = std::sqrt(td->aabb->squared_distance(ToCgal(p_L)));
    best = std::min(best, td->field->IsInside(p_L) ? -d : d);
  }
  return best;
}

std::vector<CrossSectionCurve> Phantom::CrossSection(const Eigen::Vector3d& point_L,
                                                     const Eigen::Vector3d& normal_L) const {
  BIFURC_CHECK_MSG(normal_L.norm() > 0, "plane normal must be non-zero");
  const Eigen::Vector3d n = normal_L.normalized();
  // In-plane basis for areas.
  Eigen::Vector3d e1 = n.unitOrthogonal();
  Eigen::Vector3d e2 = n.cross(e1);
  std::vector<CrossSectionCurve> out;
  for (int ti = 0; ti < static_cast<int>(impl_->trees.size()); ++ti) {
    const auto& td = *impl_->trees[ti];
    Slicer slicer(td.sm);
    std::vector<std::vector<Point3>> polylines;
    slicer(K::Plane_3(ToCgal(point_L), K::Vector_3(n.x(), n.y(), n.z())),
           std::back_inserter(polylines));
    for (const auto& pl : polylines) {
      if (pl.size() < 4 || !(pl.front() == pl.back())) continue;
      CrossSectionCurve c;
      c.tree = ti;
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (size_t i = 0; i + 1 < pl.size(); ++i) {
        c.points_L.push_back(ToEigen(pl[i]));
        centroid += c.points_L.back();
      }
      centroid /= static_cast<double>(c.points_L.size());
      double twice_area = 0;
      for (size_t i = 0; i < c.points_L.size(); ++i) {
        const Eigen::Vector3d a = c.points_L[i] - point_L;
        const Eigen::Vector3d b = c.points_L[(i + 1) % c.points_L.size()] - point_L;
        twice_area += a.dot(e1) * b.dot(e2) - a.dot(e2) * b.dot(e1);
      }
      c.area_m2 = 0.5 * std::abs(twice_area);
      c.vessel_id = td.field->NearestVesselId(centroid);
      out.push_back(std::move(c));
    }
  }
  return out;
}

cv::Mat Phantom::LabelMask(const Eigen::Isometry3d& X_LI, int width_px, int height_px,
                           double spacing_lateral_m, double spacing_axial_m) const {
  BIFURC_CHECK_MSG(width_px > 0 && height_px > 0, "mask size " << width_px << "x" << height_px);
  BIFURC_CHECK_MSG(spacing_lateral_m > 0 && spacing_axial_m > 0, "mask spacing must be > 0");
  cv::Mat mask(height_px, width_px, CV_16UC1, cv::Scalar(0));
  const Eigen::Vector3d d = X_LI.linear().col(1).normalized();
  PrepareSlice(X_LI);
  ScanlineLabeller labeller(impl_->scene, height_px, spacing_axial_m);
  std::vector<RayHit> hits;
  for (int u = 0; u < width_px; ++u) {
    const Eigen::Vector3d o = X_LI * Eigen::Vector3d(u * spacing_lateral_m, 0, 0);
    // One scanline down y_I; the whole ray, so that a column starting inside a lumen is known.
    hits.clear();
    impl_->AddVesselHits(o, d, std::numeric_limits<double>::infinity(), &hits);
    if (hits.empty()) continue;
    std::stable_sort(hits.begin(), hits.end(), [](const RayHit& a, const RayHit& b) {
      return a.distance_m < b.distance_m;
    });
    // Inside one vessel its id; across a junction lumen the nearest vessel of the tree.
    labeller.Walk(hits, [&](const ScanlineRun& run) {
      const auto& td = *impl_->trees[run.tree];
      const int single_label =
          run.entry_label != 0 ? run.entry_label : impl_->scene.trees[run.tree].vessels[0].id;
      for (int v = run.v0; v <= run.v1; ++v)
        mask.at<uint16_t>(v, u) = static_cast<uint16_t>(
            run.single ? single_label : td.field->NearestVesselId(o + (v * spacing_axial_m) * d));
    });
  }
  return mask;
}

MeshCheck Phantom::CheckTreeMesh(int i) const { return internal::CheckMesh(tree_mesh(i)); }

}  // namespace bifurc
