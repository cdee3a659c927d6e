#include "sim/ultrasound/realism.h"

#include <algorithm>
#include <cmath>

namespace bifurc {

double CardiacWaveform(double phase, double systole_fraction) {
  const double f = phase - std::floor(phase);
  if (f >= systole_fraction) return 0;
  return 0.5 * (1 - std::cos(2 * M_PI * f / systole_fraction));
}

double ArterialDiameterFactor(const PulsationConfig& c, double t_s) {
  if (!c.enabled) return 1;
  const double phase = c.phase_at_start + t_s * c.heart_rate_bpm / 60;
  return 1 + c.diameter_change_percent / 100 * CardiacWaveform(phase, c.systole_fraction);
}

double StraightSweepForce(const CompressionConfig& c, double t_s) {
  if (c.force_modulation_n == 0) return c.straight_sweep_force_n;
  return c.straight_sweep_force_n +
         c.force_modulation_n * 0.5 * (1 - std::cos(2 * M_PI * t_s / c.force_modulation_period_s));
}

double StripLoadStress(double p_pa, double b_m, double z_m) {
  if (z_m <= 0) return p_pa;
  const double alpha = std::atan(b_m / z_m);
  return p_pa / M_PI * (2 * alpha + std::sin(2 * alpha));
}

VeinShape VeinCompression(const CompressionConfig& c, double force_n, double aperture_m, double depth_m) {
  VeinShape s;
  if (!c.enabled) return s;
  const double footprint_m = c.footprint_mm * 1e-3;
  const double p = std::max(0.0, force_n) / (aperture_m * footprint_m);
  const double stress_mmhg = StripLoadStress(p, 0.5 * footprint_m, depth_m) / kPascalPerMmHg;
  s.transmural_mmhg = c.venous_pressure_mmhg - stress_mmhg;
  s.height_factor = std::clamp(1 + std::min(0.0, s.transmural_mmhg) / c.collapse_pressure_mmhg, 0.0, 1.0);
  s.width_factor = 1 + c.widening * (1 - s.height_factor);
  s.closed = s.height_factor < c.closed_height_fraction;
  return s;
}

}  // namespace bifurc
