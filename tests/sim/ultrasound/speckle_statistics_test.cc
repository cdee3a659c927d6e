// Speckle statistics of the B-mode synthesizer (bmode_simulator.h; issue 45): the properties a
// scatterer model must keep, measured on the linear envelope before log compression in fully
// developed speckle (homogeneous muscle, speckle and slice thickness only), each against its
// closed form:
//  - first order: envelope SNR (mean / sd) of a Rayleigh envelope, sqrt(pi / (4 - pi)) = 1.913,
//    and the Nakagami m of the intensity, (E I)^2 / Var I = 1;
//  - grain: the intensity autocovariance of circular Gaussian speckle is |R_h|^2 (R_h the PSF's
//    autocorrelation), whose full width at half maximum is, for the Gaussian PSF, the PSF's
//    amplitude FWHM, axially (pulse_cycles lambda / 2) and laterally (lambda F#);
//  - elevation: two planes Delta apart share scatterers weighted by the slice profile, so the
//    intensity correlation is exp(-Delta^2 / 2 sigma_e^2);
//  - attachment: the scatterers are fixed in L, so a pure in-plane translation of the probe
//    translates the speckle with it.
// The first-order values are also held within 0.03 of those recorded when the checks were
// written (before issue 45 changed any image byte): the bound on how far a new
// scatterer model may move them. The gCNR of lumen against vessel wall is printed (it is
// reported in docs/ultrasound.md, not bounded here beyond being a contrast at all).

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "phantoms/femoral_scene.h"
#include "sim/ultrasound/analytic_scene.h"
#include "sim/ultrasound/bmode_simulator.h"
#include "sim/ultrasound/phantom_scene.h"
#include "test_util.h"

