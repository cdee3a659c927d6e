#pragma once
/// @file
/// Colour-flow Doppler frames (docs/ultrasound.md "Colour Doppler"): for one image plane, the
/// signed axial velocity the scanner's autocorrelation estimator shows at every pixel of the
/// output grid, from the frame's label mask (which pixels are lumen) and a FlowField (the blood
/// velocity there), with the scanner's limits: colour box, aliasing at the Nyquist velocity,
/// wall filter, power threshold against the noise, estimator noise falling with the ensemble
/// length, blooming and tissue-motion flash. A stage over value types: the B-mode frame is not
/// touched, so turning Doppler on or off changes no B-mode byte.

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>

#include "sim/ultrasound/doppler_config.h"
#include "sim/ultrasound/flow_model.h"
#include "sim/ultrasound/ultrasound_config.h"

namespace bifurc {

/// One colour frame on the output grid.
struct DopplerFrame {
  /// CV_32FC1, out_height x out_width: the velocity estimate (m/s) along the beam, positive
  /// toward the probe (red); NaN where no colour is shown.
  cv::Mat velocity;
  bool flash = false;  ///< this frame carries a tissue-motion flash
};

/// Nyquist velocity v_N = c PRF / (4 f0) (m/s): axial speeds beyond it alias.
double NyquistVelocity(const DopplerConfig& config, const ProbeGeometry& geometry);

/// Slowest axial speed the wall filter passes, v_w = wall_filter_hz c / (2 f0) (m/s).
double WallFilterVelocity(const DopplerConfig& config, const ProbeGeometry& geometry);

/// v wrapped into [-v_nyquist, v_nyquist) (the phase of the lag-one autocorrelation wraps at pi).
double WrapVelocity(double v, double v_nyquist);

/// Standard deviation (m/s) of the velocity estimate at linear signal-to-noise ratio `snr`:
/// v_N phase_noise_rad / (pi sqrt(N)) sqrt(1 + 1 / snr), N = ensemble_length.
double VelocityNoiseSigma(const DopplerConfig& config, double v_nyquist, double snr);

/// Probability that the power estimate of a pixel of linear SNR `snr` (0: noise only) beats the
/// threshold at the configured gain: the estimate is (1 + snr) X with X ~ Gamma(N, 1/N) (the mean
/// of N exponential powers), so P = Q(N, N T / (1 + snr)), T = 10^((threshold_db - gain_db) / 10),
/// Q the regularised upper incomplete gamma function.
double ColourProbability(const DopplerConfig& config, double snr);

/// The colour frame of image plane X_LI (pose of image frame I in L, ultrasound_config.h) at
/// time t_s. `labels` is the frame's label mask (CV_16UC1, the output grid of `geometry`): a
/// pixel with label > 0 gets the flow of `flow` at its point X_LI (u px, v py, 0). Randomness
/// (estimator noise, noise colour, flashes) comes from `seed` and `frame_index` only: the same
/// inputs give the same bytes.
/// @throws std::logic_error (BIFURC_CHECK) when the mask is not CV_16UC1 of the output grid.
DopplerFrame SimulateDoppler(const DopplerConfig& config, const ProbeGeometry& geometry, const cv::Mat& labels,
                             const Eigen::Isometry3d& X_LI, const FlowField& flow, double t_s, uint64_t seed,
                             uint64_t frame_index);

/// The colour overlay of a frame as a scanner draws it: the B-mode (CV_8UC1) in grey, coloured
/// pixels red (toward the probe) or blue (away), brighter toward +-v_nyquist. CV_8UC3, BGR.
cv::Mat DopplerOverlay(const cv::Mat& bmode, const cv::Mat& velocity, double v_nyquist);

}  // namespace bifurc
