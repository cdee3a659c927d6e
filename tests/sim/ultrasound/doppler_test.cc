// Colour Doppler against closed forms: the mean velocity estimate in a straight tube
// at a known tilt equals v cos(theta) within the estimator noise, the noise falls as
// 1 / sqrt(ensemble), aliasing wraps at c PRF / (4 f0), a tube square to the beam shows almost no
// colour, and the arterial velocity follows the pulsation's period and phase. The label masks
// and the expected velocities are computed here from the geometry, not by the code under test.

#include "tests/sim/ultrasound/test_util.h"
#include "sim/ultrasound/doppler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "pipeline/core/random.h"
#include "pipeline/core/yaml_archive.h"
#include "sim/ultrasound/probe_pose.h"
#include "sim/ultrasound/realism.h"

namespace bifurc {
namespace {

constexpr double kTiltDeg = M_PI / 180;

// A tube along y_L (the sweep direction), its axis at depth `depth` below the skin at x = 0.
struct Tube {
  double depth_m = 15e-3, radius_m = 3e-3;
  Eigen::Vector3d point() const { return Eigen::Vector3d(0, 0, -depth_m); }
  bool Inside(const Eigen::Vector3d& p) const { return std::hypot(p.x(), p.z() + depth_m) < radius_m; }
  double Rho(const Eigen::Vector3d& p) const { return std::hypot(p.x(), p.z() + depth_m) / radius_m; }
};

ProbeGeometry Geometry() { return MakeProbeGeometry(ProbeConfig{}); }

// The image plane of a probe on the skin at y = 0, tilted heel-toe by tilt_deg.
Eigen::Isometry3d Plane(const ProbeGeometry& g, double tilt_deg) {
  return TransverseProbePose(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), tilt_deg * kTiltDeg) * ImageInProbe(g);
}

// Label mask of the tube in the plane, computed from the geometry (label 1 inside).
cv::Mat TubeMask(const ProbeGeometry& g, const Eigen::Isometry3d& X_LI, const Tube& tube) {
  cv::Mat m(g.out_height, g.out_width, CV_16UC1, cv::Scalar(0));
  for (int v = 0; v < g.out_height; ++v)
    for (int u = 0; u < g.out_width; ++u)
      if (tube.Inside(X_LI * Eigen::Vector3d(u * g.pixel_x_m, v * g.pixel_y_m, 0))) m.at<uint16_t>(v, u) = 1;
  return m;
}

DopplerConfig Quiet() {
  DopplerConfig c;
  c.enabled = true;
  c.blooming_mm = 0;
  c.flash_probability = 0;
  return c;
}

struct LumenStats {
  int lumen = 0, coloured = 0;
  double mean_measured = 0, mean_true = 0, rms_error = 0;
};

// Measured vs true axial velocity (-v . beam, closed form v_c (1 - rho^2) sin(tilt) for the
// parabolic tube along y_L) over the lumen pixels.
LumenStats Compare(const ProbeGeometry& g, const Eigen::Isometry3d& X_LI, const Tube& tube, const cv::Mat& mask,
                   const cv::Mat& vel, double v_centre, double exponent) {
  LumenStats s;
  const Eigen::Vector3d beam = X_LI.linear().col(1);
  double sm = 0, st = 0, se = 0;
  for (int v = 0; v < g.out_height; ++v)
    for (int u = 0; u < g.out_width; ++u) {
      if (!mask.at<uint16_t>(v, u)) continue;
      ++s.lumen;
      const float m = vel.at<float>(v, u);
      if (std::isnan(m)) continue;
      ++s.coloured;
      const Eigen::Vector3d p = X_LI * Eigen::Vector3d(u * g.pixel_x_m, v * g.pixel_y_m, 0);
      const double truth = -v_centre * (1 - std::pow(tube.Rho(p), exponent)) * beam.y();
      sm += m, st += truth, se += (m - truth) * (m - truth);
    }
  if (s.coloured > 0) {
    s.mean_measured = sm / s.coloured;
    s.mean_true = st / s.coloured;
    s.rms_error = std::sqrt(se / s.coloured);
  }
  return s;
}

TEST(DopplerTest, NyquistAndWallFilterClosedForms) {
  const ProbeGeometry g = Geometry();
  DopplerConfig c;
  c.prf_hz = 4000;
  EXPECT_NEAR(NyquistVelocity(c, g), 1540.0 * 4000 / (4 * 5e6), 1e-12);
  c.wall_filter_hz = 200;
  EXPECT_NEAR(WallFilterVelocity(c, g), 200 * 1540.0 / (2 * 5e6), 1e-12);
  EXPECT_NEAR(WrapVelocity(0.5, 0.3), 0.5 - 0.6, 1e-12);
  EXPECT_NEAR(WrapVelocity(-0.35, 0.3), 0.25, 1e-12);
  EXPECT_NEAR(WrapVelocity(0.1, 0.3), 0.1, 1e-15);
}

TEST(DopplerTest, MeanEstimateInTiltedTubeIsVCosTheta) {
  const ProbeGeometry g = Geometry();
  const Tube tube;
  const double v_c = 0.5;
  for (double tilt : {10.0, 20.0}) {
    const Eigen::Isometry3d X_LI = Plane(g, tilt);
    const cv::Mat mask = TubeMask(g, X_LI, tube);
    DopplerConfig c = Quiet();
    c.wall_filter_hz = 0;
    const StraightTubeFlow flow(tube.point(), Eigen::Vector3d::UnitY(), tube.radius_m, v_c, 2);
    const DopplerFrame f = SimulateDoppler(c, g, mask, X_LI, flow, 0, 7, 0);
    const LumenStats s = Compare(g, X_LI, tube, mask, f.velocity, v_c, 2);
    ASSERT_GT(s.lumen, 500) << tilt;
    EXPECT_GT(s.coloured, 0.95 * s.lumen) << tilt;
    // theta = 90 deg - tilt between the beam and the flow: v cos(theta) = v sin(tilt), toward
    // the heel (away from the probe for flow along +y_L and a forward-leaning face).
    const double sigma = VelocityNoiseSigma(c, NyquistVelocity(c, g), std::pow(10.0, c.blood_snr_db / 10));
    EXPECT_NEAR(s.mean_measured, s.mean_true, 5 * sigma / std::sqrt(s.coloured) + 2e-3 * v_c) << tilt;
    // Parabolic profile over the (elliptical) cut: mean 1/2 of the centreline value.
    EXPECT_NEAR(s.mean_measured, -0.5 * v_c * std::sin(tilt * kTiltDeg), 0.03 * v_c * std::sin(tilt * kTiltDeg)) << tilt;
  }
}

TEST(DopplerTest, EstimatorNoiseFallsWithEnsembleLength) {
  const ProbeGeometry g = Geometry();
  const Tube tube;
  const Eigen::Isometry3d X_LI = Plane(g, 15);
  const cv::Mat mask = TubeMask(g, X_LI, tube);
  const StraightTubeFlow flow(tube.point(), Eigen::Vector3d::UnitY(), tube.radius_m, 0.3, 2);
  std::vector<double> rms;
  for (int n : {4, 16}) {
    DopplerConfig c = Quiet();
    c.wall_filter_hz = 0;
    c.ensemble_length = n;
    c.phase_noise_rad = 1.0;
    c.attenuation_db_cm_mhz = 0;
    const DopplerFrame f = SimulateDoppler(c, g, mask, X_LI, flow, 0, 3, 1);
    const LumenStats s = Compare(g, X_LI, tube, mask, f.velocity, 0.3, 2);
    const double sigma = VelocityNoiseSigma(c, NyquistVelocity(c, g), std::pow(10.0, c.blood_snr_db / 10));
    // The closed form: v_N phase_noise / (pi sqrt(N)) at high SNR.
    EXPECT_NEAR(sigma, NyquistVelocity(c, g) * 1.0 / (M_PI * std::sqrt(n)), 1e-3 * sigma);
    EXPECT_NEAR(s.rms_error, sigma, 0.1 * sigma) << n;
    rms.push_back(s.rms_error);
  }
  EXPECT_NEAR(rms[0] / rms[1], 2.0, 0.2);  // sqrt(16 / 4)
}

TEST(DopplerTest, AliasingWrapsAtNyquistVelocity) {
  const ProbeGeometry g = Geometry();
  const Tube tube;
  const double tilt = 20;
  const Eigen::Isometry3d X_LI = Plane(g, tilt);
  const cv::Mat mask = TubeMask(g, X_LI, tube);
  DopplerConfig c = Quiet();
  c.prf_hz = 2000;
  c.phase_noise_rad = 0;
  c.wall_filter_hz = 0;
  const double v_n = 1540.0 * c.prf_hz / (4 * 5e6);  // 0.154 m/s
  // Centreline axial speed 1.6 v_N: the core aliases (reads positive), the rim does not.
  const double v_c = 1.6 * v_n / std::sin(tilt * kTiltDeg);
  const StraightTubeFlow flow(tube.point(), Eigen::Vector3d::UnitY(), tube.radius_m, v_c, 2);
  const DopplerFrame f = SimulateDoppler(c, g, mask, X_LI, flow, 0, 1, 0);
  const Eigen::Vector3d beam = X_LI.linear().col(1);
  int aliased = 0, checked = 0;
  for (int v = 0; v < g.out_height; ++v)
    for (int u = 0; u < g.out_width; ++u) {
      const float m = f.velocity.at<float>(v, u);
      if (!mask.at<uint16_t>(v, u) || std::isnan(m)) continue;
      const Eigen::Vector3d p = X_LI * Eigen::Vector3d(u * g.pixel_x_m, v * g.pixel_y_m, 0);
      const double truth = -v_c * (1 - std::pow(tube.Rho(p), 2)) * beam.y();  // negative
      const double expected = truth < -v_n ? truth + 2 * v_n : truth;
      EXPECT_NEAR(m, expected, 1e-5) << u << "," << v;
      EXPECT_GE(m, -v_n - 1e-6);
      EXPECT_LT(m, v_n + 1e-6);
      aliased += truth < -v_n;
      ++checked;
    }
  EXPECT_GT(aliased, 50);
  EXPECT_GT(checked - aliased, 50);
}

TEST(DopplerTest, SquareProbeOnPerpendicularTubeShowsAlmostNoColour) {
  const ProbeGeometry g = Geometry();
  const Tube tube;
  const StraightTubeFlow flow(tube.point(), Eigen::Vector3d::UnitY(), tube.radius_m, 0.8, 2);
  for (double tilt : {0.0, 15.0}) {
    const Eigen::Isometry3d X_LI = Plane(g, tilt);
    const cv::Mat mask = TubeMask(g, X_LI, tube);
    const DopplerFrame f = SimulateDoppler(Quiet(), g, mask, X_LI, flow, 0, 11, 2);
    const LumenStats s = Compare(g, X_LI, tube, mask, f.velocity, 0.8, 2);
    const double fraction = static_cast<double>(s.coloured) / s.lumen;
    if (tilt == 0)
      EXPECT_LT(fraction, 0.01);
    else
      EXPECT_GT(fraction, 0.9);
  }
}

TEST(DopplerTest, ArterialVelocityFollowsPulsationPeriodAndPhase) {
  const ProbeGeometry g = Geometry();
  const Tube tube;
  const Eigen::Isometry3d X_LI = Plane(g, 15);
  const cv::Mat mask = TubeMask(g, X_LI, tube);
  PulsationConfig pulse;
  pulse.heart_rate_bpm = 75;  // period 0.8 s
  pulse.phase_at_start = 0.3;
  FlowConfig flow_config;
  const StraightTubeFlow flow(tube.point(), Eigen::Vector3d::UnitY(), tube.radius_m, flow_config, pulse);
  DopplerConfig c = Quiet();
  c.prf_hz = 12000;  // no aliasing at the systolic peak
  const double dt = 0.01;
  std::vector<double> speed;  // mean measured speed toward the heel (along the flow)
  for (int k = 0; k < 320; ++k) {
    const DopplerFrame f = SimulateDoppler(c, g, mask, X_LI, flow, k * dt, 5, k);
    double sum = 0;
    int n = 0;
    for (int v = 0; v < g.out_height; ++v)
      for (int u = 0; u < g.out_width; ++u)
        if (mask.at<uint16_t>(v, u) && !std::isnan(f.velocity.at<float>(v, u))) sum += f.velocity.at<float>(v, u), ++n;
    speed.push_back(n > 0 ? -sum / n : 0);
  }
  // Period: the autocorrelation's highest peak past half a beat is at 0.8 s.
  const int size = static_cast<int>(speed.size());
  double mean = 0;
  for (double s : speed) mean += s / size;
  int best_lag = 0;
  double best = -1e300;
  for (int lag = 40; lag < 120; ++lag) {
    double r = 0;
    for (int i = 0; i + lag < size; ++i) r += (speed[i] - mean) * (speed[i + lag] - mean);
    r /= size - lag;
    if (r > best) best = r, best_lag = lag;
  }
  EXPECT_NEAR(best_lag * dt, 60 / pulse.heart_rate_bpm, 1.5 * dt);
  // Phase: the fastest forward flow of each beat comes with the pulsation's widest lumen.
  pulse.diameter_change_percent = 6;
  for (int beat = 0; beat < 3; ++beat) {
    const int k0 = static_cast<int>(beat * 80), k1 = k0 + 80;
    int k_speed = k0, k_diam = k0;
    for (int k = k0; k < k1; ++k) {
      if (speed[k] > speed[k_speed]) k_speed = k;
      if (ArterialDiameterFactor(pulse, k * dt) > ArterialDiameterFactor(pulse, k_diam * dt)) k_diam = k;
    }
    EXPECT_NEAR(k_speed, k_diam, 2) << beat;
  }
  // Triphasic: the early-diastolic reversal shows as flow against the forward direction, at
  // least 0.8 of its parabolic lumen mean REV sin(tilt) / 2 (the wall filter drops the slow rim,
  // which raises the mean of what is shown).
  EXPECT_LT(*std::min_element(speed.begin(), speed.end()),
            -0.8 * 0.5 * flow_config.arterial_reverse_cm_s * 1e-2 * std::sin(15 * kTiltDeg));
}

TEST(DopplerTest, SameSeedSameBytesOtherFrameOtherNoise) {
  const ProbeGeometry g = Geometry();
  const Tube tube;
  const Eigen::Isometry3d X_LI = Plane(g, 12);
  const cv::Mat mask = TubeMask(g, X_LI, tube);
  const StraightTubeFlow flow(tube.point(), Eigen::Vector3d::UnitY(), tube.radius_m, 0.4, 2);
  DopplerConfig c;
  c.enabled = true;
  c.flash_probability = 0.5;
  const DopplerFrame a = SimulateDoppler(c, g, mask, X_LI, flow, 0.1, 9, 4);
  const DopplerFrame b = SimulateDoppler(c, g, mask, X_LI, flow, 0.1, 9, 4);
  const DopplerFrame other = SimulateDoppler(c, g, mask, X_LI, flow, 0.1, 9, 5);
  ASSERT_EQ(a.velocity.total(), b.velocity.total());
  EXPECT_EQ(0, std::memcmp(a.velocity.data, b.velocity.data, a.velocity.total() * sizeof(float)));
  EXPECT_NE(0, std::memcmp(a.velocity.data, other.velocity.data, a.velocity.total() * sizeof(float)));
}

// The colour frame as the straightforward per-pixel code computes it (SimulateDoppler before
// its row-wise draws, integer thresholds, skipped still pixels and in-place blooming; kept here
// as the independent brute force): every pixel of the box draws its uniform and compares it as
// a double, the blooming grows on a copy of the frame over the whole image.
cv::Mat ReferenceDoppler(const DopplerConfig& config, const ProbeGeometry& g, const cv::Mat& labels,
                         const Eigen::Isometry3d& X_LI, const FlowField& flow, double t_s, uint64_t seed,
                         uint64_t frame_index) {
  const int w = g.out_width, h = g.out_height;
  cv::Mat out(h, w, CV_32FC1, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  SplitMix64Stream rng{seed ^ 0xD0991E4C0102F10Bull};  // doppler.cc's stream tag
  rng.state ^= rng.Next() + frame_index * kGoldenGamma;
  rng.Next();
  const uint64_t frame_state = rng.Next();
  const double v_n = NyquistVelocity(config, g), v_wall = WallFilterVelocity(config, g);
  const Eigen::Vector3d beam_L = X_LI.linear().col(1);
  const double p_noise = ColourProbability(config, 0);
  const bool flash = config.flash_probability > 0 && rng.Uniform() < config.flash_probability;
  const double flash_v = (rng.Uniform() < 0.5 ? -1 : 1) * config.flash_velocity_cm_s * 1e-2;
  const bool flashing = flash && std::abs(flash_v) >= v_wall;
  const double cx = 0.5 * (w - 1);
  auto clamp_px = [](double v, int n) { return std::clamp(static_cast<int>(std::floor(v)), 0, n); };
  const int u0 = clamp_px(std::ceil(cx + (config.box_centre_mm - 0.5 * config.box_width_mm) * 1e-3 / g.pixel_x_m), w);
  const int u1 = clamp_px(cx + (config.box_centre_mm + 0.5 * config.box_width_mm) * 1e-3 / g.pixel_x_m + 1, w);
  const int v0 = clamp_px(std::ceil(config.box_top_mm * 1e-3 / g.pixel_y_m), h);
  const int v1 = clamp_px((config.box_top_mm + config.box_height_mm) * 1e-3 / g.pixel_y_m + 1, h);
  for (int v = v0; v < v1; ++v) {
    const double depth_m = v * g.pixel_y_m;
    const double snr_db = config.blood_snr_db - 2 * config.attenuation_db_cm_mhz * g.f0_hz * 1e-6 * depth_m * 100;
    const double snr = std::pow(10.0, snr_db / 10);
    const double p_blood = ColourProbability(config, snr), sigma = VelocityNoiseSigma(config, v_n, snr);
    for (int u = u0; u < u1; ++u) {
      SplitMix64Stream pixel{frame_state ^ (static_cast<uint64_t>(v) * w + u) * 0xD1B54A32D192ED03ull};
      const double draw = pixel.Uniform();
      const uint16_t label = labels.at<uint16_t>(v, u);
      double v_axial = 0;
      bool moving = false;
      if (label > 0) {
        v_axial = -flow.VelocityAt(X_LI * Eigen::Vector3d(u * g.pixel_x_m, depth_m, 0), label, t_s).dot(beam_L);
        moving = true;
      } else if (flashing) {
        v_axial = flash_v;
        moving = true;
      }
      const double v_seen = WrapVelocity(v_axial, v_n);
      float& px = out.at<float>(v, u);
      if (moving && std::abs(v_seen) >= v_wall) {
        if (draw < p_blood) px = static_cast<float>(WrapVelocity(v_seen + sigma * pixel.Normal(), v_n));
      } else if (draw < p_noise) {
        const double v_noise = (2 * pixel.Uniform() - 1) * v_n;
        if (std::abs(v_noise) >= v_wall) px = static_cast<float>(v_noise);
      }
    }
  }
  const int rings = static_cast<int>(std::lround(config.blooming_mm * 1e-3 / std::min(g.pixel_x_m, g.pixel_y_m)));
  cv::Mat source = out.clone();
  cv::Mat from_lumen(h, w, CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      from_lumen.at<uint8_t>(v, u) = labels.at<uint16_t>(v, u) > 0 && !std::isnan(source.at<float>(v, u));
  // Ring by ring over the whole box: a pixel not coloured yet next to a pixel coloured before
  // this ring gets the mean of those neighbours (in the order right, left, below, above).
  const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
  for (int r = 0; r < rings; ++r) {
    cv::Mat grown(h, w, CV_8UC1, cv::Scalar(0));
    for (int v = v0; v < v1; ++v)
      for (int u = u0; u < u1; ++u) {
        if (from_lumen.at<uint8_t>(v, u)) continue;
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
        grown.at<uint8_t>(v, u) = 1;
      }
    from_lumen |= grown;
  }
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u)
      if (from_lumen.at<uint8_t>(v, u) && labels.at<uint16_t>(v, u) == 0) out.at<float>(v, u) = source.at<float>(v, u);
  return out;
}

// SimulateDoppler gives the reference's bytes (NaN payloads included) in every regime: the
// defaults, flashes, a high gain (noise colour everywhere, lumen pixels below the wall filter
// too), wide blooming, a box cut by the image's edges, a square plane (lumen without colour,
// which the blooming reaches), two tubes of two labels, aliasing.
TEST(DopplerTest, FrameIsBitForBitTheStraightforwardPerPixelCode) {
  const ProbeGeometry g = Geometry();
  const Tube tube;
  Tube second;
  second.depth_m = 22e-3;
  second.radius_m = 2e-3;
  int compared = 0;
  for (const double tilt : {0.0, 12.0, 20.0}) {
    const Eigen::Isometry3d X_LI = Plane(g, tilt);
    cv::Mat mask = TubeMask(g, X_LI, tube);
    const cv::Mat mask2 = TubeMask(g, X_LI * Eigen::Translation3d(8e-3, 0, 0), second);
    mask.setTo(2, mask2 != 0);
    const StraightTubeFlow flow(tube.point(), Eigen::Vector3d(0.1, 1, 0).normalized(), tube.radius_m, 0.9, 2);
    for (int regime = 0; regime < 6; ++regime) {
      DopplerConfig c;
      c.enabled = true;
      if (regime == 1) c.flash_probability = 0.7, c.flash_velocity_cm_s = 5;
      if (regime == 2) c.gain_db = 12;
      if (regime == 3) c.blooming_mm = 1.2, c.gain_db = 6;
      if (regime == 4) c.box_centre_mm = 15, c.box_width_mm = 25, c.box_top_mm = 5, c.box_height_mm = 20;
      if (regime == 5) c.prf_hz = 1500, c.ensemble_length = 4, c.blooming_mm = 0.5;
      for (const uint64_t frame : {0, 1, 2, 7}) {
        const DopplerFrame got = SimulateDoppler(c, g, mask, X_LI, flow, 0.05 * frame, 3, frame);
        const cv::Mat want = ReferenceDoppler(c, g, mask, X_LI, flow, 0.05 * frame, 3, frame);
        ASSERT_EQ(got.velocity.size(), want.size());
        ASSERT_EQ(0, std::memcmp(got.velocity.data, want.data, want.total() * sizeof(float)))
            << "tilt " << tilt << " regime " << regime << " frame " << frame;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 72);
}

TEST(DopplerTest, BloomingBleedsColourPastTheWall) {
  const ProbeGeometry g = Geometry();
  const Tube tube;
  const Eigen::Isometry3d X_LI = Plane(g, 15);
  const cv::Mat mask = TubeMask(g, X_LI, tube);
  const StraightTubeFlow flow(tube.point(), Eigen::Vector3d::UnitY(), tube.radius_m, 0.5, 8);
  DopplerConfig c = Quiet();
  auto outside = [&](const DopplerFrame& f) {
    int n = 0;
    for (int v = 0; v < g.out_height; ++v)
      for (int u = 0; u < g.out_width; ++u)
        n += !mask.at<uint16_t>(v, u) && !std::isnan(f.velocity.at<float>(v, u));
    return n;
  };
  EXPECT_LT(outside(SimulateDoppler(c, g, mask, X_LI, flow, 0, 2, 0)), 5);
  c.blooming_mm = 0.6;
  // A ring of about 0.6 mm / 0.148 mm = 4 pixels around a 3 mm lumen: hundreds of pixels.
  EXPECT_GT(outside(SimulateDoppler(c, g, mask, X_LI, flow, 0, 2, 0)), 300);
}

TEST(DopplerTest, NoiseColourFollowsGainOverThreshold) {
  DopplerConfig c;
  c.ensemble_length = 1 + 1;  // N = 2: Q(2, x) = e^-x (1 + x)
  c.threshold_db = 3;
  c.gain_db = 0;
  const double t = std::pow(10.0, 0.3);
  EXPECT_NEAR(ColourProbability(c, 0), std::exp(-2 * t) * (1 + 2 * t), 1e-12);
  c.gain_db = 20;
  EXPECT_GT(ColourProbability(c, 0), 0.9);
}

TEST(DopplerTest, NoColourOutsideTheColourBox) {
  const ProbeGeometry g = Geometry();
  const Tube tube;
  const Eigen::Isometry3d X_LI = Plane(g, 15);
  const cv::Mat mask = TubeMask(g, X_LI, tube);
  const StraightTubeFlow flow(tube.point(), Eigen::Vector3d::UnitY(), tube.radius_m, 0.5, 2);
  DopplerConfig c = Quiet();
  c.gain_db = 30;  // colour noise everywhere the box reaches
  c.box_centre_mm = 5;
  c.box_width_mm = 10;
  c.box_top_mm = 10;
  c.box_height_mm = 20;
  const DopplerFrame f = SimulateDoppler(c, g, mask, X_LI, flow, 0, 4, 0);
  int inside = 0, outside = 0;
  for (int v = 0; v < g.out_height; ++v)
    for (int u = 0; u < g.out_width; ++u) {
      if (std::isnan(f.velocity.at<float>(v, u))) continue;
      const double x_mm = (u - 0.5 * (g.out_width - 1)) * g.pixel_x_m * 1e3, y_mm = v * g.pixel_y_m * 1e3;
      const bool in_box = x_mm >= 0 - 1e-9 && x_mm <= 10 + 1e-9 && y_mm >= 10 - 1e-9 && y_mm <= 30 + 1e-9;
      (in_box ? inside : outside) += 1;
    }
  EXPECT_EQ(outside, 0);
  EXPECT_GT(inside, 1000);
}

using testing::Load;

TEST(DopplerConfigTest, LoadSaveLoadRoundTripAndErrorsNameFileKeyAndValue) {
  const auto a = Load<UltrasoundConfig>(
      "ultrasound:\n  doppler: {enabled: true, prf_hz: 3500, flow: {arterial_psv_cm_s: 80}}\n", "ultrasound");
  EXPECT_TRUE(a.doppler.enabled);
  EXPECT_EQ(a.doppler.prf_hz, 3500);
  EXPECT_EQ(a.doppler.flow.arterial_psv_cm_s, 80);
  EXPECT_EQ(a.doppler.ensemble_length, 10);  // default kept
  EXPECT_EQ(EmitYaml(YamlWriter::Write(a)), testing::UltrasoundRoundTripYaml(a));
  auto message = testing::UltrasoundLoadError;
  EXPECT_EQ(message("ultrasound:\n  doppler: {prf_hz: 60000}\n"),
            "t.yaml:2:21: ultrasound.doppler.prf_hz: must be in [100, 50000] (got 60000)");
}

}  // namespace
}  // namespace bifurc
