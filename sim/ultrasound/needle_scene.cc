#include "sim/ultrasound/needle_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bifurc {

bool NeedleShaft::Contains(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d axis = tip_L - entry_L;
  const double len = axis.norm();
  if (!(len > 0)) return false;
  const Eigen::Vector3d a = axis / len;
  const Eigen::Vector3d q = p - entry_L;
  const double s = q.dot(a);
  return s >= 0 && s <= len && (q - s * a).squaredNorm() <= radius_m * radius_m;
}

bool NeedleShaft::Clip(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t0, double* t1,
                       Eigen::Vector3d* n0, Eigen::Vector3d* n1) const {
  const Eigen::Vector3d axis = tip_L - entry_L;
  const double len = axis.norm();
  if (!(len > 0) || !(radius_m > 0)) return false;
  const Eigen::Vector3d a = axis / len;
  const Eigen::Vector3d p = o - entry_L;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // The infinite cylinder: |p_perp + t d_perp|^2 <= r^2.
  const Eigen::Vector3d dp = d - d.dot(a) * a, pp = p - p.dot(a) * a;
  const double A = dp.squaredNorm(), B = 2 * pp.dot(dp), C = pp.squaredNorm() - radius_m * radius_m;
  double side0 = -kInf, side1 = kInf;
  if (A < 1e-18) {
    if (C > 0) return false;  // parallel to the axis, outside
  } else {
    const double disc = B * B - 4 * A * C;
    if (disc < 0) return false;
    const double sq = std::sqrt(disc);
    side0 = (-B - sq) / (2 * A);
    side1 = (-B + sq) / (2 * A);
  }
  // The slab between the ends: 0 <= (p + t d) . a <= len.
  const double pa = p.dot(a), da = d.dot(a);
  double cap0 = -kInf, cap1 = kInf;
  if (std::abs(da) < 1e-15) {
    if (pa < 0 || pa > len) return false;
  } else {
    cap0 = (0 - pa) / da;
    cap1 = (len - pa) / da;
    if (cap0 > cap1) std::swap(cap0, cap1);
  }
  *t0 = std::max(side0, cap0);
  *t1 = std::min(side1, cap1);
  if (!(*t0 < *t1)) return false;
  // Normals: radial on the side, the axis (outward) on an end.
  auto normal = [&](double t, bool on_side) -> Eigen::Vector3d {
    const Eigen::Vector3d q = p + t * d;
    if (on_side) return (q - q.dot(a) * a).normalized();
    return q.dot(a) < 0.5 * len ? Eigen::Vector3d(-a) : a;
  };
  *n0 = normal(*t0, side0 >= cap0);
  *n1 = normal(*t1, side1 <= cap1);
  return true;
}

void NeedleScene::CastRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_dist,
                          std::vector<Interface>* out) const {
  base_.CastRay(o, d, max_dist, out);
  double t0, t1;
  Eigen::Vector3d n0, n1;
  if (!shaft_.Clip(o, d, &t0, &t1, &n0, &n1) || t1 <= 0 || t0 > max_dist) return;
  // The base scene's tissue at distance t along the ray (from its interfaces).
  const std::vector<Interface> base = *out;
  auto base_tissue_at = [&](double t) {
    Tissue m = base_.TissueAt(o);
    for (const Interface& i : base) {
      if (i.distance_m > t) break;
      m = i.after;
    }
    return m;
  };
  out->clear();
  for (const Interface& i : base)
    if (i.distance_m < t0) out->push_back(i);
  if (t0 > 0) out->push_back({t0, n0, base_tissue_at(t0), Tissue::kSteel});
  if (t1 <= max_dist) {
    out->push_back({t1, n1, Tissue::kSteel, base_tissue_at(t1)});
    for (const Interface& i : base)
      if (i.distance_m > t1) out->push_back(i);
  }
}

Tissue NeedleScene::TissueAt(const Eigen::Vector3d& p) const {
  return shaft_.Contains(p) ? Tissue::kSteel : base_.TissueAt(p);
}

int NeedleScene::LabelAt(const Eigen::Vector3d& p) const {
  return shaft_.Contains(p) ? kNeedleLabel : base_.LabelAt(p);
}

cv::Mat NeedleScene::LabelMask(const Eigen::Isometry3d& X_LI, int width, int height, double sx, double sy) const {
  cv::Mat mask = base_.LabelMask(X_LI, width, height, sx, sy);
  for (int v = 0; v < height; ++v) {
    uint16_t* row = mask.ptr<uint16_t>(v);
    for (int u = 0; u < width; ++u)
      if (shaft_.Contains(X_LI * Eigen::Vector3d(u * sx, v * sy, 0))) row[u] = static_cast<uint16_t>(kNeedleLabel);
  }
  return mask;
}

}  // namespace bifurc
