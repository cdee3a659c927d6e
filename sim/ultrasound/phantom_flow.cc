#include "sim/ultrasound/phantom_flow.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/ultrasound/realism.h"

namespace bifurc {

TreeFlowField::TreeFlowField(const PhantomScene& scene, const FlowConfig& flow, const PulsationConfig& pulsation,
                             bool pulsating_lumen)
    : flow_(flow), pulsation_(pulsation), pulsating_lumen_(pulsating_lumen) {
  for (const VesselTree& tree : scene.trees)
    for (const Vessel& vessel : tree.vessels) {
      if (vessel.id <= 0 || vessel.nodes.size() < 2) continue;
      if (static_cast<int>(index_of_label_.size()) <= vessel.id) index_of_label_.resize(vessel.id + 1, -1);
      index_of_label_[vessel.id] = static_cast<int>(vessels_.size());
      VesselFlow vf;
      vf.kind = vessel.kind;
      for (size_t i = 0; i + 1 < vessel.nodes.size(); ++i) {
        const CentrelineNode &a = vessel.nodes[i], &b = vessel.nodes[i + 1];
        Segment s;
        s.p0 = a.p_L;
        const Eigen::Vector3d d = b.p_L - a.p_L;
        s.length = d.norm();
        if (!(s.length > 0)) continue;
        s.t = d / s.length;
        // Lumen axes as in vessel_tree.h: w horizontal across the vessel, h = w x t.
        const Eigen::Vector3d wx = s.t.cross(Eigen::Vector3d::UnitZ());
        s.w = wx.norm() > 1e-9 ? wx.normalized() : Eigen::Vector3d::UnitX();
        s.h = s.w.cross(s.t);
        s.aw0 = a.semi_width_m, s.aw1 = b.semi_width_m, s.ah0 = a.semi_height_m, s.ah1 = b.semi_height_m;
        vf.segments.push_back(s);
      }
      vessels_.push_back(vf);
    }
}

bool TreeFlowField::KindOf(int label, VesselKind* kind) const {
  if (label <= 0 || label >= static_cast<int>(index_of_label_.size()) || index_of_label_[label] < 0) return false;
  *kind = vessels_[index_of_label_[label]].kind;
  return true;
}

Eigen::Vector3d TreeFlowField::VelocityAt(const Eigen::Vector3d& p_L, int label, double t_s) const {
  if (label <= 0 || label >= static_cast<int>(index_of_label_.size()) || index_of_label_[label] < 0)
    return Eigen::Vector3d::Zero();
  const VesselFlow& vf = vessels_[index_of_label_[label]];
  // The segment whose lumen ellipse puts the point nearest its centre (smallest rho, the first
  // of equals). rho = hypot(x, y) is slow, so the segments are ranked by x^2 + y^2 first: one
  // more than a relative 1e-9 above the least cannot have the least hypot (both are within an
  // ulp or two of the exact value), and hypot decides among the rest in segment order, so the
  // segment and rho are the ones the hypot of every segment gives.
  thread_local std::vector<std::array<double, 3>> xyq;
  const size_t n = vf.segments.size();
  xyq.resize(n);
  double least = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    const Segment& s = vf.segments[i];
    const Eigen::Vector3d d = p_L - s.p0;
    const double along = std::clamp(d.dot(s.t), 0.0, s.length);
    const double f = along / s.length;
    const Eigen::Vector3d off = d - along * s.t;
    const double aw = s.aw0 + f * (s.aw1 - s.aw0), ah = s.ah0 + f * (s.ah1 - s.ah0);
    const double x = off.dot(s.w) / aw, y = off.dot(s.h) / ah;
    xyq[i] = {x, y, x * x + y * y};
    least = std::min(least, xyq[i][2]);
  }
  double best_rho = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_t = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    if (!(xyq[i][2] <= least * (1 + 1e-9))) continue;  // also skips NaN, as rho < best_rho did
    const double rho = std::hypot(xyq[i][0], xyq[i][1]);
    if (rho < best_rho) best_rho = rho, best_t = vf.segments[i].t;
  }
  if (vf.kind == VesselKind::kArtery) {
    if (pulsating_lumen_) best_rho /= ArterialDiameterFactor(pulsation_, t_s);
    const double v = ArterialVelocity(flow_, pulsation_.systole_fraction, CardiacPhase(pulsation_, t_s));
    return v * ProfileFactor(best_rho, flow_.profile_exponent) * best_t;
  }
  return -VenousSpeed(flow_, t_s) * ProfileFactor(best_rho, flow_.profile_exponent) * best_t;
}

}  // namespace bifurc
