#pragma once
/// @file
/// Closed forms of the blood flow the colour Doppler measures (docs/ultrasound.md "Colour
/// Doppler"): the arterial triphasic waveform phase-locked to the arterial pulsation, the venous
/// phasic flow, the velocity profile across a lumen, and the FlowField interface through which
/// the Doppler simulator (doppler.h) asks for the blood velocity at a point. Pure functions and
/// read-only objects; the phantom's flow field is in phantom_flow.h.

#include <Eigen/Geometry>

#include "sim/ultrasound/doppler_config.h"
#include "sim/ultrasound/realism_config.h"

namespace bifurc {

/// Cardiac phase (cycles, any real) at time t_s: phase_at_start + t_s heart_rate_bpm / 60. The
/// same phase drives the diameter pulsation (realism.h), so flow and pulsation are in step
/// (whether or not the diameter pulsation is enabled).
double CardiacPhase(const PulsationConfig& pulsation, double t_s);

/// Triphasic arterial centreline velocity (m/s, + downstream) at cycle phase `phase` (its
/// fractional part f is used). With s = systole_fraction, r = reversal_fraction, l =
/// late_forward_fraction:
///   f < s:              PSV sin^2(pi f / s)            (systolic forward peak at f = s / 2, the
///                                                       phase of the pulsation's peak)
///   s <= f < s + r:     -REV sin^2(pi (f - s) / r)     (early-diastolic reversal)
///   s + r <= f < s+r+l: LATE sin^2(pi (f - s - r) / l) (late-diastolic forward wave)
///   else 0.
/// sin^2(pi x) = (1 - cos(2 pi x)) / 2: the systolic part is the pulsation's CardiacWaveform.
double ArterialVelocity(const FlowConfig& flow, double systole_fraction, double phase);

/// Venous centreline speed (m/s, >= 0, toward the heart, i.e. upstream along the centreline)
/// at time t_s: venous_mean (1 + venous_phasic_fraction sin(2 pi t_s / respiratory_period_s)).
double VenousSpeed(const FlowConfig& flow, double t_s);

/// Fraction of the centreline velocity at normalised radius rho (0 on the centreline, 1 on the
/// wall): 1 - rho^n, clamped to [0, 1]. Its mean over a round (or elliptical) lumen is
/// n / (n + 2): 1/2 for the parabolic profile.
double ProfileFactor(double rho, double exponent);

/// Blood velocity as the Doppler simulator sees it. Implementations must be safe to query from
/// several threads at once.
class FlowField {
 public:
  virtual ~FlowField() = default;
  /// Blood velocity (m/s, in L) at p_L at time t_s, for a pixel whose label (the label mask's
  /// id, > 0) is `label`. Zero where there is no flow (a label that is not a lumen).
  virtual Eigen::Vector3d VelocityAt(const Eigen::Vector3d& p_L, int label, double t_s) const = 0;
};

/// A straight round tube (the physics tests' closed form): axis through `point_L` along the
/// unit `axis_L`, radius `radius_m`, centreline velocity `centre_velocity_m_s(t)` along the axis
/// with the profile ProfileFactor(r / radius, exponent). Every label gets the tube's flow.
class StraightTubeFlow : public FlowField {
 public:
  /// Constant centreline velocity.
  StraightTubeFlow(const Eigen::Vector3d& point_L, const Eigen::Vector3d& axis_L, double radius_m,
                   double centre_velocity_m_s, double exponent);
  /// Triphasic arterial centreline velocity (ArterialVelocity at CardiacPhase).
  StraightTubeFlow(const Eigen::Vector3d& point_L, const Eigen::Vector3d& axis_L, double radius_m,
                   const FlowConfig& flow, const PulsationConfig& pulsation);
  Eigen::Vector3d VelocityAt(const Eigen::Vector3d& p_L, int label, double t_s) const override;

 private:
  Eigen::Vector3d point_L_, axis_L_;
  double radius_m_, velocity_m_s_, exponent_;
  bool pulsatile_ = false;
  FlowConfig flow_;
  PulsationConfig pulsation_;
};

}  // namespace bifurc
