#include "phantoms/vessel_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/check.h"

namespace bifurc {

double SmoothMin(double a, double b, double k) {
  if (k <= 0) return std::min(a, b);
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

TreeField::TreeField(const VesselTree& tree) : tree_(tree) {
  const double inf = std::numeric_limits<double>::infinity();
  box_min_ = Eigen::Vector3d::Constant(inf);
  box_max_ = Eigen::Vector3d::Constant(-inf);
  BIFURC_CHECK_MSG(!tree.vessels.empty(), "tree '" << tree.name << "' has no vessels");
  for (const Vessel& v : tree.vessels) {
    BIFURC_CHECK_MSG(v.nodes.size() >= 2, "vessel '" << v.name << "' needs >= 2 nodes");
    std::vector<Segment> segs;
    for (size_t i = 0; i + 1 < v.nodes.size(); ++i) {
      const CentrelineNode& a = v.nodes[i];
      const CentrelineNode& b = v.nodes[i + 1];
      BIFURC_CHECK_MSG(a.semi_width_m > 0 && a.semi_height_m > 0 && b.semi_width_m > 0 &&
                           b.semi_height_m > 0,
                       "vessel '" << v.name << "' has a non-positive semi-axis");
      Segment s;
      s.p0 = a.p_L;
      const Eigen::Vector3d d = b.p_L - a.p_L;
      s.length = d.norm();
      BIFURC_CHECK_MSG(s.length > 1e-9, "vessel '" << v.name << "' has a zero-length segment");
      s.t = d / s.length;
      const Eigen::Vector3d w = s.t.cross(Eigen::Vector3d::UnitZ());
      BIFURC_CHECK_MSG(w.norm() > 1e-6, "vessel '" << v.name << "' has a vertical segment");
      s.w = w.normalized();
      s.h = s.w.cross(s.t);
      s.aw0 = a.semi_width_m;
      s.aw1 = b.semi_width_m;
      s.ah0 = a.semi_height_m;
      s.ah1 = b.semi_height_m;
      s.mid = 0.5 * (a.p_L + b.p_L);
      s.max_axis = std::max({s.aw0, s.aw1, s.ah0, s.ah1});
      s.g0 = std::sqrt(s.aw0 * s.ah0);
      s.g1 = std::sqrt(s.aw1 * s.ah1);
      s.min_scale = std::min(s.g0, s.g1);
      s.bound_radius = 0.5 * s.length;
      segs.push_back(s);
      for (const CentrelineNode* n : {&a, &b}) {
        const double r = std::max(n->semi_width_m, n->semi_height_m);
        box_min_ = box_min_.cwiseMin(n->p_L - Eigen::Vector3d::Constant(r));
        box_max_ = box_max_.cwiseMax(n->p_L + Eigen::Vector3d::Constant(r));
      }
    }
    segments_.push_back(std::move(segs));
  }
  // Bin the segments along y_L: a segment is a candidate for every bin that its y extent,
  // grown by the cutoff, overlaps.
  double max_axis = 0, min_scale = std::numeric_limits<double>::infinity();
  for (const auto& segs : segments_)
    for (const Segment& s : segs) {
      max_axis = std::max(max_axis, s.max_axis);
      min_scale = std::min(min_scale, s.min_scale);
    }
  max_axis_ = max_axis;
  cutoff_m_ = 3 * max_axis + tree.blend_m + 0.002;
  // Outside the cutoff rho >= 3, so every vessel value is >= 2 * min_scale > 0.
  far_value_ = 2 * min_scale;
  bin_y0_ = box_min_.y() - cutoff_m_;
  const int num_bins =
      static_cast<int>(std::ceil((box_max_.y() + cutoff_m_ - bin_y0_) / bin_size_)) + 1;
  bins_.assign(num_bins, std::vector<std::vector<int>>(segments_.size()));
  for (size_t vi = 0; vi < segments_.size(); ++vi) {
    for (size_t si = 0; si < segments_[vi].size(); ++si) {
      const Segment& s = segments_[vi][si];
      const double y_a = s.p0.y(), y_b = s.p0.y() + s.length * s.t.y();
      const int b0 = BinOf(std::min(y_a, y_b) - cutoff_m_);
      const int b1 = BinOf(std::max(y_a, y_b) + cutoff_m_);
      for (int b = b0; b <= b1; ++b) bins_[b][vi].push_back(static_cast<int>(si));
    }
  }
  // Nearest candidates first (by the y distance of their midpoints from the bin centre), so that
  // the lower bound in MinWithSegment skips most of the others. The minimum, and so every
  // value, does not depend on this order.
  for (size_t b = 0; b < bins_.size(); ++b) {
    const double y = bin_y0_ + (b + 0.5) * bin_size_;
    for (size_t vi = 0; vi < segments_.size(); ++vi) {
      auto& list = bins_[b][vi];
      std::stable_sort(list.begin(), list.end(), [&](int a, int c) {
        return std::abs(segments_[vi][a].mid.y() - y) < std::abs(segments_[vi][c].mid.y() - y);
      });
    }
  }
}

int TreeField::BinOf(double y) const {
  const int b = static_cast<int>(std::floor((y - bin_y0_) / bin_size_));
  return std::clamp(b, 0, static_cast<int>(bins_.size()) - 1);
}

double TreeField::BinnedVesselValue(int bin, int vessel_index, const Eigen::Vector3d& p) const {
  const auto& candidates = bins_[bin][vessel_index];
  if (candidates.empty()) return far_value_;
  double best = std::numeric_limits<double>::infinity();
  for (int si : candidates) best = MinWithSegment(segments_[vessel_index][si], p, best);
  return best;
}

double TreeField::MinWithSegment(const Segment& s, const Eigen::Vector3d& p, double best) const {
  // Lower bound: rho >= |d| / max_axis and |d| >= |p - mid| - length / 2; skip the exact value
  // when the bound cannot beat `best`.
  const double dmin = (p - s.mid).norm() - s.bound_radius;
  if (dmin > 0 && (dmin / s.max_axis - 1.0) * s.min_scale >= best) return best;
  // Beyond an end cap by b along the axis, rho >= b / g there, so the value is >= b - g.
  const double along = (p - s.p0).dot(s.t);
  const double beyond = along < 0 ? -along : along - s.length;
  if (beyond > 0 && beyond - (along < 0 ? s.g0 : s.g1) >= best) return best;
  return std::min(best, SegmentValue(s, p));
}

double TreeField::SegmentValue(const Segment& s, const Eigen::Vector3d& p) const {
  // Closest centreline point (clamped), offsets along w, h and beyond the end.
  const Eigen::Vector3d q = p - s.p0;
  const double along = q.dot(s.t);
  const double tc = std::clamp(along, 0.0, s.length);
  const double f = tc / s.length;
  const double aw = s.aw0 + f * (s.aw1 - s.aw0);
  const double ah = s.ah0 + f * (s.ah1 - s.ah0);
  const double g = std::sqrt(aw * ah);
  const double u = q.dot(s.w) / aw;
  const double v = q.dot(s.h) / ah;
  const double e = (along - tc) / g;
  return (std::sqrt(u * u + v * v + e * e) - 1.0) * g;
}

double TreeField::VesselValue(int vessel_index, const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments_[vessel_index]) best = MinWithSegment(s, p, best);
  return best;
}

double TreeField::operator()(const Eigen::Vector3d& p) const {
  // Outside the binned y range nothing is within the cutoff.
  const double yb = (p.y() - bin_y0_) / bin_size_;
  if (yb < 0 || yb >= static_cast<double>(bins_.size())) return far_value_;
  const int bin = static_cast<int>(yb);
  double value = BinnedVesselValue(bin, 0, p);
  for (int i = 1; i < static_cast<int>(segments_.size()); ++i)
    value = SmoothMin(value, BinnedVesselValue(bin, i, p), tree_.blend_m);
  return value;
}

int TreeField::NearestVesselId(const Eigen::Vector3d& p) const {
  int best_id = tree_.vessels.front().id;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(segments_.size()); ++i) {
    const double v = VesselValue(i, p);
    if (v < best) {
      best = v;
      best_id = tree_.vessels[i].id;
    }
  }
  return best_id;
}

}  // namespace bifurc
