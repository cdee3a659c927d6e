#include "phantoms/vessel_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/core/check.h"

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
    vessel_begin_.push_back(static_cast<int>(segments_.size()));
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
      // The axis ratio of a linear interpolation is monotone: its largest is at an end.
      const double k = std::max({s.aw0 / s.ah0, s.ah0 / s.aw0, s.aw1 / s.ah1, s.ah1 / s.aw1});
      s.inv_sqrt_k = 1 / std::sqrt(k);
      s.max_scale = std::sqrt(std::max(s.aw0, s.aw1) * std::max(s.ah0, s.ah1));
      s.inv_a0_sq = 1 / (std::max(s.aw0, s.ah0) * std::max(s.aw0, s.ah0));
      s.inv_a1_sq = 1 / (std::max(s.aw1, s.ah1) * std::max(s.aw1, s.ah1));
      s.inv_g0_sq = 1 / (s.g0 * s.g0);
      s.inv_g1_sq = 1 / (s.g1 * s.g1);
      segments_.push_back(s);
      for (const CentrelineNode* n : {&a, &b}) {
        const double r = std::max(n->semi_width_m, n->semi_height_m);
        box_min_ = box_min_.cwiseMin(n->p_L - Eigen::Vector3d::Constant(r));
        box_max_ = box_max_.cwiseMax(n->p_L + Eigen::Vector3d::Constant(r));
      }
    }
  }
  vessel_begin_.push_back(static_cast<int>(segments_.size()));
  const int num_vessels = static_cast<int>(tree.vessels.size());
  // Bin the segments along y_L: a segment is a candidate for every bin that its y extent,
  // grown by the cutoff, overlaps.
  double max_axis = 0, min_scale = inf;
  for (const Segment& s : segments_) {
    max_axis = std::max(max_axis, s.max_axis);
    min_scale = std::min(min_scale, s.min_scale);
  }
  max_axis_ = max_axis;
  cutoff_m_ = 3 * max_axis + tree.blend_m + 0.002;
  // Outside the cutoff rho >= 3, so every vessel value is >= 2 * min_scale > 0.
  far_value_ = 2 * min_scale;
  bin_y0_ = box_min_.y() - cutoff_m_;
  num_bins_ = static_cast<int>(std::ceil((box_max_.y() + cutoff_m_ - bin_y0_) / bin_size_)) + 1;
  std::vector<std::vector<int>> lists(static_cast<size_t>(num_bins_) * num_vessels);
  for (int vi = 0; vi < num_vessels; ++vi) {
    for (int si = vessel_begin_[vi]; si < vessel_begin_[vi + 1]; ++si) {
      const Segment& s = segments_[si];
      const double y_a = s.p0.y(), y_b = s.p0.y() + s.length * s.t.y();
      const int b0 = BinOf(std::min(y_a, y_b) - cutoff_m_);
      const int b1 = BinOf(std::max(y_a, y_b) + cutoff_m_);
      for (int b = b0; b <= b1; ++b) lists[static_cast<size_t>(b) * num_vessels + vi].push_back(si);
    }
  }
  // Nearest candidates first (by the y distance of their midpoints from the bin centre), so that
  // the lower bounds skip most of the others; values do not depend on this order. Each
  // candidate carries a bound for itself and every later one: for a point of the bin, a later
  // candidate's midpoint is at least (its y distance from the bin centre - half a bin) away, and
  // its segment at least that minus its half length.
  bins_.resize(lists.size());
  for (int b = 0; b < num_bins_; ++b) {
    const double y = bin_y0_ + (b + 0.5) * bin_size_;
    for (int vi = 0; vi < num_vessels; ++vi) {
      auto& list = lists[static_cast<size_t>(b) * num_vessels + vi];
      std::stable_sort(list.begin(), list.end(), [&](int a, int c) {
        return std::abs(segments_[a].mid.y() - y) < std::abs(segments_[c].mid.y() - y);
      });
      BinVessel& bv = bins_[static_cast<size_t>(b) * num_vessels + vi];
      bv.begin = static_cast<int>(candidates_.size());
      bv.lo = Eigen::Vector3d::Constant(inf);
      bv.hi = Eigen::Vector3d::Constant(-inf);
      bv.min_scale = inf;
      double radius = 0, inv_sqrt_k = 1, max_scale = 0, suffix_min_scale = inf, suffix_max_axis = 0;
      std::vector<double> suffix(list.size());
      for (int m = static_cast<int>(list.size()) - 1; m >= 0; --m) {
        const Segment& s = segments_[list[m]];
        radius = std::max(radius, s.bound_radius);
        inv_sqrt_k = std::min(inv_sqrt_k, s.inv_sqrt_k);
        max_scale = std::max(max_scale, s.max_scale);
        suffix_min_scale = std::min(suffix_min_scale, s.min_scale);
        suffix_max_axis = std::max(suffix_max_axis, s.max_axis);
        const double d = std::max(0.0, std::abs(s.mid.y() - y) - 0.5 * bin_size_ - radius);
        double bound = d * inv_sqrt_k - max_scale;
        if (d >= suffix_max_axis) bound = std::max(bound, (d / suffix_max_axis - 1) * suffix_min_scale);
        suffix[m] = bound;
        const Eigen::Vector3d end = s.p0 + s.length * s.t;
        bv.lo = bv.lo.cwiseMin(s.p0.cwiseMin(end));
        bv.hi = bv.hi.cwiseMax(s.p0.cwiseMax(end));
      }
      bv.inv_sqrt_k = inv_sqrt_k;
      bv.max_scale = max_scale;
      bv.min_scale = suffix_min_scale;
      bv.max_axis = suffix_max_axis;
      for (size_t m = 0; m < list.size(); ++m) candidates_.push_back({list[m], suffix[m]});
      bv.end = static_cast<int>(candidates_.size());
    }
  }
}

