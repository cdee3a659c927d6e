// Realism closed forms: the cardiac waveform, the strip-load stress against a
// numerical integral of Flamant's line load, the vein tube law, and the edge (refraction)
// shadow beside a steep vessel wall in an analytic scene.

#include "sim/ultrasound/realism.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/ultrasound/analytic_scene.h"
#include "sim/ultrasound/bmode_simulator.h"
#include "test_util.h"

namespace bifurc {
namespace {

TEST(CardiacWaveformTest, PeriodicPulseInUnitRange) {
  const double s = 0.35;
  EXPECT_DOUBLE_EQ(CardiacWaveform(0, s), 0);
  EXPECT_NEAR(CardiacWaveform(s / 2, s), 1, 1e-12);
  EXPECT_DOUBLE_EQ(CardiacWaveform(0.5, s), 0);  // diastole
  for (double p = -2; p < 3; p += 0.013) {
    const double w = CardiacWaveform(p, s);
    EXPECT_GE(w, 0);
    EXPECT_LE(w, 1);
    EXPECT_NEAR(w, CardiacWaveform(p + 1, s), 1e-9);
  }
}

TEST(CardiacWaveformTest, DiameterFactorFollowsHeartRate) {
  PulsationConfig c;
  c.heart_rate_bpm = 60;
  c.diameter_change_percent = 8;
  // Peak at t = systole / 2 of each 1 s cycle.
  EXPECT_NEAR(ArterialDiameterFactor(c, c.systole_fraction / 2), 1.08, 1e-12);
  EXPECT_NEAR(ArterialDiameterFactor(c, 3 + c.systole_fraction / 2), 1.08, 1e-9);
  EXPECT_DOUBLE_EQ(ArterialDiameterFactor(c, 0.7), 1);
  c.enabled = false;
  EXPECT_DOUBLE_EQ(ArterialDiameterFactor(c, c.systole_fraction / 2), 1);
}

TEST(StripLoadTest, MatchesIntegratedFlamantLineLoad) {
  // Flamant: a line load q (N/m) gives sigma_z = 2 q z^3 / (pi (z^2 + x^2)^2). A strip of
  // pressure p over |x| <= b is the integral of line loads p dxi.
  const double p = 1000, b = 5e-3;
  for (double z : {0.5e-3, 2e-3, 10e-3, 25e-3, 60e-3}) {
    const int n = 20000;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double xi = -b + (i + 0.5) * 2 * b / n;
      sum += 2 * p * z * z * z / (M_PI * std::pow(z * z + xi * xi, 2)) * (2 * b / n);
    }
    EXPECT_NEAR(StripLoadStress(p, b, z), sum, 1e-6 * p) << "z=" << z;
  }
  EXPECT_DOUBLE_EQ(StripLoadStress(p, b, 0), p);
  // Far field: the line load of the whole strip, 4 p b / (pi z).
  EXPECT_NEAR(StripLoadStress(p, b, 1.0), 4 * p * b / (M_PI * 1.0), 1e-3);
}

TEST(VeinCompressionTest, ModulatedStraightSweepForceFlattensAndReleasesTheVein) {
  CompressionConfig c;
  EXPECT_DOUBLE_EQ(StraightSweepForce(c, 0.37), c.straight_sweep_force_n);  // off: constant
  c.straight_sweep_force_n = 1;
  c.force_modulation_n = 12;
  c.force_modulation_period_s = 2;
  EXPECT_NEAR(StraightSweepForce(c, 0), 1, 1e-12);
  EXPECT_NEAR(StraightSweepForce(c, 1), 13, 1e-12);   // the peak at half a period
  EXPECT_NEAR(StraightSweepForce(c, 0.5), 7, 1e-12);  // (1 - cos(pi / 2)) / 2 = 1/2
  EXPECT_NEAR(StraightSweepForce(c, 2), 1, 1e-12);
  // A vein 15 mm deep under a 38 mm face: nearly round at the base force, flattened at the
  // peak, round again a period later.
  const double aperture = 0.038, depth = 0.015;
  const VeinShape low = VeinCompression(c, StraightSweepForce(c, 0), aperture, depth);
  const VeinShape high = VeinCompression(c, StraightSweepForce(c, 1), aperture, depth);
  const VeinShape again = VeinCompression(c, StraightSweepForce(c, 2), aperture, depth);
  EXPECT_GT(low.height_factor, 0.9);
  EXPECT_LT(high.height_factor, 0.5 * low.height_factor);
  EXPECT_DOUBLE_EQ(again.height_factor, low.height_factor);
}

TEST(VeinCompressionTest, HeightFallsMonotonicallyAndClosesAtTheDocumentedForce) {
  CompressionConfig c;
  const double aperture = 38e-3, depth = 20e-3;
  double prev = 2;
  for (double f = 0; f <= 12; f += 0.25) {
    const VeinShape s = VeinCompression(c, f, aperture, depth);
    EXPECT_LE(s.height_factor, prev);
    EXPECT_GE(s.width_factor, 1);
    prev = s.height_factor;
  }
  EXPECT_DOUBLE_EQ(VeinCompression(c, 0, aperture, depth).height_factor, 1);
  // Closed when venous pressure - stress < -(1 - closed fraction) * collapse pressure: the
  // force F_c = A * stress / strip factor, with the strip factor (2 a + sin 2 a) / pi.
  const double b = 0.5 * c.footprint_mm * 1e-3, alpha = std::atan(b / depth);
  const double factor = (2 * alpha + std::sin(2 * alpha)) / M_PI;
  const double stress_mmhg = c.venous_pressure_mmhg + (1 - c.closed_height_fraction) * c.collapse_pressure_mmhg;
  const double f_c = stress_mmhg * kPascalPerMmHg / factor * aperture * c.footprint_mm * 1e-3;
  EXPECT_FALSE(VeinCompression(c, 0.99 * f_c, aperture, depth).closed);
  EXPECT_TRUE(VeinCompression(c, 1.01 * f_c, aperture, depth).closed);
  // Deeper veins feel less of the load.
  EXPECT_GT(VeinCompression(c, 4, aperture, 30e-3).height_factor, VeinCompression(c, 4, aperture, 15e-3).height_factor);
}

// Mean envelope power of native scanline `line` over samples [j0, j1).
double MeanPower(const cv::Mat& env, int line, int j0, int j1) {
  double s = 0;
  for (int j = j0; j < j1; ++j) s += env.at<float>(j, line) * env.at<float>(j, line);
  return s / (j1 - j0);
}

TEST(EdgeShadowTest, DarkensTissueBelowTheSteepWallsOnly) {
  // A 4 mm lumen (0.6 mm wall) in muscle at 15 mm depth, along y_L. Same seed on and off: the
  // speckle is identical, so the power ratio on / off is the shadow alone.
  ProbeConfig probe;
  UltrasoundConfig on;
  on.physics.noise = false;
  on.realism.artefacts = ArtefactsConfig{};
  on.realism.artefacts.muscle_fibre_db = 0;
  on.realism.artefacts.reverberation_bounces = 0;
  UltrasoundConfig off = on;
  off.realism.artefacts.edge_shadow = 0;
  const double r = 2e-3, wall = 0.6e-3, depth = 15e-3;
  AnalyticScene scene(Tissue::kMuscle);
  scene.AddVessel({0, 0, -depth}, Eigen::Vector3d::UnitY(), r, wall, 1);
  const BModeSimulator sim_on(probe, on, 7), sim_off(probe, off, 7);
  const ProbeGeometry& g = sim_on.geometry();
  const Eigen::Isometry3d X_LI = testing::TransverseImage(g, 0, 0);
  BModeWorkspace ws;
  BModeFrame a, b;
  RenderOptions ro;
  ro.envelope = true;
  sim_on.Render(scene, X_LI, 0, ro, &ws, &a);
  sim_off.Render(scene, X_LI, 0, ro, &ws, &b);
  const int j0 = testing::SampleAt(g, depth + r + wall + 2e-3), j1 = testing::SampleAt(g, depth + 12e-3);
  auto ratio_db = [&](double x) {
    double pa = 0, pb = 0;
    const int line = testing::LineAt(g, x);
    for (int l = line - 1; l <= line + 1; ++l) {
      pa += MeanPower(a.envelope, l, j0, j1);
      pb += MeanPower(b.envelope, l, j0, j1);
    }
    return 10 * std::log10(pa / pb);
  };
  const double R = r + wall;
  EXPECT_LT(ratio_db(0.97 * R), -2.0);   // below the left...
  EXPECT_LT(ratio_db(-0.97 * R), -2.0);  // ... and the right steep wall
  EXPECT_NEAR(ratio_db(0), 0, 0.05);     // normal incidence: no shadow
  EXPECT_NEAR(ratio_db(2 * R), 0, 0.05);  // beside the vessel: untouched
}

TEST(RealismImageTest, SameSeedSameBytesAndOffMeansClean) {
  ProbeConfig probe;
  UltrasoundConfig c;
  AnalyticScene scene(Tissue::kMuscle);
  scene.AddLayerBelow(0, Tissue::kFat).AddLayerBelow(8e-3, Tissue::kMuscle);
  scene.AddVessel({0, 0, -20e-3}, Eigen::Vector3d::UnitY(), 3e-3, 0.6e-3, 1);
  const BModeSimulator sim(probe, c, 3);
  const Eigen::Isometry3d X_LI = testing::TransverseImage(sim.geometry(), 0, 0);
  BModeWorkspace w1, w2;
  BModeFrame f1, f2;
  sim.Render(scene, X_LI, 4, RenderOptions{}, &w1, &f1);
  sim.Render(scene, X_LI, 4, RenderOptions{}, &w2, &f2);
  EXPECT_EQ(cv::norm(f1.bmode, f2.bmode, cv::NORM_INF), 0);
  // realism.enabled = false is the clean synthesizer: the texture and artefacts change the image.
  UltrasoundConfig clean = c;
  clean.realism.enabled = false;
  const BModeSimulator sim_clean(probe, clean, 3);
  BModeFrame f3;
  sim_clean.Render(scene, X_LI, 4, RenderOptions{}, &w1, &f3);
  EXPECT_GT(cv::norm(f1.bmode, f3.bmode, cv::NORM_L1), 0);
}

}  // namespace
}  // namespace bifurc
