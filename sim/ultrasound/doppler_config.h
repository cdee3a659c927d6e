#pragma once
/// @file
/// Colour-flow Doppler: the scenario's `ultrasound.doppler` section (the scanner's colour
/// settings) and its `flow` subsection (the blood flow the phantom carries). Data only; the
/// flow closed forms are in flow_model.h, the colour measurement in doppler.h. Model, numbers
/// and sources: docs/ultrasound.md ("Colour Doppler").

#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// Blood flow of the phantom (`ultrasound.doppler.flow`). Arterial flow runs proximal ->
/// distal along each arterial centreline with a triphasic waveform phase-locked to the
/// arterial pulsation (`ultrasound.realism.pulsation`: heart rate, systole fraction, phase);
/// venous flow runs the other way, slow and phasic with respiration. Velocities are the
/// centreline (peak) velocities; across the lumen the speed is v_c (1 - rho^n), rho the
/// normalised distance from the centreline, n = profile_exponent.
struct FlowConfig {
  /// Peak systolic centreline velocity of the arteries. Human CFA 114 +- 25 cm/s (Jager et al.
  /// 1985, 55 healthy subjects); the pig value is *assumed* of the same order.
  double arterial_psv_cm_s = 100;
  /// Peak of the early-diastolic reversal (*assumed*: about a third of the PSV, the
  /// textbook triphasic femoral waveform).
  double arterial_reverse_cm_s = 30;
  /// Peak of the late-diastolic forward wave (*assumed*).
  double arterial_late_forward_cm_s = 10;
  /// Fraction of the cardiac cycle the reversal lasts, right after systole (*assumed*).
  double reversal_fraction = 0.15;
  /// Fraction of the cycle the late forward wave lasts, after the reversal (*assumed*). The
  /// diastolic waves follow systole and are cut at the cycle's end.
  double late_forward_fraction = 0.25;
  /// Mean centreline velocity of the veins (*assumed*: supine femoral vein 10-20 cm/s).
  double venous_mean_cm_s = 12;
  /// Respiratory modulation of the venous velocity: v = mean (1 + f sin(2 pi t / T)).
  double venous_phasic_fraction = 0.5;
  double respiratory_period_s = 4;  ///< T (*assumed*: 15 breaths per minute)
  /// Profile exponent n: 2 = parabolic (Poiseuille), larger = blunter (plug flow as n -> inf).
  double profile_exponent = 2;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("arterial_psv_cm_s", &arterial_psv_cm_s, "arterial peak systolic centreline velocity (cm/s)",
             Range::Closed(0, 500).Because("normal CFA 114 +- 25 cm/s; a tight stenosis reaches 400-500"));
    a->Visit("arterial_reverse_cm_s", &arterial_reverse_cm_s, "peak early-diastolic reverse velocity (cm/s)",
             Range::Closed(0, 200).Because("the reversal is a fraction of the systolic peak"));
    a->Visit("arterial_late_forward_cm_s", &arterial_late_forward_cm_s, "peak late-diastolic forward velocity (cm/s)",
             Range::Closed(0, 200).Because("the late forward wave is a fraction of the systolic peak"));
    a->Visit("reversal_fraction", &reversal_fraction, "fraction of the cardiac cycle the reversal lasts",
             Range::Closed(0, 1).Because("a fraction of the cycle"));
    a->Visit("late_forward_fraction", &late_forward_fraction, "fraction of the cardiac cycle the late forward wave lasts",
             Range::Closed(0, 1).Because("a fraction of the cycle"));
    a->Visit("venous_mean_cm_s", &venous_mean_cm_s, "mean venous centreline velocity, toward the heart (cm/s)",
             Range::Closed(0, 100).Because("supine femoral vein flow is 10-20 cm/s, augmented up to ~100"));
    a->Visit("venous_phasic_fraction", &venous_phasic_fraction, "respiratory modulation of the venous velocity (fraction of the mean)",
             Range::Closed(0, 1).Because("a fraction of the mean; 1 stops the flow at expiration"));
    a->Visit("respiratory_period_s", &respiratory_period_s, "respiratory period (s)",
             Range::Closed(1, 20).Because("3 to 60 breaths per minute"));
    a->Visit("profile_exponent", &profile_exponent, "velocity profile exponent n, v = v_c (1 - rho^n); 2 parabolic, larger blunter",
             Range::Closed(1, 100).Because("1 is a cone, 100 is plug flow"));
  }
};

