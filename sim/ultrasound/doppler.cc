#include "sim/ultrasound/doppler.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include "pipeline/core/check.h"
#include "pipeline/core/random.h"
#include "sim/ultrasound/simd_clones.h"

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

// The number of k in [0, 2^53) with UniformNonzero01(k << 11) < p, K: since UniformNonzero01
// is non-decreasing in k, a draw u = UniformNonzero01(bits) has u < p exactly when
// bits >> 11 < K, so a pixel compares its bits without converting them (the same outcome, bit
// for bit). K is found next to p 2^53 (monotone steps of at most a few).
uint64_t DrawsBelow(double p) {
  constexpr uint64_t kTop = uint64_t{1} << 53;
  auto below = [p](uint64_t k) { return UniformNonzero01(k << 11) < p; };
  if (!below(0)) return 0;  // also NaN
  if (below(kTop - 1)) return kTop;
  // Here 0 < p <= 1: a start in [0, 2^53), then the boundary between below and not.
  uint64_t k = static_cast<uint64_t>(std::min(p * 9007199254740992.0, 9007199254740991.0));
  while (k > 0 && !below(k - 1)) --k;
  while (k < kTop && below(k)) ++k;
  return k;
}

// The generator state of pixel `index` (v * width + u) of the frame's `frame_state`.
constexpr uint64_t PixelState(uint64_t frame_state, uint64_t index) {
  return frame_state ^ index * 0xD1B54A32D192ED03ull;
}

// The per-row draws are BIFURC_SIMD_CLONES (simd_clones.h; integer arithmetic only).

