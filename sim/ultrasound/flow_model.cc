#include "sim/ultrasound/flow_model.h"

#include <algorithm>
#include <cmath>

namespace bifurc {

namespace {

double Sin2(double x) {
  const double s = std::sin(M_PI * x);
  return s * s;
}

}  // namespace

double CardiacPhase(const PulsationConfig& pulsation, double t_s) {
  return pulsation.phase_at_start + t_s * pulsation.heart_rate_bpm / 60;
}

double ArterialVelocity(const FlowConfig& flow, double systole_fraction, double phase) {
  const double f = phase - std::floor(phase);
  const double s = systole_fraction, r = flow.reversal_fraction, l = flow.late_forward_fraction;
  // Systolic forward peak, then the reversal and the late forward wave (cut at the cycle end).
  if (f < s) return flow.arterial_psv_cm_s * 1e-2 * Sin2(f / s);
  if (r > 0 && f < s + r) return -flow.arterial_reverse_cm_s * 1e-2 * Sin2((f - s) / r);
  if (l > 0 && f < s + r + l) return flow.arterial_late_forward_cm_s * 1e-2 * Sin2((f - s - r) / l);
  return 0;
}

double VenousSpeed(const FlowConfig& flow, double t_s) {
  return flow.venous_mean_cm_s * 1e-2 *
         (1 + flow.venous_phasic_fraction * std::sin(2 * M_PI * t_s / flow.respiratory_period_s));
}

double ProfileFactor(double rho, double exponent) {
  if (!(rho > 0)) return 1;
  if (rho >= 1) return 0;
  return 1 - std::pow(rho, exponent);
}

StraightTubeFlow::StraightTubeFlow(const Eigen::Vector3d& point_L, const Eigen::Vector3d& axis_L,
                                   double radius_m, double centre_velocity_m_s, double exponent)
    : point_L_(point_L),
      axis_L_(axis_L.normalized()),
      radius_m_(radius_m),
      velocity_m_s_(centre_velocity_m_s),
      exponent_(exponent) {}

StraightTubeFlow::StraightTubeFlow(const Eigen::Vector3d& point_L, const Eigen::Vector3d& axis_L,
                                   double radius_m, const FlowConfig& flow, const PulsationConfig& pulsation)
    : point_L_(point_L),
      axis_L_(axis_L.normalized()),
      radius_m_(radius_m),
      velocity_m_s_(0),
      exponent_(flow.profile_exponent),
      pulsatile_(true),
      flow_(flow),
      pulsation_(pulsation) {}

Eigen::Vector3d StraightTubeFlow::VelocityAt(const Eigen::Vector3d& p_L, int /*label*/, double t_s) const {
  const Eigen::Vector3d d = p_L - point_L_;
  const double r = (d - d.dot(axis_L_) * axis_L_).norm();
  const double v = pulsatile_ ? ArterialVelocity(flow_, pulsation_.systole_fraction, CardiacPhase(pulsation_, t_s))
                              : velocity_m_s_;
  return v * ProfileFactor(r / radius_m_, exponent_) * axis_L_;
}

}  // namespace bifurc
