// Physical checks of the B-mode synthesizer, each against a closed form with its
// tolerance stated here. Scenes are analytic (analytic_scene.h) so that the expected values
// follow from geometry and the tissue table alone.

#include "sim/ultrasound/bmode_simulator.h"

#include <gtest/gtest.h>

#include <random>

#include <cmath>
#include <cstring>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "sim/ultrasound/analytic_scene.h"
#include "test_util.h"

namespace bifurc {
namespace {

using testing::AllPhysicsOff;
using testing::GrayToDb;
using testing::LineAt;
using testing::SampleAt;
using testing::TransverseImage;

BModeFrame RenderOnce(const ProbeConfig& probe, const UltrasoundConfig& cfg, const AcousticScene& scene,
                      double y_m = 0, uint64_t seed = 7, bool mask = false) {
  BModeSimulator sim(probe, cfg, seed);
  BModeWorkspace ws;
  BModeFrame f;
  RenderOptions opt;
  opt.envelope = true;
  opt.mask = mask;
  sim.Render(scene, TransverseImage(sim.geometry(), 0, y_m), 0, opt, &ws, &f);
  return f;
}

// Mean and standard deviation of a CV_32F region.
void MeanStd(const cv::Mat& m, double* mean, double* sd) {
  cv::Scalar mu, s;
  cv::meanStdDev(m, mu, s);
  *mean = mu[0];
  *sd = s[0];
}

// Full width at half maximum of a 1-D profile around its maximum, by linear interpolation of
// the two half-maximum crossings, in samples.
double Fwhm(const std::vector<double>& p) {
  const size_t k = std::max_element(p.begin(), p.end()) - p.begin();
  const double half = p[k] / 2;
  size_t a = k, b = k;
  while (a > 0 && p[a] > half) --a;
  while (b + 1 < p.size() && p[b] > half) ++b;
  const double left = a + (half - p[a]) / (p[a + 1] - p[a]);
  const double right = (b - 1) + (p[b - 1] - half) / (p[b - 1] - p[b]);
  return right - left;
}

// Interior of the native grid, clear of the PSF's edge effects.
cv::Rect Interior(const ProbeGeometry& g) { return cv::Rect(12, 12, g.num_lines - 24, g.num_samples - 24); }

TEST(BModeSimulator, FullyDevelopedSpeckleIsRayleigh) {
  // Homogeneous muscle, speckle only: the envelope is Rayleigh, mean/std = sqrt(pi / (4 - pi))
  // = 1.913 (tolerance 5 %), and 20 log10 of it has std 5.57 dB (tolerance 5 %).
  ProbeConfig probe;
  UltrasoundConfig cfg = AllPhysicsOff();
  cfg.physics.speckle = cfg.physics.elevation = true;
  const AnalyticScene scene(Tissue::kMuscle);
  const BModeFrame f = RenderOnce(probe, cfg, scene);
  const cv::Mat env = f.envelope(Interior(MakeProbeGeometry(probe)));
  double mean, sd;
  MeanStd(env, &mean, &sd);
  const double snr = std::sqrt(M_PI / (4 - M_PI));
  std::cout << "measured speckle mean/std " << mean / sd << "\n";
  EXPECT_NEAR(mean / sd, snr, 0.05 * snr);
  cv::Mat db;
  cv::log(env, db);
  db *= 20 / std::log(10.0);
  double dmean, dsd;
  MeanStd(db, &dmean, &dsd);
  std::cout << "measured log-envelope std " << dsd << " dB\n";
  EXPECT_NEAR(dsd, 5.57, 0.05 * 5.57);
  // Speckle rms of muscle is the 0 dB reference (tolerance 10 %).
  EXPECT_NEAR(std::sqrt(cv::mean(env.mul(env))[0]), 1.0, 0.1);
}

TEST(BModeSimulator, PointTargetWidthsMatchConfiguredResolution) {
  // A point reflector in water images as the PSF: axial FWHM = cycles * lambda / 2 and lateral
  // FWHM = lambda * F# (tolerance 15 %). A fine native grid keeps the interpolation error small.
  ProbeConfig probe;
  probe.num_scanlines = 512;
  probe.aperture_width_mm = 19.2;
  probe.samples_per_line = 2048;
  probe.depth_mm = 40;
  const UltrasoundConfig cfg = AllPhysicsOff();
  AnalyticScene scene(Tissue::kWater);
  scene.AddPointTarget({0.0003, 0, -0.02}, 1.0);
  const BModeFrame f = RenderOnce(probe, cfg, scene);
  cv::Point peak;
  double vmax;
  cv::minMaxLoc(f.envelope, nullptr, &vmax, nullptr, &peak);
  const ProbeGeometry g = MakeProbeGeometry(probe);
  EXPECT_NEAR(peak.y, SampleAt(g, 0.02), 2);
  EXPECT_NEAR(peak.x, LineAt(g, 0.0003), 2);
  std::vector<double> axial, lateral;
  for (int j = 0; j < g.num_samples; ++j) axial.push_back(f.envelope.at<float>(j, peak.x));
  for (int i = 0; i < g.num_lines; ++i) lateral.push_back(f.envelope.at<float>(peak.y, i));
  const double lambda = 1540.0 / 5e6;
  std::cout << "measured axial FWHM " << Fwhm(axial) * g.sample_spacing_m * 1e3 << " mm, lateral "
            << Fwhm(lateral) * g.line_spacing_m * 1e3 << " mm, peak " << 20 * std::log10(vmax) << " dB\n";
  EXPECT_NEAR(Fwhm(axial) * g.sample_spacing_m, 2 * lambda / 2, 0.15 * lambda);
  EXPECT_NEAR(Fwhm(lateral) * g.line_spacing_m, 1.5 * lambda, 0.15 * 1.5 * lambda);
  // Its peak is the configured specular level (interface_gain_db, tolerance 1 dB).
  EXPECT_NEAR(20 * std::log10(vmax), cfg.interface_gain_db, 1.0);
}

// Least-squares slope of the row means of the native image (dB per cm of depth) between
// depths d0 and d1 (m).
double DbSlopePerCm(const BModeFrame& f, const ProbeGeometry& g, const UltrasoundConfig& cfg,
                    double d0, double d1) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int j = SampleAt(g, d0); j <= SampleAt(g, d1); ++j) {
    const double x = g.SampleY(j) * 100;
    const double y = GrayToDb(cfg, cv::mean(f.bmode_native.row(j))[0]);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(BModeSimulator, WithoutTgcBrightnessFallsAtTwoWayAttenuation) {
  // Muscle under gel, TGC off: mean brightness falls at 2 * a * f dB/cm (tolerance 10 %).
  ProbeConfig probe;
  UltrasoundConfig cfg = AllPhysicsOff();
  cfg.physics.speckle = cfg.physics.elevation = cfg.physics.attenuation = true;
  cfg.physics.interface_echoes = cfg.physics.transmission_loss = true;
  cfg.dynamic_range_db = 120;  // nothing clips
  AnalyticScene scene(Tissue::kGel);
  scene.AddLayerBelow(0, Tissue::kMuscle);
  const ProbeGeometry g = MakeProbeGeometry(probe);
  const double expected = -2 * cfg.materials.muscle.attenuation_db_cm_mhz * probe.center_frequency_mhz;
  const double slope = DbSlopePerCm(RenderOnce(probe, cfg, scene), g, cfg, 0.005, 0.045);
  std::cout << "measured slope " << slope << " dB/cm (expected " << expected << ")\n";
  EXPECT_NEAR(slope, expected, 0.1 * std::abs(expected));
  // TGC at the same slope flattens it (tolerance 1 dB/cm).
  cfg.physics.tgc = true;
  cfg.tgc_db_per_cm = -expected;
  EXPECT_NEAR(DbSlopePerCm(RenderOnce(probe, cfg, scene), g, cfg, 0.005, 0.045), 0, 1.0);
}

// Skin, fat, muscle and one vessel (lumen radius 4 mm, wall 0.6 mm) along y_L at `depth`.
AnalyticScene VesselScene(double depth_m, double x_m = 0) {
  AnalyticScene s(Tissue::kGel);
  s.AddLayerBelow(0, Tissue::kSkin).AddLayerBelow(0.0015, Tissue::kFat).AddLayerBelow(0.005, Tissue::kMuscle);
  s.AddVessel({x_m, 0, -depth_m}, {0, 1, 0}, 0.004, 0.0006, 1);
  return s;
}

// Mean dB of output pixels selected by `sel` (CV_8U).
double MeanDb(const UltrasoundConfig& cfg, const cv::Mat& bmode, const cv::Mat& sel) {
  return GrayToDb(cfg, cv::mean(bmode, sel)[0]);
}

// Output-grid pixels with lateral position |x - x0| <= half_w and depth in [d0, d1] (m).
cv::Mat Box(const ProbeGeometry& g, double x0, double half_w, double d0, double d1) {
  cv::Mat sel = cv::Mat::zeros(g.out_height, g.out_width, CV_8UC1);
  const double xc = 0.5 * (g.out_width - 1) * g.pixel_x_m;
  for (int v = 0; v < g.out_height; ++v)
    for (int u = 0; u < g.out_width; ++u) {
      const double x = u * g.pixel_x_m - xc, d = v * g.pixel_y_m;
      if (std::abs(x - x0) <= half_w && d >= d0 && d <= d1) sel.at<uint8_t>(v, u) = 255;
    }
  return sel;
}

TEST(BModeSimulator, LumenIsAtLeast20DbBelowSurroundingTissue) {
  // All physics on. Lumen (mask pixels 1 mm inside the wall) vs muscle beside it at the same
  // depths: at least 20 dB darker.
  ProbeConfig probe;
  UltrasoundConfig cfg;
  const AnalyticScene scene = VesselScene(0.02);
  const BModeFrame f = RenderOnce(probe, cfg, scene, 0, 7, true);
  const ProbeGeometry g = MakeProbeGeometry(probe);
  cv::Mat lumen = (f.mask == 1);
  cv::erode(lumen, lumen, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(13, 11)));
  ASSERT_GT(cv::countNonZero(lumen), 300);
  cv::Mat beside = Box(g, 9e-3, 2e-3, 0.017, 0.023) | Box(g, -9e-3, 2e-3, 0.017, 0.023);
  std::cout << "measured lumen contrast " << MeanDb(cfg, f.bmode, beside) - MeanDb(cfg, f.bmode, lumen) << " dB\n";
  EXPECT_GE(MeanDb(cfg, f.bmode, beside) - MeanDb(cfg, f.bmode, lumen), 20.0);
}

TEST(BModeSimulator, DarkLumenLiesOnTheMaskVesselPixels) {
  // The image and the mask agree: the dark region around the vessel (smoothed image below the
  // midpoint between lumen and tissue levels) overlaps the mask's vessel pixels with Dice >=
  // 0.85, and its centroid is within 0.3 mm of the mask's. The vessel is off-centre so that a
  // flipped or shifted lateral axis fails.
  ProbeConfig probe;
  UltrasoundConfig cfg;
  const double xv = 4e-3, dv = 0.022;
  const AnalyticScene scene = VesselScene(dv, xv);
  const BModeFrame f = RenderOnce(probe, cfg, scene, 0, 11, true);
  const ProbeGeometry g = MakeProbeGeometry(probe);
  cv::Mat db;
  f.bmode.convertTo(db, CV_32F);
  cv::GaussianBlur(db, db, cv::Size(0, 0), 2.0);
  const cv::Mat vessel = (f.mask == 1);
  const cv::Mat roi = Box(g, xv, 8e-3, dv - 8e-3, dv + 8e-3);
  const cv::Mat tissue = roi & ~Box(g, xv, 5.5e-3, dv - 5.5e-3, dv + 5.5e-3);
  const double thr = 0.5 * (cv::mean(db, vessel)[0] + cv::mean(db, tissue)[0]);
  const cv::Mat dark = (db < thr) & roi;
  const double inter = cv::countNonZero(dark & vessel);
  const double dice = 2 * inter / (cv::countNonZero(dark) + cv::countNonZero(vessel));
  std::cout << "measured dice " << dice << "\n";
  EXPECT_GE(dice, 0.85);
  const cv::Moments md = cv::moments(dark, true), mv = cv::moments(vessel, true);
  EXPECT_NEAR(md.m10 / md.m00 * g.pixel_x_m, mv.m10 / mv.m00 * g.pixel_x_m, 0.3e-3);
  EXPECT_NEAR(md.m01 / md.m00 * g.pixel_y_m, mv.m01 / mv.m00 * g.pixel_y_m, 0.3e-3);
  // And the mask itself is the analytic disc: centre where the scene put it.
  EXPECT_NEAR(mv.m10 / mv.m00 * g.pixel_x_m - 0.5 * (g.out_width - 1) * g.pixel_x_m, xv, 0.1e-3);
  EXPECT_NEAR(mv.m01 / mv.m00 * g.pixel_y_m, dv, 0.1e-3);
}

TEST(BModeSimulator, BehindBoneIsTheNoiseFloor) {
  // Bone (radius 5 mm, 15 mm deep) in muscle, all physics on but TGC: below it the envelope is
  // receiver noise alone, whose mean is noise_rms * sqrt(pi) / 2 (tolerance 10 %); the bone's
  // back surface does not show (one bright line); muscle beside it is >= 20 dB brighter.
  ProbeConfig probe;
  UltrasoundConfig cfg;
  cfg.realism.enabled = false;  // base physics against its closed form (realism: realism_test.cc)
  cfg.physics.tgc = false;
  AnalyticScene scene(Tissue::kGel);
  scene.AddLayerBelow(0, Tissue::kMuscle).AddCylinder({0, 0, -0.015}, {0, 1, 0}, 0.005, Tissue::kBone);
  const BModeFrame f = RenderOnce(probe, cfg, scene);
  const ProbeGeometry g = MakeProbeGeometry(probe);
  const int i0 = LineAt(g, -2e-3), i1 = LineAt(g, 2e-3);
  const cv::Mat behind = f.envelope(cv::Range(SampleAt(g, 0.025), SampleAt(g, 0.045)), cv::Range(i0, i1));
  const double noise_mean = std::pow(10.0, cfg.noise_db / 20) * std::sqrt(M_PI) / 2;
  std::cout << "measured behind-bone/noise " << cv::mean(behind)[0] / noise_mean << "\n";
  EXPECT_NEAR(cv::mean(behind)[0], noise_mean, 0.1 * noise_mean);
  const cv::Mat back = f.envelope(cv::Range(SampleAt(g, 0.0195), SampleAt(g, 0.0205)), cv::Range(i0, i1));
  EXPECT_LT(cv::mean(back)[0], 1.5 * noise_mean);
  double front_max;
  cv::minMaxLoc(f.envelope(cv::Range(SampleAt(g, 0.009), SampleAt(g, 0.011)), cv::Range(i0, i1)), nullptr,
                &front_max);
  EXPECT_GT(20 * std::log10(front_max / noise_mean), 60.0);
  const int k0 = LineAt(g, 10e-3), k1 = LineAt(g, 14e-3);
  const cv::Mat beside = f.envelope(cv::Range(SampleAt(g, 0.025), SampleAt(g, 0.035)), cv::Range(k0, k1));
  EXPECT_GT(20 * std::log10(cv::mean(beside)[0] / noise_mean), 20.0);
}

TEST(BModeSimulator, TissueBehindAVesselIsBrighter) {
  // Posterior enhancement: muscle behind the lumen is brighter than beside it, by the
  // attenuation the blood saves minus the wall's and the four interface transmissions (closed
  // form averaged over the lines measured; tolerance 25 %).
  ProbeConfig probe;
  UltrasoundConfig cfg;
  cfg.realism.enabled = false;  // base physics against its closed form (realism: realism_test.cc)
  AnalyticScene scene(Tissue::kGel);
  const double r = 0.004, w = 0.0006, depth = 0.015;
  scene.AddLayerBelow(0, Tissue::kMuscle).AddVessel({0, 0, -depth}, {0, 1, 0}, r, w, 1);
  const BModeFrame f = RenderOnce(probe, cfg, scene, 0, 5, true);
  const ProbeGeometry g = MakeProbeGeometry(probe);
  const double hw = 1.5e-3, d0 = 0.023, d1 = 0.035;
  const double behind = MeanDb(cfg, f.bmode, Box(g, 0, hw, d0, d1));
  const double beside = 0.5 * (MeanDb(cfg, f.bmode, Box(g, 10e-3, hw, d0, d1)) +
                               MeanDb(cfg, f.bmode, Box(g, -10e-3, hw, d0, d1)));
  const auto& m = cfg.materials;
  const double f_mhz = probe.center_frequency_mhz;
  auto refl = [](double z1, double z2) { return std::pow((z2 - z1) / (z2 + z1), 2); };
  const double t_db = 20 * std::log10(std::pow(1 - refl(m.muscle.impedance_mrayl, m.vessel_wall.impedance_mrayl), 2) *
                                      std::pow(1 - refl(m.vessel_wall.impedance_mrayl, m.blood.impedance_mrayl), 2));
  double expected = 0;
  const int n = 101;
  for (int k = 0; k < n; ++k) {
    const double x = -hw + 2 * hw * k / (n - 1);
    const double chord_b = 2 * std::sqrt(r * r - x * x) * 100;
    const double chord_w = 2 * std::sqrt((r + w) * (r + w) - x * x) * 100 - chord_b;
    expected += 2 * f_mhz * ((m.muscle.attenuation_db_cm_mhz - m.blood.attenuation_db_cm_mhz) * chord_b -
                             (m.vessel_wall.attenuation_db_cm_mhz - m.muscle.attenuation_db_cm_mhz) * chord_w) +
                t_db;
  }
  expected /= n;
  std::cout << "measured enhancement " << behind - beside << " dB (expected " << expected << ")\n";
  EXPECT_GT(behind - beside, 0);
  EXPECT_NEAR(behind - beside, expected, 0.25 * expected);
}

TEST(BModeSimulator, SpeckleDecorrelatesWithElevationAsSliceThicknessPredicts) {
  // Two planes Delta apart share scatterers weighted by the slice profile: the intensity
  // correlation is exp(-Delta^2 / (2 sigma^2)), sigma = slice FWHM / 2.355 (tolerance 0.05).
  ProbeConfig probe;
  UltrasoundConfig cfg = AllPhysicsOff();
  cfg.physics.speckle = cfg.physics.elevation = true;
  const AnalyticScene scene(Tissue::kMuscle);
  const ProbeGeometry g = MakeProbeGeometry(probe);
  const double sigma = 0.308e-3 * 20 / 4 * kFwhmToSigma;
  auto intensity = [&](double y, bool elevation) {
    UltrasoundConfig c = cfg;
    c.physics.elevation = elevation;
    const BModeFrame f = RenderOnce(probe, c, scene, y);
    cv::Mat e = f.envelope(Interior(g)).clone();
    return cv::Mat(e.mul(e));
  };
  auto corr = [](const cv::Mat& a, const cv::Mat& b) {
    double ma, sa, mb, sb;
    MeanStd(a, &ma, &sa);
    MeanStd(b, &mb, &sb);
    return (cv::mean((a - ma).mul(b - mb))[0]) / (sa * sb);
  };
  const cv::Mat i0 = intensity(0, true);
  for (double delta : {0.25e-3, 0.5e-3, 1.0e-3, 1.5e-3, 2.5e-3}) {
    const double expected = std::exp(-delta * delta / (2 * sigma * sigma));
    const double measured = corr(i0, intensity(delta, true));
    std::cout << "measured correlation at " << delta * 1e3 << " mm: " << measured << " (expected " << expected << ")\n";
    EXPECT_NEAR(measured, expected, 0.05) << "delta " << delta;
  }
  // Without slice thickness, half a millimetre is a new speckle pattern.
  EXPECT_LT(std::abs(corr(intensity(0, false), intensity(0.5e-3, false))), 0.05);
}

TEST(BModeSimulator, WallsBrightWhereNormalFacesTheBeamFaintAtTheSides) {
  // Interface echoes only: the anterior and posterior walls (normal along the beam) are bright;
  // a scanline grazing the wall at 73 deg incidence returns >= 15 dB less (the specular lobe
  // exp(-theta^2 / 2 sigma^2) with sigma 30 deg predicts -24 dB).
  ProbeConfig probe;
  UltrasoundConfig cfg = AllPhysicsOff();
  cfg.physics.interface_echoes = cfg.physics.transmission_loss = true;
  AnalyticScene scene(Tissue::kMuscle);
  scene.AddVessel({0, 0, -0.015}, {0, 1, 0}, 0.004, 0.0006, 1);
  const BModeFrame f = RenderOnce(probe, cfg, scene);
  const ProbeGeometry g = MakeProbeGeometry(probe);
  auto line_max = [&](int i, double d0, double d1) {
    double v;
    cv::minMaxLoc(f.envelope(cv::Range(SampleAt(g, d0), SampleAt(g, d1)), cv::Range(i, i + 1)), nullptr, &v);
    return v;
  };
  const int centre = LineAt(g, 0);
  const double anterior = line_max(centre, 0.009, 0.0125), posterior = line_max(centre, 0.0175, 0.021);
  EXPECT_NEAR(20 * std::log10(posterior / anterior), 0, 3.0);
  const double grazing = line_max(LineAt(g, 4.4e-3), 0.005, 0.025);
  std::cout << "measured posterior/anterior " << 20 * std::log10(posterior / anterior) << " dB, grazing "
            << 20 * std::log10(grazing / anterior) << " dB\n";
  EXPECT_LT(20 * std::log10(grazing / anterior), -15.0);
}

TEST(BModeSimulator, SpeckleIsFixedInTheTissue) {
  // Scatterers live in L: with scanlines on the 0.1 mm scatterer lattice, moving the probe
  // laterally by m lattice cells shifts the speckle by exactly m scanlines (correlation of the
  // overlapping columns > 0.999), while a new seed gives an unrelated pattern (|corr| < 0.05).
  ProbeConfig probe;
  probe.aperture_width_mm = 25.6;  // 256 lines, 0.1 mm apart
  UltrasoundConfig cfg = AllPhysicsOff();
  cfg.physics.speckle = cfg.physics.elevation = true;
  const AnalyticScene scene(Tissue::kMuscle);
  auto render = [&](double x, uint64_t seed) {
    BModeSimulator sim(probe, cfg, seed);
    BModeWorkspace ws;
    BModeFrame f;
    RenderOptions opt;
    opt.envelope = true;
    opt.mask = false;
    sim.Render(scene, TransverseImage(sim.geometry(), x, 0.3e-3), 0, opt, &ws, &f);
    return f.envelope;
  };
  auto corr = [](const cv::Mat& a, const cv::Mat& b) {
    double ma, sa, mb, sb;
    MeanStd(a, &ma, &sa);
    MeanStd(b, &mb, &sb);
    return cv::mean((a - ma).mul(b - mb))[0] / (sa * sb);
  };
  const int m = 20;
  const double x0 = 0.025e-3;  // a quarter cell off the lattice nodes
  const cv::Mat a = render(x0, 9), b = render(x0 + m * 0.1e-3, 9), c = render(x0, 10);
  const cv::Range rows(20, a.rows - 20), cols(20, a.cols - 20 - m), shifted(20 + m, a.cols - 20);
  EXPECT_GT(corr(a(rows, shifted), b(rows, cols)), 0.999);
  EXPECT_LT(std::abs(corr(a(rows, cols), c(rows, cols))), 0.05);
}

TEST(BModeSimulator, ScatterersAreCircularUnitPowerAndSeeded) {
  // Over 200k lattice nodes: E[re^2] = E[im^2] = 1/2, E[re im] = 0, E[re] = 0 (tolerance 0.01);
  // the same node is the same number for the same seed and another for another seed.
  const BModeSimulator a(ProbeConfig{}, UltrasoundConfig{}, 5), b(ProbeConfig{}, UltrasoundConfig{}, 6);
  double rr = 0, ii = 0, ri = 0, r = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const std::complex<float> v = a.ScattererAt(k % 97 - 40, k / 9700 - 10, (k / 97) % 100);
    rr += v.real() * v.real(), ii += v.imag() * v.imag(), ri += v.real() * v.imag(), r += v.real();
  }
  EXPECT_NEAR(rr / n, 0.5, 0.01);
  EXPECT_NEAR(ii / n, 0.5, 0.01);
  EXPECT_NEAR(ri / n, 0.0, 0.01);
  EXPECT_NEAR(r / n, 0.0, 0.01);
  EXPECT_EQ(a.ScattererAt(3, -7, 11), BModeSimulator(ProbeConfig{}, UltrasoundConfig{}, 5).ScattererAt(3, -7, 11));
  EXPECT_NE(a.ScattererAt(3, -7, 11), b.ScattererAt(3, -7, 11));
}