// The first draw of pixels first_index .. first_index + n - 1 (a vectorised loop over a row),
// as the top 53 bits that UniformNonzero01 turns into the uniform, and whether the pixel needs
// more than that without a flash: it is lumen (label `lab` > 0) or its draw is below k_noise.
BIFURC_SIMD_CLONES void FirstDraws(uint64_t frame_state, uint64_t first_index, int n, const uint16_t* __restrict lab,
                                      uint64_t k_noise, uint64_t* __restrict out, uint8_t* __restrict busy) {
  for (int i = 0; i < n; ++i) {
    const uint64_t draw = SplitMix64(PixelState(frame_state, first_index + i)) >> 11;
    out[i] = draw;
    busy[i] = (lab[i] > 0) | (draw < k_noise);
  }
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
  const uint64_t k_noise = DrawsBelow(p_noise);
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

  // A row's first draws and which pixels need more (FirstDraws; whole blocks of 8 that need
  // nothing are passed over), and the coloured lumen pixels (v * w + u, row by row), where the
  // blooming starts.
  const int bw = std::max(0, u1 - u0);
  std::vector<uint64_t> first(bw);
  std::vector<uint8_t> busy(bw);
  std::vector<int> coloured_lumen;
  for (int v = v0; v < v1; ++v) {
    const double depth_m = v * g.pixel_y_m;
    // Flow signal SNR at this depth (two-way path loss); the gain acts in the threshold.
    const double snr_db = config.blood_snr_db - 2 * config.attenuation_db_cm_mhz * f0_mhz * depth_m * 100;
    const double snr = std::pow(10.0, snr_db / 10);
    const uint64_t k_blood = DrawsBelow(ColourProbability(config, snr));
    const double sigma = VelocityNoiseSigma(config, v_n, snr);
    const uint16_t* lab = labels.ptr<uint16_t>(v);
    float* vel = out.velocity.ptr<float>(v);
    FirstDraws(frame_state, static_cast<uint64_t>(v) * static_cast<uint64_t>(w) + u0, bw, lab + u0, k_noise,
               first.data(), busy.data());
    for (int b = 0; b < bw; b += 8) {
      if (!out.flash && b + 8 <= bw) {
        uint64_t any;
        std::memcpy(&any, busy.data() + b, sizeof(any));
        if (any == 0) continue;
      }
      for (int u = u0 + b; u < u0 + std::min(b + 8, bw); ++u) {
        const uint64_t draw = first[u - u0];
        if (!out.flash && !busy[u - u0]) continue;  // still tissue without noise colour
        // The pixel's generator after its first draw.
        SplitMix64Stream pixel{PixelState(frame_state, static_cast<uint64_t>(v) * static_cast<uint64_t>(w) + u) +
                               kGoldenGamma};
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
        const double v_seen = moving ? WrapVelocity(v_axial, v_n) : 0;
        if (moving && std::abs(v_seen) >= v_wall) {
          if (draw < k_blood) vel[u] = static_cast<float>(WrapVelocity(v_seen + sigma * pixel.Normal(), v_n));
        } else if (draw < k_noise) {
          // Noise colour: the phase of noise is uniform.
          const double v_noise = (2 * pixel.Uniform() - 1) * v_n;
          if (std::abs(v_noise) >= v_wall) vel[u] = static_cast<float>(v_noise);
        }
        if (lab[u] > 0 && !std::isnan(vel[u])) coloured_lumen.push_back(v * w + u);
      }
    }
  }

  // Blooming: lumen colour bleeds outward, one pixel ring at a time, each new pixel the mean of
  // its coloured lumen neighbours. A ring grows only next to the pixels the last one added (the
  // first: next to the coloured lumen), so only those are visited; within a ring a pixel reads
  // only pixels coloured before it, so the order of the visits changes nothing. Only pixels of
  // the box are ever coloured, so the search stays in it. A grown pixel is written into the
  // frame at once; one of the lumen (a lumen pixel without colour of its own) still passes its
  // value on to the next ring but is shown without colour: it gets its own value back at the end.
  const int rings = static_cast<int>(std::lround(config.blooming_mm * 1e-3 / std::min(g.pixel_x_m, g.pixel_y_m)));
  if (rings > 0 && u1 > u0 && v1 > v0) {
    enum : uint8_t { kFromLumen = 1, kQueued = 2 };
    std::vector<uint8_t> state(static_cast<size_t>(bw) * (v1 - v0), 0);  // box pixel (v - v0) * bw + u - u0
    auto at = [&](int v, int u) -> uint8_t& { return state[static_cast<size_t>(v - v0) * bw + (u - u0)]; };
    std::vector<int> added = std::move(coloured_lumen);  // pixel indices v * w + u coloured by the last step
    for (const int p : added) at(p / w, p % w) = kFromLumen;
    const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
    std::vector<int> candidates, grown;
    std::vector<std::pair<int, float>> lumen_grown;  // grown lumen pixels and their own value
    for (int r = 0; r < rings && !added.empty(); ++r) {
      // The pixels of the box next to the last ring, not coloured yet, each once.
      candidates.clear();
      for (const int p : added) {
        const int v = p / w, u = p % w;
        for (int k = 0; k < 4; ++k) {
          const int uu = u + du[k], vv = v + dv[k];
          if (uu < u0 || vv < v0 || uu >= u1 || vv >= v1) continue;
          uint8_t& s = at(vv, uu);
          if (s) continue;
          s = kQueued;
          candidates.push_back(vv * w + uu);
        }
      }
      grown.clear();
      for (const int q : candidates) {
        const int v = q / w, u = q % w;
        at(v, u) = 0;
        double sum = 0;
        int count = 0;
        for (int k = 0; k < 4; ++k) {
          const int uu = u + du[k], vv = v + dv[k];
          if (uu < u0 || vv < v0 || uu >= u1 || vv >= v1 || !(at(vv, uu) & kFromLumen)) continue;
          sum += out.velocity.at<float>(vv, uu);
          ++count;
        }
        if (count == 0) continue;
        float& px = out.velocity.at<float>(v, u);
        if (labels.at<uint16_t>(v, u) > 0) lumen_grown.emplace_back(q, px);
        px = static_cast<float>(sum / count);
        grown.push_back(q);
      }
      for (const int q : grown) at(q / w, q % w) = kFromLumen;
      added.swap(grown);
    }
    for (const auto& [q, own] : lumen_grown) out.velocity.at<float>(q / w, q % w) = own;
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