int TreeField::BinOf(double y) const {
  const int b = static_cast<int>(std::floor((y - bin_y0_) / bin_size_));
  return std::clamp(b, 0, num_bins_ - 1);
}

double TreeField::BinnedVesselValue(const BinVessel& bv, const Eigen::Vector3d& p) const {
  if (bv.begin == bv.end) return far_value_;
  double best = std::numeric_limits<double>::infinity();
  for (int c = bv.begin; c < bv.end; ++c) {
    const Candidate& cand = candidates_[c];
    if (cand.suffix_bound > best + kSkipMargin) break;
    best = MinWithSegment(segments_[cand.segment], p, best);
  }
  return best;
}

double TreeField::VesselLowerBound(const BinVessel& bv, const Eigen::Vector3d& p) const {
  if (bv.begin == bv.end) return far_value_;
  // Every candidate lies in the box; rho * g >= distance * inv_sqrt_k, g <= max_scale, and
  // rho >= distance / max_axis (file vessel_tree.h: the bounds of MinWithSegment).
  const double d = (p.cwiseMax(bv.lo).cwiseMin(bv.hi) - p).norm();
  double bound = d * bv.inv_sqrt_k - bv.max_scale;
  if (d >= bv.max_axis) bound = std::max(bound, (d / bv.max_axis - 1) * bv.min_scale);
  return bound;
}

// Lower bounds of a segment's value (u, v the offsets along w, h; e beyond an end; a the
// semi-axes and g = sqrt(a_w a_h) at the closest centreline point; d the distance to the
// segment, d^2 = u^2 + v^2 + e^2): rho^2 g^2 = u^2 a_h / a_w + v^2 a_w / a_h + e^2 lies between
// d^2 / K and K d^2 with K the largest axis ratio, so value = rho g - g >= d / sqrt(K) -
// max g; rho >= d / max_axis, so value >= (d / max_axis - 1) min g when that is >= 0; beyond an
// end the axes are the end's, so value >= (sqrt(|perp|^2 / max(a_w, a_h)^2 + e^2 / g^2) - 1) g.
double TreeField::MinWithSegment(const Segment& s, const Eigen::Vector3d& p, double best) const {
  const double limit = best + kSkipMargin;
  // The segment lies in the ball of radius length / 2 around its midpoint.
  const double dmin = (p - s.mid).norm() - s.bound_radius;
  if (dmin > 0) {
    if (dmin * s.inv_sqrt_k - s.max_scale > limit) return best;
    if (dmin >= s.max_axis && (dmin / s.max_axis - 1.0) * s.min_scale > limit) return best;
  }
  // Beyond an end cap.
  const Eigen::Vector3d q = p - s.p0;
  const double along = q.dot(s.t);
  if (along < 0 || along > s.length) {
    const bool start = along < 0;
    const double e = start ? -along : along - s.length;
    const Eigen::Vector3d perp = q - along * s.t;
    const double rho2 = perp.squaredNorm() * (start ? s.inv_a0_sq : s.inv_a1_sq) +
                        e * e * (start ? s.inv_g0_sq : s.inv_g1_sq);
    if ((std::sqrt(rho2) - 1.0) * (start ? s.g0 : s.g1) > limit) return best;
  }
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
  // The bin's candidates first (a good bound for the others), then every segment.
  const double yb = (p.y() - bin_y0_) / bin_size_;
  if (yb >= 0 && yb < num_bins_) {
    const int num_vessels = static_cast<int>(tree_.vessels.size());
    const BinVessel& bv = bins_[static_cast<size_t>(yb) * num_vessels + vessel_index];
    for (int c = bv.begin; c < bv.end; ++c) best = MinWithSegment(segments_[candidates_[c].segment], p, best);
  }
  for (int si = vessel_begin_[vessel_index]; si < vessel_begin_[vessel_index + 1]; ++si)
    best = MinWithSegment(segments_[si], p, best);
  return best;
}