/// The scanner's colour-flow settings (`ultrasound.doppler`).
///
/// Measurement: the axial velocity v_a = -v . b (b the beam direction into the tissue: positive
/// toward the probe, shown red) of every lumen pixel, wrapped into [-v_N, v_N) with the Nyquist
/// velocity v_N = c PRF / (4 f0); the wall filter removes |v_a| (after wrapping) below
/// v_w = wall_filter_hz c / (2 f0); the flow signal's SNR falls with depth; a pixel shows
/// colour when its estimated power (Gamma-distributed over the ensemble) beats the threshold;
/// the velocity estimate has noise sigma = v_N phase_noise_rad / (pi sqrt(N)) sqrt(1 + 1/SNR),
/// N the ensemble length.
struct DopplerConfig {
  bool enabled = false;  ///< false: no colour (and no B-mode byte changes either way)
  double prf_hz = 5000;           ///< pulse repetition frequency of the colour lines
  int ensemble_length = 10;       ///< pulses per colour line (packet size)
  double wall_filter_hz = 100;    ///< high-pass cutoff of the wall (clutter) filter
  double gain_db = 0;             ///< colour gain (raises signal and noise above the threshold)
  double threshold_db = 6;        ///< colour shown where the power estimate / noise beats this
  double blood_snr_db = 40;       ///< flow signal / noise at the skin with zero gain (*assumed*)
  double attenuation_db_cm_mhz = 0.7;  ///< path loss of the flow signal, each way (soft tissue)
  double phase_noise_rad = 0.5;   ///< std. dev. of one pulse-pair phase at high SNR (*assumed*)
  double box_centre_mm = 0;       ///< colour box centre across the image, from the image centre
  double box_width_mm = 200;      ///< colour box width (clipped to the image)
  double box_top_mm = 0;          ///< colour box top, below the face
  double box_height_mm = 300;     ///< colour box height (clipped to the image)
  double blooming_mm = 0.3;       ///< colour bleeds this far beyond the lumen
  double flash_probability = 0;   ///< chance per frame of a tissue-motion flash over the box
  double flash_velocity_cm_s = 3; ///< axial tissue velocity of a flash
  FlowConfig flow;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", &enabled, "colour-flow Doppler frames (velocity maps) beside the B-mode");
    a->Visit("prf_hz", &prf_hz, "colour pulse repetition frequency (Hz); Nyquist velocity c PRF / (4 f0)",
             Range::Closed(100, 50000).Because("colour PRFs are 0.5-20 kHz; 50 kHz is a 1.5 cm round trip"));
    a->Visit("ensemble_length", &ensemble_length, "pulses per colour line (ensemble, packet size)",
             Range::Closed(2, 64).Because("a velocity needs two pulses; scanners use 6-20"));
    a->Visit("wall_filter_hz", &wall_filter_hz, "wall filter cutoff (Hz of Doppler shift)",
             Range::Closed(0, 2000).Because("clinical wall filters are 25-800 Hz"));
    a->Visit("gain_db", &gain_db, "colour gain (dB)",
             Range::Closed(-60, 60).Because("a scanner's colour gain knob spans tens of dB"));
    a->Visit("threshold_db", &threshold_db, "colour power threshold over the noise (dB)",
             Range::Closed(-20, 60).Because("a power threshold of tens of dB over the noise"));
    a->Visit("blood_snr_db", &blood_snr_db, "flow signal to noise ratio at the skin, zero gain (dB)",
             Range::Closed(-20, 100).Because("blood backscatter is 30-60 dB below tissue but far above the receiver noise"));
    a->Visit("attenuation_db_cm_mhz", &attenuation_db_cm_mhz, "one-way path loss of the flow signal (dB/cm/MHz)",
             Range::Closed(0, 10).Because("soft tissue 0.5-1.1 dB/cm/MHz"));
    a->Visit("phase_noise_rad", &phase_noise_rad, "std. dev. of one pulse-pair phase estimate at high SNR (rad)",
             Range::Closed(0, 3.14).Because("a phase error beyond pi is no estimate"));
    a->Visit("box_centre_mm", &box_centre_mm, "colour box centre across the image, from the image centre (mm)",
             Range::Closed(-100, 100).Because("within the widest aperture"));
    a->Visit("box_width_mm", &box_width_mm, "colour box width (mm, clipped to the image)",
             Range::LeftOpen(0, 200).Because("the widest aperture"));
    a->Visit("box_top_mm", &box_top_mm, "colour box top below the face (mm)",
             Range::Closed(0, 300).Because("within the 300 mm depth limit"));
    a->Visit("box_height_mm", &box_height_mm, "colour box height (mm, clipped to the image)",
             Range::LeftOpen(0, 300).Because("within the 300 mm depth limit"));
    a->Visit("blooming_mm", &blooming_mm, "colour bleeding beyond the lumen wall (mm)",
             Range::Closed(0, 10).Because("blooming of high gain is up to a few mm"));
    a->Visit("flash_probability", &flash_probability, "chance per frame of a tissue-motion flash over the colour box",
             Range::Closed(0, 1).Because("a probability"));
    a->Visit("flash_velocity_cm_s", &flash_velocity_cm_s, "axial tissue velocity of a flash (cm/s)",
             Range::Closed(0, 50).Because("tissue moves at most tens of cm/s"));
    a->Visit("flow", &flow, "blood flow of the phantom (arterial triphasic, venous phasic)");
  }
};

}  // namespace bifurc