TEST(BModeSimulator, LostContactIsATotalShadow) {
  // The probe 2 mm above the skin in air: one bright line at the air/muscle boundary at most,
  // and from 4 mm down only receiver noise (mean noise_rms sqrt(pi) / 2 times the TGC gain,
  // tolerance 10 %).
  ProbeConfig probe;
  UltrasoundConfig cfg;
  cfg.realism.enabled = false;  // base physics against its closed form (realism: realism_test.cc)
  AnalyticScene scene(Tissue::kAir);
  scene.AddLayerBelow(0, Tissue::kMuscle);
  BModeSimulator sim(probe, cfg, 2);
  BModeWorkspace ws;
  BModeFrame f;
  RenderOptions opt;
  opt.envelope = true;
  Eigen::Isometry3d X_LI = TransverseImage(sim.geometry(), 0, 0);
  X_LI.translation().z() += 2e-3;
  sim.Render(scene, X_LI, 0, opt, &ws, &f);
  const ProbeGeometry& g = sim.geometry();
  double ratio = 0;
  int n = 0;
  for (int j = SampleAt(g, 4e-3); j < g.num_samples; ++j, ++n) {
    const double gain_db = cfg.gain_db + cfg.tgc_db_per_cm * g.SampleY(j) * 100;
    const double noise_mean = std::pow(10.0, (cfg.noise_db + gain_db) / 20) * std::sqrt(M_PI) / 2;
    ratio += cv::mean(f.envelope.row(j))[0] / noise_mean;
  }
  EXPECT_NEAR(ratio / n, 1.0, 0.1);
}

