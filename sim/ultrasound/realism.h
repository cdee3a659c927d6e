#pragma once
/// @file
/// Closed forms of the realism model (docs/ultrasound.md "Realism"): the cardiac
/// waveform of arterial pulsation and the vein compression under the probe. Pure functions;
/// the per-frame geometry that applies them is in realistic_scene.h.

#include "sim/ultrasound/realism_config.h"

namespace bifurc {

/// 1 mmHg in pascals.
constexpr double kPascalPerMmHg = 133.322387415;

/// Systolic pulse shape at cycle phase `phase` (any real; its fractional part is used):
/// w = (1 - cos(2 pi phase / s)) / 2 for phase < s = systole_fraction, else 0. In [0, 1], peak 1
/// at phase s / 2, period 1.
double CardiacWaveform(double phase, double systole_fraction);

/// Diameter factor of every arterial lumen at time t_s (s): 1 + (diameter_change_percent /
/// 100) * CardiacWaveform(phase_at_start + t_s * heart_rate_bpm / 60). 1 when disabled.
double ArterialDiameterFactor(const PulsationConfig& c, double t_s);

/// Contact force (N) of a straight sweep at time t_s: straight_sweep_force_n +
/// force_modulation_n (1 - cos(2 pi t_s / force_modulation_period_s)) / 2, a smooth press and
/// release starting at the base force. Exactly straight_sweep_force_n when force_modulation_n
/// is 0.
double StraightSweepForce(const CompressionConfig& c, double t_s);

/// Vertical normal stress (Pa) at depth z_m below the centre of a uniform strip load of
/// pressure p_pa and half-width b_m on an elastic half-space (Flamant's solution integrated
/// over the strip): sigma_z = (p / pi) (2 alpha + sin 2 alpha), alpha = atan(b / z); p at z = 0.
double StripLoadStress(double p_pa, double b_m, double z_m);

/// The shape of a compressed vein: height and width relative to the rest lumen.
struct VeinShape {
  double height_factor = 1;  ///< in [0, 1]
  double width_factor = 1;   ///< >= 1
  bool closed = false;       ///< height_factor < closed_height_fraction: no lumen
  double transmural_mmhg = 0;  ///< venous pressure minus the load's stress at the vein (mmHg)
};

/// Vein shape under contact force force_n (N) spread over the probe face (aperture_m across
/// the image, footprint_mm along the leg), for a vein centre depth_m below the skin:
/// P_tm = venous_pressure - StripLoadStress(F / (aperture footprint), footprint / 2, depth);
/// height = clamp(1 + P_tm / collapse_pressure, 0, 1) (P_tm < 0 collapses), width =
/// 1 + widening (1 - height). Disabled: the rest shape.
VeinShape VeinCompression(const CompressionConfig& c, double force_n, double aperture_m, double depth_m);

}  // namespace bifurc
