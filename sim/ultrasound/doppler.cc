#include "sim/ultrasound/doppler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pipeline/core/check.h"
#include "pipeline/core/random.h"

namespace bifurc {

namespace {

// Regularised upper incomplete gamma Q(n, x) for integer n >= 1: exp(-x) sum_{k<n} x^k / k!.
double UpperGammaQ(int n, double x) {
  if (x <= 0) return 1;
  double term = 1, sum = 1;
  for (int k = 1; k < n; ++k) {
    term *= x / k;
    sum += term;
  }
  return std::min(1.0, std::exp(-x) * sum);
}

constexpr float kNoColour = std::numeric_limits<float>::quiet_NaN();
constexpr uint64_t kDopplerStream = 0xD0991E4C0102F10Bull;  // separates Doppler draws from others

}  // namespace

double NyquistVelocity(const DopplerConfig& config, const ProbeGeometry& g) {
  return g.c_m_s * config.prf_hz / (4 * g.f0_hz);
}

double WallFilterVelocity(const DopplerConfig& config, const ProbeGeometry& g) {
  return config.wall_filter_hz * g.c_m_s / (2 * g.f0_hz);
}

double WrapVelocity(double v, double v_nyquist) {
  const double period = 2 * v_nyquist;
  return v - period * std::floor((v + v_nyquist) / period);
}

double VelocityNoiseSigma(const DopplerConfig& config, double v_nyquist, double snr) {
  const double snr_term = snr > 0 ? std::sqrt(1 + 1 / snr) : std::numeric_limits<double>::infinity();
  return v_nyquist * config.phase_noise_rad / (M_PI * std::sqrt(static_cast<double>(config.ensemble_length))) *
         snr_term;
}

double ColourProbability(const DopplerConfig& config, double snr) {
  const double t = std::pow(10.0, (config.threshold_db - config.gain_db) / 10);
  const int n = config.ensemble_length;
  return UpperGammaQ(n, n * t / (1 + std::max(0.0, snr)));
}

DopplerFrame SimulateDoppler(const DopplerConfig& config, const ProbeGeometry& g, const cv::Mat& labels,
                             const Eigen::Isometry3d& X_LI, const FlowField& flow, double t_s, uint64_t seed,
                             uint64_t frame_index) {
  BIFURC_CHECK(labels.type() == CV_16UC1 && labels.cols == g.out_width && labels.rows == g.out_height);
  const int w = g.out_width, h = g.out_height;
  DopplerFrame out;
  out.velocity = cv::Mat(h, w, CV_32FC1, cv::Scalar(kNoColour));
  // The frame's randomness: a SplitMix64 state from the seed and the frame index; each pixel's
  // draws come from a generator of its own, seeded from that state and its index, so that a
  // pixel draws only what it needs (the estimator noise of a lumen pixel, the velocity of a
  // noise-coloured one) and the frame's draws need no order.
  SplitMix64Stream rng{seed ^ kDopplerStream};
  rng.state ^= rng.Next() + frame_index * kGoldenGamma;
  rng.Next();
  const uint64_t frame_state = rng.Next();

  const double v_n = NyquistVelocity(config, g), v_wall = WallFilterVelocity(config, g);
  const Eigen::Vector3d beam_L = X_LI.linear().col(1);  // y_I: into the tissue
  const double f0_mhz = g.f0_hz * 1e-6;
  const double p_noise = ColourProbability(config, 0);
  // A flash: the whole box's tissue moves at one axial velocity this frame.
  const bool flash = config.flash_probability > 0 && rng.Uniform() < config.flash_probability;
  const double flash_v = (rng.Uniform() < 0.5 ? -1 : 1) * config.flash_velocity_cm_s * 1e-2;
  out.flash = flash && std::abs(flash_v) >= v_wall;

  // The colour box in pixels (lateral from the image centre, depth below the face).
  const double cx = 0.5 * (w - 1);
  auto clamp_px = [](double v, int n) { return std::clamp(static_cast<int>(std::floor(v)), 0, n); };
  const double left_m = (config.box_centre_mm - 0.5 * config.box_width_mm) * 1e-3;
  const double right_m = (config.box_centre_mm + 0.5 * config.box_width_mm) * 1e-3;
  const double top_m = config.box_top_mm * 1e-3, bottom_m = (config.box_top_mm + config.box_height_mm) * 1e-3;
  const int u0 = clamp_px(std::ceil(cx + left_m / g.pixel_x_m), w);
  const int u1 = clamp_px(cx + right_m / g.pixel_x_m + 1, w);
  const int v0 = clamp_px(std::ceil(top_m / g.pixel_y_m), h);
  const int v1 = clamp_px(bottom_m / g.pixel_y_m + 1, h);

  for (int v = v0; v < v1; ++v) {
    const double depth_m = v * g.pixel_y_m;
    // Flow signal SNR at this depth (two-way path loss); the gain acts in the threshold.
    const double snr_db = config.blood_snr_db - 2 * config.attenuation_db_cm_mhz * f0_mhz * depth_m * 100;
    const double snr = std::pow(10.0, snr_db / 10);
    const double p_blood = ColourProbability(config, snr);
    const double sigma = VelocityNoiseSigma(config, v_n, snr);
    const uint16_t* lab = labels.ptr<uint16_t>(v);
    float* vel = out.velocity.ptr<float>(v);
    for (int u = u0; u < u1; ++u) {
      SplitMix64Stream pixel{frame_state ^ (static_cast<uint64_t>(v) * static_cast<uint64_t>(w) + u) * 0xD1B54A32D192ED03ull};
      const double draw = pixel.Uniform();
      double v_axial = 0;
      bool moving = false;
      if (lab[u] > 0) {
        const Eigen::Vector3d p_L = X_LI * Eigen::Vector3d(u * g.pixel_x_m, depth_m, 0);
        v_axial = -flow.VelocityAt(p_L, lab[u], t_s).dot(beam_L);
        moving = true;
      } else if (out.flash) {
        v_axial = flash_v;
        moving = true;
      }
      // The wall filter removes what the slow-time high-pass sees as slow (after aliasing).
      const double v_seen = WrapVelocity(v_axial, v_n);
      if (moving && std::abs(v_seen) >= v_wall) {
        if (draw < p_blood) vel[u] = static_cast<float>(WrapVelocity(v_seen + sigma * pixel.Normal(), v_n));
      } else if (draw < p_noise) {
        // Noise colour: the phase of noise is uniform.
        const double v_noise = (2 * pixel.Uniform() - 1) * v_n;
        if (std::abs(v_noise) >= v_wall) vel[u] = static_cast<float>(v_noise);
      }
    }
  }

  // Blooming: lumen colour bleeds outward, one pixel ring at a time, each new pixel the mean of
  // its coloured lumen neighbours. A ring grows only next to the pixels the last one added (the
  // first: next to the coloured lumen), so only those are visited; within a ring a pixel reads
  // only pixels coloured before it, so the order of the visits changes nothing.
  const int rings = static_cast<int>(std::lround(config.blooming_mm * 1e-3 / std::min(g.pixel_x_m, g.pixel_y_m)));
  if (rings > 0) {
    cv::Mat source = out.velocity.clone();
    cv::Mat from_lumen(h, w, CV_8UC1, cv::Scalar(0));
    std::vector<int> added;  // pixel indices v * w + u coloured by the last step
    for (int v = 0; v < h; ++v) {
      const uint16_t* lab = labels.ptr<uint16_t>(v);
      const float* src = source.ptr<float>(v);
      uint8_t* fl = from_lumen.ptr<uint8_t>(v);
      for (int u = 0; u < w; ++u)
        if (lab[u] > 0 && !std::isnan(src[u])) {
          fl[u] = 1;
          added.push_back(v * w + u);
        }
    }
    const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
    std::vector<uint8_t> queued(static_cast<size_t>(w) * h, 0);
    std::vector<int> candidates, grown;
    for (int r = 0; r < rings && !added.empty(); ++r) {
      // The pixels of the box next to the last ring, not coloured yet, each once.
      candidates.clear();
      for (const int p : added) {
        const int v = p / w, u = p % w;
        for (int k = 0; k < 4; ++k) {
          const int uu = u + du[k], vv = v + dv[k];
          if (uu < u0 || vv < v0 || uu >= u1 || vv >= v1) continue;
          const int q = vv * w + uu;
          if (from_lumen.data[q] || queued[q]) continue;
          queued[q] = 1;
          candidates.push_back(q);
        }
      }
      grown.clear();
      for (const int q : candidates) {
        queued[q] = 0;
        const int v = q / w, u = q % w;
        double sum = 0;
        int count = 0;
        for (int k = 0; k < 4; ++k) {
          const int uu = u + du[k], vv = v + dv[k];
          if (uu < 0 || vv < 0 || uu >= w || vv >= h || !from_lumen.at<uint8_t>(vv, uu)) continue;
          sum += source.at<float>(vv, uu);
          ++count;
        }
        if (count == 0) continue;
        source.at<float>(v, u) = static_cast<float>(sum / count);
        grown.push_back(q);
      }
      for (const int q : grown) from_lumen.data[q] = 1;
      added.swap(grown);
    }
    for (int v = v0; v < v1; ++v)
      for (int u = u0; u < u1; ++u)
        if (from_lumen.at<uint8_t>(v, u) && labels.at<uint16_t>(v, u) == 0) out.velocity.at<float>(v, u) = source.at<float>(v, u);
  }
  return out;
}

cv::Mat DopplerOverlay(const cv::Mat& bmode, const cv::Mat& velocity, double v_nyquist) {
  BIFURC_CHECK(bmode.type() == CV_8UC1 && velocity.type() == CV_32FC1 && bmode.size() == velocity.size());
  cv::Mat out(bmode.rows, bmode.cols, CV_8UC3);
  for (int v = 0; v < bmode.rows; ++v)
    for (int u = 0; u < bmode.cols; ++u) {
      const uint8_t g = bmode.at<uint8_t>(v, u);
      const float vel = velocity.at<float>(v, u);
      cv::Vec3b& px = out.at<cv::Vec3b>(v, u);
      if (std::isnan(vel)) {
        px = cv::Vec3b(g, g, g);
        continue;
      }
      // Scanner map: dark red -> bright red/yellow toward, dark blue -> cyan away.
      const double a = std::min(1.0, std::abs(vel) / v_nyquist);
      const uint8_t main = static_cast<uint8_t>(std::lround(110 + 145 * a));
      const uint8_t tint = static_cast<uint8_t>(std::lround(200 * a * a));
      px = vel > 0 ? cv::Vec3b(0, tint, main) : cv::Vec3b(main, tint, 0);
    }
  return out;
}

}  // namespace bifurc