TEST(BModeSimulator, SameSeedAndPoseGiveTheSameBytes) {
  ProbeConfig probe;
  UltrasoundConfig cfg;
  const AnalyticScene scene = VesselScene(0.02);
  const BModeFrame a = RenderOnce(probe, cfg, scene, 0.001, 3, true);
  const BModeFrame b = RenderOnce(probe, cfg, scene, 0.001, 3, true);
  const BModeFrame c = RenderOnce(probe, cfg, scene, 0.001, 4, true);
  ASSERT_EQ(a.bmode.size(), b.bmode.size());
  EXPECT_EQ(0, std::memcmp(a.bmode.data, b.bmode.data, a.bmode.total()));
  EXPECT_EQ(0, std::memcmp(a.bmode_native.data, b.bmode_native.data, a.bmode_native.total()));
  EXPECT_EQ(0, std::memcmp(a.envelope.data, b.envelope.data, a.envelope.total() * sizeof(float)));
  EXPECT_GT(cv::norm(a.bmode, c.bmode, cv::NORM_L1), 0);  // another seed, another speckle
  EXPECT_EQ(cv::norm(a.mask, c.mask, cv::NORM_L1), 0);    // but the same anatomy
}

// A workspace keeps the realism texture and the speckle's column hashes of its last lines for
// the next frame (a straight sweep images the same x_L, z_L again): reused after other poses and
// another simulator, it must give the bytes of a fresh workspace, and the texture must be on
// (or this checks nothing new).
TEST(BModeSimulator, AReusedWorkspaceGivesTheBytesOfAFreshOne) {
  ProbeConfig probe;
  UltrasoundConfig cfg;
  ASSERT_TRUE(cfg.realism.enabled);
  ASSERT_GT(cfg.realism.artefacts.muscle_fibre_db, 0);
  const AnalyticScene scene = VesselScene(0.02);
  const BModeSimulator sim(probe, cfg, 7);
  UltrasoundConfig other_cfg = cfg;
  other_cfg.realism.artefacts.fat_septa_db *= 2;
  const BModeSimulator other(probe, other_cfg, 8);
  auto render = [&](const BModeSimulator& s, double x_m, double y_m, BModeWorkspace* ws) {
    BModeFrame f;
    s.Render(scene, TransverseImage(s.geometry(), x_m, y_m), 3, RenderOptions{}, ws, &f);
    return f.bmode_native.clone();
  };
  BModeWorkspace fresh1, fresh2, fresh3, reused;
  const cv::Mat a = render(sim, 0, 0.001, &fresh1);
  const cv::Mat b = render(sim, 0, 0.004, &fresh2);     // same x_L, z_L on every line as a
  const cv::Mat c = render(sim, 0.003, 0.001, &fresh3);  // shifted laterally
  EXPECT_EQ(0, cv::norm(render(sim, 0, 0.001, &reused), a, cv::NORM_INF));
  EXPECT_EQ(0, cv::norm(render(sim, 0, 0.004, &reused), b, cv::NORM_INF));  // texture reused
  EXPECT_EQ(0, cv::norm(render(other, 0, 0.004, &reused), render(other, 0, 0.004, &fresh1), cv::NORM_INF));
  EXPECT_EQ(0, cv::norm(render(sim, 0.003, 0.001, &reused), c, cv::NORM_INF));
  EXPECT_EQ(0, cv::norm(render(sim, 0, 0.001, &reused), a, cv::NORM_INF));
  EXPECT_GT(cv::norm(a, b, cv::NORM_L1), 0);  // another elevation, another speckle
}