namespace bifurc {
namespace {
// Its own namespace: the test files are compiled as unity builds (cmake/BifurcHelpers.cmake).
namespace speckle_statistics {

using testing::AllPhysicsOff;
using testing::TransverseImage;

// Recorded at ed6551b (the synthesizer before issue 45), with the frames and regions below:
// the anchor for later scatterer models (within 0.03 of these).
constexpr double kRecordedSnr = 1.9050;
constexpr double kRecordedNakagamiM = 0.9894;

// The seeds of the first-order and grain statistics.
constexpr int kFrames = 16;
constexpr uint64_t kFirstSeed = 101;

UltrasoundConfig SpeckleOnly() {
  UltrasoundConfig c = AllPhysicsOff();
  c.physics.speckle = c.physics.elevation = true;
  return c;
}

// The linear envelope (CV_32F, samples x lines) of one frame whose probe face centre is at
// (x, y) on the skin of `scene`, moved `depth_m` along the beam.
cv::Mat Envelope(const BModeSimulator& sim, const AcousticScene& scene, double x_m, double y_m,
                 double depth_m = 0) {
  BModeWorkspace ws;
  BModeFrame f;
  RenderOptions opt;
  opt.envelope = true;
  opt.mask = false;
  Eigen::Isometry3d X_LI = TransverseImage(sim.geometry(), x_m, y_m);
  X_LI.translation() += depth_m * X_LI.linear().col(1);
  sim.Render(scene, X_LI, 0, opt, &ws, &f);
  return f.envelope;
}

// Interior of the native grid, clear of the PSF's edge effects.
cv::Rect Interior(const ProbeGeometry& g) { return cv::Rect(12, 12, g.num_lines - 24, g.num_samples - 24); }

struct FirstOrder {
  double snr = 0, m = 0;
};

// Envelope SNR and the moment estimate of the Nakagami m, (E I)^2 / Var I with I = A^2, over
// the pooled samples of `frames`.
FirstOrder FirstOrderOf(const std::vector<cv::Mat>& frames) {
  double s1 = 0, s2 = 0, s4 = 0, n = 0;
  for (const cv::Mat& f : frames)
    for (int r = 0; r < f.rows; ++r)
      for (int c = 0; c < f.cols; ++c) {
        const double a = f.at<float>(r, c), i = a * a;
        s1 += a, s2 += i, s4 += i * i, n += 1;
      }
  const double mean = s1 / n, ei = s2 / n, ei2 = s4 / n;
  return {mean / std::sqrt(ei - mean * mean), ei * ei / (ei2 - ei * ei)};
}

// Normalised intensity autocovariance at lags 0..max_lag along rows (axial, dy = 1) or columns
// (lateral, dx = 1), each frame about its own mean, averaged over the frames.
std::vector<double> IntensityAutocovariance(const std::vector<cv::Mat>& frames, int dx, int dy, int max_lag) {
  std::vector<double> rho(max_lag + 1, 0.0);
  for (const cv::Mat& f : frames) {
    cv::Mat in = f.mul(f);
    cv::Scalar mu, sd;
    cv::meanStdDev(in, mu, sd);
    in -= mu[0];
    const double var = sd[0] * sd[0];
    for (int k = 0; k <= max_lag; ++k) {
      const cv::Mat a = in(cv::Rect(0, 0, in.cols - k * dx, in.rows - k * dy));
      const cv::Mat b = in(cv::Rect(k * dx, k * dy, in.cols - k * dx, in.rows - k * dy));
      rho[k] += cv::mean(a.mul(b))[0] / var / frames.size();
    }
  }
  return rho;
}

// Full width at half maximum (in lags) of a symmetric autocovariance given at lags 0, 1, ...:
// twice the lag of its first half crossing, by linear interpolation.
double WidthAtHalf(const std::vector<double>& rho) {
  for (size_t k = 1; k < rho.size(); ++k)
    if (rho[k] < 0.5 * rho[0]) return 2 * ((k - 1) + (rho[k - 1] - 0.5 * rho[0]) / (rho[k - 1] - rho[k]));
  return NAN;
}

// Pearson correlation of two equally sized CV_32F images.
double Correlation(const cv::Mat& a, const cv::Mat& b) {
  cv::Scalar ma, sa, mb, sb;
  cv::meanStdDev(a, ma, sa);
  cv::meanStdDev(b, mb, sb);
  return cv::mean((a - ma[0]).mul(b - mb[0]))[0] / (sa[0] * sb[0]);
}

// Reference speckle made without the synthesizer: independent circular Gaussian scatterers, one
// per native sample (the synthesizer's lattice is finer than its resolution cell, so its
// scatterer field on the native grid is near white), convolved with the same Gaussian PSF
// sampled on the native grid (axial: envelope times the carrier exp(i 2 k z); lateral: real).
// The estimators run on it give their own bias and spread at this sample size and grain.
std::vector<cv::Mat> ReferenceSpeckle(const ProbeGeometry& g, int frames) {
  std::mt19937_64 rng(20261222);
  auto gauss = [&rng]() {  // Box-Muller from 53-bit uniforms (no implementation-defined std distribution)
    const double u1 = (static_cast<double>(rng() >> 11) + 1) * 0x1p-53, u2 = static_cast<double>(rng() >> 11) * 0x1p-53;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
  };
  const double sa = g.axial_fwhm_m * kFwhmToSigma, sl = g.lateral_fwhm_m * kFwhmToSigma;
  const double two_k = 4 * M_PI / g.wavelength_m;
  const int ha = static_cast<int>(std::ceil(3 * sa / g.sample_spacing_m));
  const int hl = static_cast<int>(std::ceil(3 * sl / g.line_spacing_m));
  std::vector<std::complex<double>> ka;
  std::vector<double> kl;
  for (int d = -ha; d <= ha; ++d) {
    const double z = d * g.sample_spacing_m;
    ka.push_back(std::exp(-z * z / (2 * sa * sa)) * std::polar(1.0, two_k * z));
  }
  for (int d = -hl; d <= hl; ++d) {
    const double x = d * g.line_spacing_m;
    kl.push_back(std::exp(-x * x / (2 * sl * sl)));
  }
  const int nl = g.num_lines, ns = g.num_samples;
  std::vector<cv::Mat> out;
  for (int f = 0; f < frames; ++f) {
    std::vector<std::complex<double>> s(static_cast<size_t>(nl) * ns), t(s.size());
    for (auto& v : s) v = {gauss(), gauss()};
    for (int i = 0; i < nl; ++i)
      for (int j = 0; j < ns; ++j) {
        std::complex<double> acc = 0;
        for (int d = -ha; d <= ha; ++d)
          if (j - d >= 0 && j - d < ns) acc += ka[d + ha] * s[static_cast<size_t>(i) * ns + j - d];
        t[static_cast<size_t>(i) * ns + j] = acc;
      }
    cv::Mat env(ns, nl, CV_32F);
    for (int i = 0; i < nl; ++i)
      for (int j = 0; j < ns; ++j) {
        std::complex<double> acc = 0;
        for (int d = -hl; d <= hl; ++d)
          if (i - d >= 0 && i - d < nl) acc += kl[d + hl] * t[static_cast<size_t>(i - d) * ns + j];
        env.at<float>(j, i) = static_cast<float>(std::abs(acc));
      }
    out.push_back(env(Interior(g)).clone());
  }
  return out;
}

// kFrames frames of fully developed speckle, one per seed, interiors only.
std::vector<cv::Mat> SpeckleFrames(const ProbeConfig& probe) {
  const AnalyticScene muscle(Tissue::kMuscle);
  std::vector<cv::Mat> frames;
  for (int k = 0; k < kFrames; ++k) {
    const BModeSimulator sim(probe, SpeckleOnly(), kFirstSeed + k);
    frames.push_back(Envelope(sim, muscle, 0, 0)(Interior(sim.geometry())).clone());
  }
  return frames;
}

TEST(SpeckleStatistics, EnvelopeIsRayleighSnrAndNakagamiM) {
  // SNR 1.913 +- 0.07 and m = 1 +- 0.1 (the bounds), each within 0.03 of the recorded
  // value. The estimators' own bias at this sample size and grain: the same estimators on the
  // reference speckle (true circular Gaussian, same PSF) must come out within 0.01 of 1.913 and
  // 1, so that a model's departure is its own and not the estimator's.
  const ProbeConfig probe;
  const FirstOrder sim = FirstOrderOf(SpeckleFrames(probe));
  const FirstOrder ref = FirstOrderOf(ReferenceSpeckle(MakeProbeGeometry(probe), kFrames));
  const double rayleigh = std::sqrt(M_PI / (4 - M_PI));
  std::cout << "measured envelope SNR " << sim.snr << ", Nakagami m " << sim.m << "; reference speckle: SNR "
            << ref.snr << ", m " << ref.m << " (Rayleigh: " << rayleigh << ", 1)\n";
  EXPECT_NEAR(ref.snr, rayleigh, 0.01);
  EXPECT_NEAR(ref.m, 1.0, 0.01);
  EXPECT_NEAR(sim.snr, 1.91, 0.07);
  EXPECT_NEAR(sim.m, 1.0, 0.1);
  EXPECT_NEAR(sim.snr, kRecordedSnr, 0.03);
  EXPECT_NEAR(sim.m, kRecordedNakagamiM, 0.03);
}

TEST(SpeckleStatistics, GrainIsThePsfWidthAxiallyAndLaterally) {
  // Intensity autocovariance FWHM within 10 % of the PSF's amplitude FWHM, both directions; the
  // reference speckle checks the width measurement itself (within 3 %).
  const ProbeConfig probe;
  const ProbeGeometry g = MakeProbeGeometry(probe);
  const std::vector<cv::Mat> sim = SpeckleFrames(probe), ref = ReferenceSpeckle(g, 4);
  const double axial = WidthAtHalf(IntensityAutocovariance(sim, 0, 1, 8)) * g.sample_spacing_m;
  const double lateral = WidthAtHalf(IntensityAutocovariance(sim, 1, 0, 8)) * g.line_spacing_m;
  const double ref_axial = WidthAtHalf(IntensityAutocovariance(ref, 0, 1, 8)) * g.sample_spacing_m;
  const double ref_lateral = WidthAtHalf(IntensityAutocovariance(ref, 1, 0, 8)) * g.line_spacing_m;
  std::cout << "measured speckle grain (intensity autocovariance FWHM): axial " << axial * 1e3 << " mm, lateral "
            << lateral * 1e3 << " mm; reference " << ref_axial * 1e3 << ", " << ref_lateral * 1e3 << " mm; PSF "
            << g.axial_fwhm_m * 1e3 << ", " << g.lateral_fwhm_m * 1e3 << " mm\n";
  EXPECT_NEAR(ref_axial, g.axial_fwhm_m, 0.03 * g.axial_fwhm_m);
  EXPECT_NEAR(ref_lateral, g.lateral_fwhm_m, 0.03 * g.lateral_fwhm_m);
  EXPECT_NEAR(axial, g.axial_fwhm_m, 0.1 * g.axial_fwhm_m);
  EXPECT_NEAR(lateral, g.lateral_fwhm_m, 0.1 * g.lateral_fwhm_m);
}

TEST(SpeckleStatistics, ElevationalDecorrelationFollowsTheSliceProfile) {
  // Intensity correlation of frames Delta apart along the sweep, averaged over 8 seeds: within
  // 10 % of exp(-Delta^2 / 2 sigma_e^2) where that is >= 0.1, and the distance at which it
  // falls to 1/2 within 10 % of sigma_e sqrt(2 ln 2) (half the slice FWHM).
  const ProbeConfig probe;
  const ProbeGeometry g = MakeProbeGeometry(probe);
  const AnalyticScene muscle(Tissue::kMuscle);
  const double sigma = g.elevation_fwhm_m * kFwhmToSigma;
  const std::vector<double> deltas{0.2e-3, 0.4e-3, 0.6e-3, 0.8e-3, 1.0e-3, 1.2e-3, 1.4e-3};
  std::vector<double> corr(deltas.size(), 0.0);
  const int seeds = 8;
  for (int s = 0; s < seeds; ++s) {
    const BModeSimulator sim(probe, SpeckleOnly(), 300 + s);
    // A start off the elevation lattice nodes, and another per seed.
    const double y0 = 0.137e-3 + 0.071e-3 * s;
    const cv::Mat a = Envelope(sim, muscle, 0, y0)(Interior(g));
    const cv::Mat ia = a.mul(a);
    for (size_t k = 0; k < deltas.size(); ++k) {
      const cv::Mat b = Envelope(sim, muscle, 0, y0 + deltas[k])(Interior(g));
      corr[k] += Correlation(ia, b.mul(b)) / seeds;
    }
  }
  double half = NAN;
  for (size_t k = 0; k < deltas.size(); ++k) {
    const double expected = std::exp(-deltas[k] * deltas[k] / (2 * sigma * sigma));
    std::cout << "measured elevational correlation at " << deltas[k] * 1e3 << " mm: " << corr[k] << " (slice profile "
              << expected << ")\n";
    if (expected >= 0.1) {
      EXPECT_NEAR(corr[k], expected, 0.1 * expected) << "Delta " << deltas[k];
    }
    if (std::isnan(half) && k > 0 && corr[k] < 0.5)
      half = deltas[k - 1] + (corr[k - 1] - 0.5) / (corr[k - 1] - corr[k]) * (deltas[k] - deltas[k - 1]);
  }
  const double expected_half = sigma * std::sqrt(2 * std::log(2.0));
  std::cout << "measured elevational half-correlation distance " << half * 1e3 << " mm (slice profile "
            << expected_half * 1e3 << " mm)\n";
  EXPECT_NEAR(half, expected_half, 0.1 * expected_half);
}

TEST(SpeckleStatistics, InPlaneProbeTranslationTranslatesTheSpeckle) {
  // The probe moved by whole native lines laterally and whole samples along the beam, in the
  // default geometry (lines 0.148 mm apart, off the 0.1 mm scatterer lattice): the speckle moves
  // with it (correlation of the overlap > 0.99), while the same pixels without the shift are
  // unrelated (|corr| < 0.1): the pattern belongs to the tissue, not to the probe.
  const ProbeConfig probe;
  const ProbeGeometry g = MakeProbeGeometry(probe);
  const AnalyticScene muscle(Tissue::kMuscle);
  const BModeSimulator sim(probe, SpeckleOnly(), 9);
  const double x0 = 0.031e-3, y0 = 0.3e-3;
  const cv::Mat a = Envelope(sim, muscle, x0, y0);
  const int margin = 16;
  for (const auto& [di, dj] : std::vector<std::pair<int, int>>{{7, 0}, {0, 11}, {-5, 23}, {19, -9}}) {
    const cv::Mat b = Envelope(sim, muscle, x0 + di * g.line_spacing_m, y0, dj * g.sample_spacing_m);
    // b's sample (j, i) is at a's (j + dj, i + di).
    const int w = g.num_lines - 2 * margin - std::abs(di), h = g.num_samples - 2 * margin - std::abs(dj);
    const cv::Rect in_b(margin + std::max(0, -di), margin + std::max(0, -dj), w, h);
    const cv::Rect in_a = in_b + cv::Point(di, dj);
    const double moved = Correlation(a(in_a), b(in_b)), fixed = Correlation(a(in_b), b(in_b));
    std::cout << "measured speckle after a probe shift of " << di << " lines, " << dj
              << " samples: correlation " << moved << " with the tissue, " << fixed << " with the probe\n";
    EXPECT_GT(moved, 0.99) << di << ", " << dj;
    EXPECT_LT(std::abs(fixed), 0.1) << di << ", " << dj;
  }
}

// gCNR = 1 - overlap of the normalised 256-bin grey-level histograms of two regions.
double Gcnr(const std::vector<double>& a, const std::vector<double>& b) {
  double na = 0, nb = 0, overlap = 0;
  for (int v = 0; v < 256; ++v) na += a[v], nb += b[v];
  for (int v = 0; v < 256; ++v) overlap += std::min(a[v] / na, b[v] / nb);
  return 1 - overlap;
}

TEST(SpeckleStatistics, LumenAgainstVesselWallGcnr) {
  // gCNR = 1 - overlap of the 8-bit native grey-level histograms of the lumen (more than 0.5 mm
  // inside it) and of the wall ring, all physics and realism on, 4 seeds: printed for
  // docs/ultrasound.md; the wall must stand out (gCNR > 0.5).
  const ProbeConfig probe;
  const ProbeGeometry g = MakeProbeGeometry(probe);
  const double r = 0.004, wall = 0.0006, depth = 0.02;
  AnalyticScene scene(Tissue::kGel);
  scene.AddLayerBelow(0, Tissue::kSkin).AddLayerBelow(0.0015, Tissue::kFat).AddLayerBelow(0.005, Tissue::kMuscle);
  scene.AddVessel({0, 0, -depth}, {0, 1, 0}, r, wall, 1);
  std::vector<double> lumen(256, 0.0), ring(256, 0.0);
  double n_lumen = 0, n_ring = 0;
  for (uint64_t seed = 21; seed < 25; ++seed) {
    const BModeSimulator sim(probe, UltrasoundConfig{}, seed);
    BModeWorkspace ws;
    BModeFrame f;
    RenderOptions opt;
    opt.mask = false;
    sim.Render(scene, TransverseImage(g, 0, 0), 0, opt, &ws, &f);
    const double xc = 0.5 * (g.out_width - 1) * g.pixel_x_m;
    for (int i = 0; i < g.num_lines; ++i)
      for (int j = 0; j < g.num_samples; ++j) {
        const double dist = std::hypot(g.LineX(i) - xc, g.SampleY(j) - depth);
        const int v = f.bmode_native.at<uint8_t>(j, i);
        if (dist < r - 0.5e-3) lumen[v] += 1, n_lumen += 1;
        if (dist >= r && dist <= r + wall) ring[v] += 1, n_ring += 1;
      }
  }
  const double gcnr = Gcnr(lumen, ring);
  std::cout << "measured gCNR lumen vs vessel wall, analytic vessel " << gcnr << " (" << n_lumen << " lumen, "
            << n_ring << " wall samples)\n";
  EXPECT_GT(gcnr, 0.5);
}

TEST(SpeckleStatistics, LumenAgainstVesselWallGcnrOnThePhantom) {
  // The same on the output images of the default human phantom (seed 3, every default key,
  // realism on) at 9 planes along its scan: lumen = mask pixels 2 px inside the lumen edge,
  // wall = the 0.6 mm ring outside it (the adapter's wall); printed for docs/ultrasound.md.
  const DrawnScene drawn = MakeFemoralScene(PhantomConfig{}, 3);
  const Phantom phantom = Phantom::Build(drawn.scene, PhantomConfig{}.mesh);
  const UltrasoundConfig us;
  const PhantomAcousticScene scene(phantom, us.vessel_wall_mm * 1e-3);
  const ProbeConfig probe;
  const BModeSimulator sim(probe, us, 3);
  const ProbeGeometry& g = sim.geometry();
  const double wall = us.vessel_wall_mm * 1e-3;
  const cv::Mat ring_kernel = cv::getStructuringElement(
      cv::MORPH_ELLIPSE, cv::Size(2 * static_cast<int>(std::lround(wall / g.pixel_x_m)) + 1,
                                  2 * static_cast<int>(std::lround(wall / g.pixel_y_m)) + 1));
  std::vector<double> lumen(256, 0.0), ring(256, 0.0);
  BModeWorkspace ws;
  for (int k = 0; k < 9; ++k) {
    const double y = drawn.scene.scan_y_min_m + (k + 0.5) / 9 * (drawn.scene.scan_y_max_m - drawn.scene.scan_y_min_m);
    BModeFrame f;
    sim.Render(scene, TransverseImage(g, 0, y), k, RenderOptions{}, &ws, &f);
    const cv::Mat vessel = (f.mask > 0) & (f.mask < 100);
    cv::Mat inner, outer;
    cv::erode(vessel, inner, cv::Mat(), cv::Point(-1, -1), 2);
    cv::dilate(vessel, outer, ring_kernel);
    const cv::Mat band = outer & ~vessel;
    for (int v = 0; v < f.bmode.rows; ++v)
      for (int u = 0; u < f.bmode.cols; ++u) {
        const int grey = f.bmode.at<uint8_t>(v, u);
        if (inner.at<uint8_t>(v, u)) lumen[grey] += 1;
        if (band.at<uint8_t>(v, u)) ring[grey] += 1;
      }
  }
  const double gcnr = Gcnr(lumen, ring);
  std::cout << "measured gCNR lumen vs vessel wall, default phantom " << gcnr << "\n";
  EXPECT_GT(gcnr, 0.5);
}

}  // namespace speckle_statistics
}  // namespace
}  // namespace bifurc
