#include "sim/ultrasound/phantom_flow.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

#include "sim/ultrasound/realism.h"
#include "sim/ultrasound/simd_clones.h"

namespace bifurc {

namespace {

// The columns of TreeFlowField::VesselFlow: segment start p0, unit tangent t, lumen axes w and
// h (vessel_tree.h), length, and the semi-axes at the start with their change along the
// segment (aw1 - aw0, ah1 - ah0).
enum Column { kP0x, kP0y, kP0z, kTx, kTy, kTz, kWx, kWy, kWz, kHx, kHy, kHz, kLength, kAw0, kDaw, kAh0, kDah, kColumns };

// BIFURC_SIMD_CLONES (simd_clones.h): the loop vectorises over segments, every operation is the
// scalar one in the same order (Eigen's 3-vector dot is (a0 b0 + a1 b1) + a2 b2), so every
// version gives the bits of the scalar code.

// For every segment i of a vessel's columns `c` (n segments): the point p's lumen coordinates
// x_i = off.w / aw, y_i = off.h / ah, where off is p minus its nearest point on the segment and
// aw, ah the semi-axes interpolated there, and q_i = x_i^2 + y_i^2. Returns the least q_i
// (infinity if none is a number).
BIFURC_SIMD_CLONES double LumenCoordinates(const double* __restrict c, size_t n, double px, double py, double pz,
                                         double* __restrict x, double* __restrict y, double* __restrict q) {
  const double *p0x = c + kP0x * n, *p0y = c + kP0y * n, *p0z = c + kP0z * n;
  const double *tx = c + kTx * n, *ty = c + kTy * n, *tz = c + kTz * n;
  const double *wx = c + kWx * n, *wy = c + kWy * n, *wz = c + kWz * n;
  const double *hx = c + kHx * n, *hy = c + kHy * n, *hz = c + kHz * n;
  const double *length = c + kLength * n, *aw0 = c + kAw0 * n, *daw = c + kDaw * n, *ah0 = c + kAh0 * n,
               *dah = c + kDah * n;
  for (size_t i = 0; i < n; ++i) {
    const double dx = px - p0x[i], dy = py - p0y[i], dz = pz - p0z[i];
    const double dt = (dx * tx[i] + dy * ty[i]) + dz * tz[i];
    const double along = dt < 0 ? 0.0 : (length[i] < dt ? length[i] : dt);  // std::clamp(dt, 0, length)
    const double f = along / length[i];
    const double ox = dx - along * tx[i], oy = dy - along * ty[i], oz = dz - along * tz[i];
    const double aw = aw0[i] + f * daw[i], ah = ah0[i] + f * dah[i];
    const double xi = ((ox * wx[i] + oy * wy[i]) + oz * wz[i]) / aw;
    const double yi = ((ox * hx[i] + oy * hy[i]) + oz * hz[i]) / ah;
    x[i] = xi;
    y[i] = yi;
    q[i] = xi * xi + yi * yi;
  }
  // The least, kLanes at a time: no q is -0 (a sum of squares) and a NaN never wins a
  // comparison, so the least of the numbers does not depend on the order they are taken in.
  constexpr size_t kLanes = 8;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lane[kLanes] = {kInf, kInf, kInf, kInf, kInf, kInf, kInf, kInf};
  size_t i = 0;
  for (; i + kLanes <= n; i += kLanes)
    for (size_t k = 0; k < kLanes; ++k) lane[k] = q[i + k] < lane[k] ? q[i + k] : lane[k];
  for (; i < n; ++i) lane[0] = q[i] < lane[0] ? q[i] : lane[0];
  double least = kInf;
  for (size_t k = 0; k < kLanes; ++k) least = lane[k] < least ? lane[k] : least;
  return least;
}

}  // namespace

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
      std::vector<std::array<double, kColumns>> rows;
      for (size_t i = 0; i + 1 < vessel.nodes.size(); ++i) {
        const CentrelineNode &a = vessel.nodes[i], &b = vessel.nodes[i + 1];
        const Eigen::Vector3d d = b.p_L - a.p_L;
        const double length = d.norm();
        if (!(length > 0)) continue;
        const Eigen::Vector3d t = d / length;
        // Lumen axes as in vessel_tree.h: w horizontal across the vessel, h = w x t.
        const Eigen::Vector3d wx = t.cross(Eigen::Vector3d::UnitZ());
        const Eigen::Vector3d w = wx.norm() > 1e-9 ? wx.normalized() : Eigen::Vector3d::UnitX();
        const Eigen::Vector3d h = w.cross(t);
        rows.push_back({a.p_L.x(), a.p_L.y(), a.p_L.z(), t.x(), t.y(), t.z(), w.x(), w.y(), w.z(), h.x(), h.y(), h.z(),
                        length, a.semi_width_m, b.semi_width_m - a.semi_width_m, a.semi_height_m,
                        b.semi_height_m - a.semi_height_m});
        vf.tangents.push_back(t);
      }
      vf.count = rows.size();
      vf.columns.resize(kColumns * vf.count);
      for (size_t i = 0; i < vf.count; ++i)
        for (int k = 0; k < kColumns; ++k) vf.columns[k * vf.count + i] = rows[i][k];
      vessels_.push_back(std::move(vf));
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
  // of equals). rho = hypot(x, y) is slow, so the segments are ranked by q = x^2 + y^2 first
  // (all of them, a vectorised loop): one more than a relative 1e-9 above the least cannot have
  // the least hypot (both are within an ulp or two of the exact value), and hypot decides among
  // the rest in segment order, so the segment and rho are the ones the hypot of every segment
  // gives.
  thread_local std::vector<double> xyq;
  const size_t n = vf.count;
  if (xyq.size() < 3 * n) xyq.resize(3 * n);
  double *x = xyq.data(), *y = x + n, *q = y + n;
  const double least = LumenCoordinates(vf.columns.data(), n, p_L.x(), p_L.y(), p_L.z(), x, y, q);
  const double tie = least * (1 + 1e-9);
  double best_rho = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_t = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    if (!(q[i] <= tie)) continue;  // also skips NaN, as rho < best_rho would
    const double rho = std::hypot(x[i], y[i]);
    if (rho < best_rho) best_rho = rho, best_t = vf.tangents[i];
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