// The realism texture of a run of samples (TextureFactors, vectorised) is TextureAt's, sample by
// sample, to the bit: every textured tissue and one that is not, lines in every direction,
// negative and far coordinates, and a start inside the line.
TEST(BModeSimulator, TextureFactorsAreTextureAtBitForBit) {
  ProbeConfig probe;
  UltrasoundConfig cfg;
  ASSERT_TRUE(cfg.realism.enabled);
  const BModeSimulator sim(probe, cfg, 11);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-0.2, 0.2), step(-2e-4, 2e-4);
  int compared = 0;
  for (const Tissue t : {Tissue::kMuscle, Tissue::kFat, Tissue::kNerve, Tissue::kBlood}) {
    for (int line = 0; line < 40; ++line) {
      const double x0 = pos(rng), z0 = pos(rng), dx = line % 4 == 0 ? 0.0 : step(rng), dz = step(rng);
      const int j0 = line % 3 == 0 ? 0 : 37, j1 = 600;
      std::vector<float> batch(j1, -1.f);
      sim.TextureFactors(static_cast<int>(t), x0, dx, z0, dz, batch.data(), j0, j1);
      for (int j = 0; j < j1; ++j) {
        if (j < j0) {
          EXPECT_EQ(batch[j], -1.f);  // outside the run: untouched
          continue;
        }
        const float one = sim.TextureAt(static_cast<int>(t), x0 + j * dx, z0 + j * dz);
        ASSERT_EQ(0, std::memcmp(&batch[j], &one, sizeof(float)))
            << "tissue " << static_cast<int>(t) << " line " << line << " sample " << j << ": " << batch[j] << " vs " << one;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 4 * 40 * 500);
}

}  // namespace
}  // namespace bifurc
