#include "sim/ultrasound/analytic_scene.h"

#include <algorithm>
#include <cmath>

#include "pipeline/core/check.h"

namespace bifurc {

bool AnalyticPrimitive::Contains(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = p - point_L;
  switch (kind) {
    case Kind::kHalfSpace:
      return direction_L.dot(d) < 0;
    case Kind::kCylinder:
      return (d - direction_L.dot(d) * direction_L).squaredNorm() < radius_m * radius_m;
    case Kind::kSphere:
      return d.squaredNorm() < radius_m * radius_m;
  }
  return false;
}

AnalyticScene& AnalyticScene::AddHalfSpace(const Eigen::Vector3d& p0, const Eigen::Vector3d& n,
                                           Tissue tissue, int label) {
  BIFURC_CHECK(n.norm() > 0);
  primitives_.push_back({AnalyticPrimitive::Kind::kHalfSpace, p0, n.normalized(), 0, tissue, label});
  return *this;
}

AnalyticScene& AnalyticScene::AddLayerBelow(double depth_m, Tissue tissue) {
  return AddHalfSpace(Eigen::Vector3d(0, 0, -depth_m), Eigen::Vector3d::UnitZ(), tissue, 0);
}

AnalyticScene& AnalyticScene::AddCylinder(const Eigen::Vector3d& p0, const Eigen::Vector3d& axis,
                                          double r, Tissue tissue, int label) {
  BIFURC_CHECK(axis.norm() > 0 && r > 0);
  primitives_.push_back({AnalyticPrimitive::Kind::kCylinder, p0, axis.normalized(), r, tissue, label});
  return *this;
}

AnalyticScene& AnalyticScene::AddVessel(const Eigen::Vector3d& p0, const Eigen::Vector3d& axis,
                                        double lumen_r, double wall, int label) {
  AddCylinder(p0, axis, lumen_r + wall, Tissue::kVesselWall, 0);
  return AddCylinder(p0, axis, lumen_r, Tissue::kBlood, label);
}

AnalyticScene& AnalyticScene::AddSphere(const Eigen::Vector3d& c, double r, Tissue tissue,
                                        int label) {
  BIFURC_CHECK(r > 0);
  primitives_.push_back({AnalyticPrimitive::Kind::kSphere, c, Eigen::Vector3d::UnitZ(), r, tissue, label});
  return *this;
}

AnalyticScene& AnalyticScene::AddPointTarget(const Eigen::Vector3d& p, double amplitude) {
  points_.push_back({p, amplitude});
  return *this;
}

Tissue AnalyticScene::TissueAt(const Eigen::Vector3d& p) const {
  for (auto it = primitives_.rbegin(); it != primitives_.rend(); ++it)
    if (it->Contains(p)) return it->tissue;
  return background_;
}

int AnalyticScene::LabelAt(const Eigen::Vector3d& p) const {
  for (auto it = primitives_.rbegin(); it != primitives_.rend(); ++it)
    if (it->Contains(p)) return it->label;
  return 0;
}

namespace {
struct Hit {
  double t;
  Eigen::Vector3d n;
};

// Roots of a t^2 + 2 b t + c = 0 (both, possibly negative); false if none.
bool SolveQuadratic(double a, double b, double c, double* t0, double* t1) {
  if (a <= 0) return false;
  const double disc = b * b - a * c;
  if (disc <= 0) return false;
  const double s = std::sqrt(disc);
  *t0 = (-b - s) / a;
  *t1 = (-b + s) / a;
  return true;
}
}  // namespace

void AnalyticScene::Crossings(const Eigen::Vector3d& o, const Eigen::Vector3d& dir,
                              std::vector<std::pair<double, Eigen::Vector3d>>* out) const {
  std::vector<Hit> hits;
  // Surface crossings of every primitive, in closed form.
  for (const auto& pr : primitives_) {
    const Eigen::Vector3d d = o - pr.point_L;
    switch (pr.kind) {
      case AnalyticPrimitive::Kind::kHalfSpace: {
        const double den = pr.direction_L.dot(dir);
        if (std::abs(den) < 1e-15) break;
        const double t = -pr.direction_L.dot(d) / den;
        hits.push_back({t, pr.direction_L});
        break;
      }
      case AnalyticPrimitive::Kind::kCylinder: {
        const Eigen::Vector3d& ax = pr.direction_L;
        const Eigen::Vector3d dp = dir - ax.dot(dir) * ax;
        const Eigen::Vector3d op = d - ax.dot(d) * ax;
        double t0, t1;
        if (!SolveQuadratic(dp.squaredNorm(), dp.dot(op), op.squaredNorm() - pr.radius_m * pr.radius_m,
                            &t0, &t1))
          break;
        for (double t : {t0, t1}) {
          const Eigen::Vector3d q = d + t * dir;
          hits.push_back({t, (q - ax.dot(q) * ax).normalized()});
        }
        break;
      }
      case AnalyticPrimitive::Kind::kSphere: {
        double t0, t1;
        if (!SolveQuadratic(1.0, dir.dot(d), d.squaredNorm() - pr.radius_m * pr.radius_m, &t0, &t1))
          break;
        for (double t : {t0, t1}) hits.push_back({t, (d + t * dir).normalized()});
        break;
      }
    }
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
  out->clear();
  for (const Hit& h : hits) out->emplace_back(h.t, h.n);
}

void AnalyticScene::CastRay(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, double max_dist,
                            std::vector<Interface>* out) const {
  out->clear();
  std::vector<std::pair<double, Eigen::Vector3d>> crossings;
  Crossings(o, dir, &crossings);
  // Keep the crossings where the nested tissue actually changes.
  constexpr double kEps = 1e-9;
  for (const auto& [t, n] : crossings) {
    if (t <= 0 || t > max_dist) continue;
    const Tissue before = TissueAt(o + (t - kEps) * dir);
    const Tissue after = TissueAt(o + (t + kEps) * dir);
    if (before == after) continue;
    out->push_back({t, n, before, after});
  }
}

cv::Mat AnalyticScene::LabelMask(const Eigen::Isometry3d& X_LI, int width, int height, double sx,
                                 double sy) const {
  BIFURC_CHECK(width > 0 && height > 0 && sx > 0 && sy > 0);
  cv::Mat mask(height, width, CV_16UC1);
  const Eigen::Vector3d dir = X_LI.linear().col(1);
  std::vector<std::pair<double, Eigen::Vector3d>> crossings;
  // One ray per column: labels are constant between surface crossings.
  for (int u = 0; u < width; ++u) {
    const Eigen::Vector3d o = X_LI * Eigen::Vector3d(u * sx, 0, 0);
    Crossings(o, dir, &crossings);
    size_t c = 0;
    int label = -1;
    for (int v = 0; v < height; ++v) {
      const double t = v * sy;
      while (c < crossings.size() && crossings[c].first <= t) {
        ++c;
        label = -1;
      }
      if (label < 0) label = LabelAt(o + t * dir);
      mask.at<uint16_t>(v, u) = static_cast<uint16_t>(label);
    }
  }
  return mask;
}

}  // namespace bifurc