double TreeField::operator()(const Eigen::Vector3d& p) const {
  // Outside the binned y range nothing is within the cutoff.
  const double yb = (p.y() - bin_y0_) / bin_size_;
  if (yb < 0 || yb >= static_cast<double>(num_bins_)) return far_value_;
  const int num_vessels = static_cast<int>(tree_.vessels.size());
  const BinVessel* bv = &bins_[static_cast<size_t>(yb) * num_vessels];
  if (num_vessels == 1) return BinnedVesselValue(bv[0], p);
  const double k = tree_.blend_m;
  // SmoothMin(a, b, k) is exactly a when b > a + k (and exactly b when a > b + k): a vessel
  // whose lower bound is that far above the running value does not change it. The first two
  // are taken in the order of their bounds so that either can be the one skipped.
  double value;
  const double lb0 = VesselLowerBound(bv[0], p), lb1 = VesselLowerBound(bv[1], p);
  if (lb1 < lb0) {
    const double v1 = BinnedVesselValue(bv[1], p);
    value = lb0 > v1 + k + kSkipMargin ? v1 : SmoothMin(BinnedVesselValue(bv[0], p), v1, k);
  } else {
    const double v0 = BinnedVesselValue(bv[0], p);
    value = lb1 > v0 + k + kSkipMargin ? v0 : SmoothMin(v0, BinnedVesselValue(bv[1], p), k);
  }
  for (int i = 2; i < num_vessels; ++i) {
    if (VesselLowerBound(bv[i], p) > value + k + kSkipMargin) continue;
    value = SmoothMin(value, BinnedVesselValue(bv[i], p), k);
  }
  return value;
}

bool TreeField::IsInside(const Eigen::Vector3d& p) const {
  // The tree value is a SmoothMin fold, at most every vessel value, each the minimum over its
  // candidates: a candidate segment with a negative value makes it negative. Try each vessel's
  // nearest two that can be negative (p within max_axis of the segment), then the full value.
  const double yb = (p.y() - bin_y0_) / bin_size_;
  if (yb >= 0 && yb < static_cast<double>(num_bins_)) {
    const int num_vessels = static_cast<int>(tree_.vessels.size());
    const BinVessel* bv = &bins_[static_cast<size_t>(yb) * num_vessels];
    for (int i = 0; i < num_vessels; ++i)
      for (int c = bv[i].begin; c < std::min(bv[i].end, bv[i].begin + 2); ++c) {
        const Segment& s = segments_[candidates_[c].segment];
        if ((p - s.mid).norm() - s.bound_radius < s.max_axis && SegmentValue(s, p) < 0) return true;
      }
  }
  return (*this)(p) < 0;
}

int TreeField::NearestVesselId(const Eigen::Vector3d& p) const {
  int best_id = tree_.vessels.front().id;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(tree_.vessels.size()); ++i) {
    const double v = VesselValue(i, p);
    if (v < best) {
      best = v;
      best_id = tree_.vessels[i].id;
    }
  }
  return best_id;
}

}  // namespace bifurc
