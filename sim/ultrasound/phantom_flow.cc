#include "sim/ultrasound/phantom_flow.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "sim/ultrasound/realism.h"

namespace bifurc {

TreeFlowField::TreeFlowField(const PhantomScene& scene, const FlowConfig& flow, const PulsationConfig& pulsation,
                             bool pulsating_lumen)
    : flow_(flow), pulsation_(pulsation), pulsating_lumen_(pulsating_lumen), serial_([] {
        static std::atomic<uint64_t> next{1};
        return next.fetch_add(1, std::memory_order_relaxed);
      }()) {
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
        const double amax = std::max({s.aw0, s.aw1, s.ah0, s.ah1});
        s.inv_amax_sq = 1 / (amax * amax);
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
  //
  // A segment is evaluated only when a lower bound of its x^2 + y^2 (its line's distance^2 from
  // the point over its largest semi-axis^2, with a margin far above the bound's rounding) does
  // not already exceed the least so far by the tie margin, starting with the segment that was
  // the least for this vessel on the last call of this thread (neighbouring pixels share it):
  // a skipped segment is one the loop below would skip too, so the result is the same.
  thread_local std::vector<std::array<double, 3>> xyq;
  thread_local std::vector<size_t> last_best;
  const size_t n = vf.segments.size();
  xyq.assign(n, {0, 0, std::numeric_limits<double>::infinity()});
  const size_t vi = static_cast<size_t>(index_of_label_[label]);
  if (last_best.size() < vessels_.size()) last_best.resize(vessels_.size(), 0);
  double least = std::numeric_limits<double>::infinity();
  size_t best = 0;
  auto evaluate = [&](size_t i) {
    const Segment& s = vf.segments[i];
    const Eigen::Vector3d d = p_L - s.p0;
    const double dt = d.dot(s.t);
    if ((d.squaredNorm() - dt * dt) * s.inv_amax_sq > least * (1 + 1e-6)) return;
    const double along = std::clamp(dt, 0.0, s.length);
    const double f = along / s.length;
    const Eigen::Vector3d off = d - along * s.t;
    const double aw = s.aw0 + f * (s.aw1 - s.aw0), ah = s.ah0 + f * (s.ah1 - s.ah0);
    const double x = off.dot(s.w) / aw, y = off.dot(s.h) / ah;
    xyq[i] = {x, y, x * x + y * y};
    if (xyq[i][2] < least) least = xyq[i][2], best = i;
  };
  const size_t first = last_best[vi] < n ? last_best[vi] : 0;
  evaluate(first);
  for (size_t i = 0; i < n; ++i)
    if (i != first) evaluate(i);
  last_best[vi] = best;
  double best_rho = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_t = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    if (!(xyq[i][2] <= least * (1 + 1e-9))) continue;  // also skips NaN, as rho < best_rho did
    const double rho = std::hypot(xyq[i][0], xyq[i][1]);
    if (rho < best_rho) best_rho = rho, best_t = vf.segments[i].t;
  }
  // The waveforms at t_s, kept for the next call of this field at the same time (a frame's
  // pixels).
  struct Waveforms {
    uint64_t field = 0;
    double t_s = std::numeric_limits<double>::quiet_NaN();
    double diameter_factor = 1, arterial = 0, venous = 0;
  };
  thread_local Waveforms wf;
  if (wf.field != serial_ || !(wf.t_s == t_s)) {
    wf.field = serial_;
    wf.t_s = t_s;
    wf.diameter_factor = ArterialDiameterFactor(pulsation_, t_s);
    wf.arterial = ArterialVelocity(flow_, pulsation_.systole_fraction, CardiacPhase(pulsation_, t_s));
    wf.venous = VenousSpeed(flow_, t_s);
  }
  if (vf.kind == VesselKind::kArtery) {
    if (pulsating_lumen_) best_rho /= wf.diameter_factor;
    return wf.arterial * ProfileFactor(best_rho, flow_.profile_exponent) * best_t;
  }
  return -wf.venous * ProfileFactor(best_rho, flow_.profile_exponent) * best_t;
}

}  // namespace bifurc
