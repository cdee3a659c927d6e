// The needle in the images (sim/ultrasound/needle_scene.h; docs/ultrasound.md, "The needle in the
// images"): against closed forms on analytic scenes.
#include "sim/ultrasound/needle_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/ultrasound/analytic_scene.h"
#include "tests/sim/ultrasound/test_util.h"

namespace bifurc {
namespace {

using testing::AllPhysicsOff;
using testing::LineAt;
using testing::SampleAt;
using testing::TransverseImage;

constexpr double kMm = 1e-3;

// Muscle below the skin (z_L < 0), gel above.
AnalyticScene Muscle() {
  AnalyticScene scene(Tissue::kGel);
  scene.AddLayerBelow(0, Tissue::kMuscle);
  return scene;
}

// A shaft through `centre_L` along `dir_L`, `half_m` to either side.
NeedleShaft ShaftThrough(const Eigen::Vector3d& centre_L, const Eigen::Vector3d& dir_L, double half_m, double radius_m) {
  const Eigen::Vector3d d = dir_L.normalized();
  return {centre_L - half_m * d, centre_L + half_m * d, radius_m};
}

struct Rendered {
  ProbeGeometry g;
  BModeFrame frame;
};

Rendered Render(const UltrasoundConfig& c, const AcousticScene& scene, const ProbeConfig& probe = {}) {
  const BModeSimulator sim(probe, c, 7);
  BModeWorkspace ws;
  Rendered r{sim.geometry(), {}};
  RenderOptions o;
  o.envelope = true;
  sim.Render(scene, TransverseImage(r.g, 0, 0), 3, o, &ws, &r.frame);
  return r;
}

double MaxEnvelope(const Rendered& r, int line0, int line1, int sample0, int sample1) {
  double m = 0;
  for (int j = sample0; j <= sample1; ++j)
    for (int i = line0; i <= line1; ++i) m = std::max(m, static_cast<double>(r.frame.envelope.at<float>(j, i)));
  return m;
}

// The specular lobe's angle factor (docs/ultrasound.md, term 3).
double AngleFactor(const UltrasoundConfig& c, double theta) {
  const double lobe = c.specular_lobe_deg * M_PI / 180;
  return (1 - c.diffuse_fraction) * std::exp(-theta * theta / (2 * lobe * lobe)) + c.diffuse_fraction * std::cos(theta);
}

TEST(NeedleSceneTest, AFarNeedleChangesNoByteOfTheFrame) {
  // The wrapper around a scene, with a needle that no scanline meets, gives the scene's bytes:
  // frames without a needle are those of the synthesizer without needle code (all physics and
  // realism on, speckle and noise included).
  UltrasoundConfig c;
  AnalyticScene scene = Muscle();
  scene.AddVessel(Eigen::Vector3d(0, 0, -15 * kMm), Eigen::Vector3d::UnitY(), 3 * kMm, 0.6 * kMm, 1);
  const NeedleScene with(scene, ShaftThrough(Eigen::Vector3d(0, 0.05, -10 * kMm), Eigen::Vector3d::UnitZ(), 5 * kMm, 0.6 * kMm));
  const Rendered a = Render(c, scene), b = Render(c, with);
  EXPECT_EQ(cv::norm(a.frame.bmode, b.frame.bmode, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(a.frame.mask, b.frame.mask, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(a.frame.envelope, b.frame.envelope, cv::NORM_INF), 0);
}

TEST(NeedleSceneTest, TheShaftIsBrighterSquareToTheBeamThanSteep) {
  // In-plane shafts through the same point 10 mm deep: lying flat (normal along the beam; its top
  // a line across every scanline at one depth, as a plane's) and at 60 deg to the skin (the
  // shaft's upper surface 60 deg off the beam). Interface echoes only.
  UltrasoundConfig c = AllPhysicsOff();
  c.physics.interface_echoes = true;
  const double r = 0.5 * 1.27 * kMm;
  const Eigen::Vector3d centre(0, 0, -10 * kMm);
  const AnalyticScene base = Muscle();
  const NeedleScene flat(base, ShaftThrough(centre, Eigen::Vector3d::UnitX(), 15 * kMm, r));
  const NeedleScene steep(base, ShaftThrough(centre, Eigen::Vector3d(std::cos(M_PI / 3), 0, -std::sin(M_PI / 3)), 15 * kMm, r));
  const Rendered a = Render(c, flat), b = Render(c, steep);
  // Around the crossing's upper surface on the central lines.
  const int l0 = LineAt(a.g, -0.5 * kMm), l1 = LineAt(a.g, 0.5 * kMm);
  const int s0 = SampleAt(a.g, 8 * kMm), s1 = SampleAt(a.g, 10 * kMm);
  const double e_flat = MaxEnvelope(a, l0, l1, s0, s1), e_steep = MaxEnvelope(b, l0, l1, s0, s1);
  const double predicted = AngleFactor(c, 0) / AngleFactor(c, M_PI / 3);  // 6.5 (16 dB)
  std::printf("needle echo flat %.2f, at 60 deg %.2f: ratio %.2f (angle factors alone: %.2f)\n", e_flat, e_steep,
              e_flat / e_steep, predicted);
  EXPECT_GT(e_flat / e_steep, 0.5 * predicted);
  // The flat shaft's top is a specular reflector of r = (Z_steel - Z_muscle) / (Z_steel + Z_muscle)
  // across the image: it peaks at r x interface_gain_db, as a plane does.
  const double zs = c.materials.steel.impedance_mrayl, zm = c.materials.muscle.impedance_mrayl;
  const double plane = (zs - zm) / (zs + zm) * std::pow(10.0, (c.interface_gain_db + c.gain_db) / 20);
  std::printf("flat shaft %.4f, a plane of the same r %.4f\n", e_flat, plane);
  EXPECT_NEAR(e_flat, plane, 0.01 * plane);
}

TEST(NeedleSceneTest, BehindTheShaftIsItsTransmissionsShadow) {
  // A 14 G shaft 8 mm deep across the image; far below it (after its comet tail has died out)
  // the speckle is the same speckle times the two walls' transmission (1 - R)^2 and the steel's
  // loss, as in closed form; beside it, unchanged.
  UltrasoundConfig c = AllPhysicsOff();
  c.physics.interface_echoes = c.physics.transmission_loss = c.physics.speckle = c.physics.elevation = true;
  c.physics.attenuation = true;
  c.materials.muscle.attenuation_db_cm_mhz = 0;  // keep the speckle strong at depth
  const double d = 2.108 * kMm;
  const AnalyticScene base = Muscle();
  const NeedleScene with(base, ShaftThrough(Eigen::Vector3d(0, 0, -8 * kMm), Eigen::Vector3d::UnitX(), 30 * kMm, 0.5 * d));
  const Rendered a = Render(c, base), b = Render(c, with);
  const double zs = c.materials.steel.impedance_mrayl, zm = c.materials.muscle.impedance_mrayl;
  const double R = std::pow((zs - zm) / (zs + zm), 2);
  const double steel_db = 2 * c.materials.steel.attenuation_db_cm_mhz * 5 * d * 100;
  const double expected_db = 20 * std::log10((1 - R) * (1 - R)) - steel_db;  // -34.8 dB
  // Shadow: the column under the shaft (every line of the lateral PSF through it), 40-48 mm.
  const int s0 = SampleAt(a.g, 40 * kMm), s1 = SampleAt(a.g, 48 * kMm);
  double pa = 0, pb = 0;
  for (int j = s0; j <= s1; ++j) {
    const double ea = a.frame.envelope.at<float>(j, LineAt(a.g, 0)), eb = b.frame.envelope.at<float>(j, LineAt(a.g, 0));
    pa += ea * ea;
    pb += eb * eb;
  }
  const double measured_db = 10 * std::log10(pb / pa);
  std::printf("behind the shaft: %.2f dB (closed form %.2f dB)\n", measured_db, expected_db);
  EXPECT_NEAR(measured_db, expected_db, 0.3);
  // The same depth beside it: the shaft spans the whole image width, so compare above it.
  const int t0 = SampleAt(a.g, 2 * kMm), t1 = SampleAt(a.g, 6 * kMm);
  for (int j = t0; j <= t1; ++j)
    EXPECT_EQ(a.frame.envelope.at<float>(j, LineAt(a.g, 0)), b.frame.envelope.at<float>(j, LineAt(a.g, 0)));
}

TEST(NeedleSceneTest, TheCometTailsEchoesAreOneRoundTripInSteelApart) {
  // A 14 G shaft flat across the beam, 10 mm deep: below its far wall, echoes every
  // D c_probe / c_steel (0.55 mm), each r^2 weaker than the one before (and, with attenuation,
  // by the steel's two-way loss over D).
  UltrasoundConfig c = AllPhysicsOff();
  c.physics.interface_echoes = c.physics.transmission_loss = true;
  const double d = 2.108 * kMm;
  const AnalyticScene base = Muscle();
  const NeedleScene with(base, ShaftThrough(Eigen::Vector3d(0, 0, -10 * kMm), Eigen::Vector3d::UnitX(), 30 * kMm, 0.5 * d));
  const Rendered r = Render(c, with);
  const ProbeConfig probe;
  const double spacing = d * probe.speed_of_sound_m_s / c.materials.steel.speed_of_sound_m_s;
  // Local maxima of the central line's envelope from just past the far wall (11.05 mm).
  const int line = LineAt(r.g, 0);
  std::vector<int> peaks;
  std::vector<double> heights;
  for (int j = SampleAt(r.g, 11.05 * kMm) + 1; j < SampleAt(r.g, 20 * kMm); ++j) {
    const float e = r.frame.envelope.at<float>(j, line);
    if (e > r.frame.envelope.at<float>(j - 1, line) && e >= r.frame.envelope.at<float>(j + 1, line) && e > 1e-3f) {
      peaks.push_back(j);
      heights.push_back(e);
    }
  }
  ASSERT_GE(peaks.size(), 10u);
  const int n = 10;
  const double mean_spacing = (peaks[n] - peaks[0]) * r.g.sample_spacing_m / n;
  const double zs = c.materials.steel.impedance_mrayl, zm = c.materials.muscle.impedance_mrayl;
  const double r2 = std::pow((zs - zm) / (zs + zm), 2);
  const double decay = r2;  // attenuation off: no loss in the steel
  const double measured_decay = std::pow(heights[n] / heights[0], 1.0 / n);
  std::printf("comet tail: spacing %.3f mm (closed form %.3f), decay per echo %.4f (closed form %.4f)\n",
              mean_spacing * 1e3, spacing * 1e3, measured_decay, decay);
  EXPECT_NEAR(mean_spacing, spacing, 0.04 * spacing);
  EXPECT_NEAR(measured_decay, decay, 0.005);
  // With attenuation, each round trip also loses the steel's two-way attenuation over the chord.
  c.physics.attenuation = true;
  c.materials.muscle.attenuation_db_cm_mhz = 0;
  c.materials.steel.attenuation_db_cm_mhz = 2;  // 2.1 dB per round trip: measurable
  const Rendered lossy = Render(c, with);
  const double lossy_decay = r2 * std::pow(10.0, -2 * c.materials.steel.attenuation_db_cm_mhz * 5 * d * 100 / 20);
  const int m = 6;  // the tail stops 60 dB down, after 10 echoes here
  const double h0 = lossy.frame.envelope.at<float>(peaks[0], line), hm = lossy.frame.envelope.at<float>(peaks[m], line);
  std::printf("with 2 dB/cm/MHz steel: decay %.4f (closed form %.4f)\n", std::pow(hm / h0, 1.0 / m), lossy_decay);
  EXPECT_NEAR(std::pow(hm / h0, 1.0 / m), lossy_decay, 0.01);
  // A shaft 20 deg off square to the beam (in plane): each round trip's two reflections at 20 deg
  // keep the specular lobe's factor g^2 of it, so the tail falls faster: r^2 g^2 per echo.
  c.materials.steel.attenuation_db_cm_mhz = 0;
  const double tilt = 20 * M_PI / 180;
  const NeedleScene tilted(base, ShaftThrough(Eigen::Vector3d(0, 0, -10 * kMm), Eigen::Vector3d(std::cos(tilt), 0, -std::sin(tilt)),
                                              30 * kMm, 0.5 * d));
  // Scanlines 1.2 mm apart (32 over the aperture): the lateral PSF (sigma 0.2 mm) no longer mixes
  // the tails of neighbouring lines, which a tilted shaft puts at other depths and phases.
  ProbeConfig sparse;
  sparse.num_scanlines = sparse.image_width_px = 32;
  const Rendered t = Render(c, tilted, sparse);
  const int tline = LineAt(t.g, 0);
  std::vector<double> tail;
  for (int j = SampleAt(t.g, (10 + 0.5 * d / kMm / std::cos(tilt)) * kMm) + 2; j < SampleAt(t.g, 20 * kMm); ++j) {
    const float e = t.frame.envelope.at<float>(j, tline);
    if (e > t.frame.envelope.at<float>(j - 1, tline) && e >= t.frame.envelope.at<float>(j + 1, tline) && e > 1e-3f) tail.push_back(e);
  }
  ASSERT_GE(tail.size(), 5u);
  const double g = AngleFactor(c, tilt);
  const double tilted_decay = std::pow(tail[4] / tail[0], 1.0 / 4);
  std::printf("20 deg off square: decay %.4f (closed form r^2 g^2 = %.4f)\n", tilted_decay, r2 * g * g);
  EXPECT_NEAR(tilted_decay, r2 * g * g, 0.01);
}

// The labels against the cylinder's section by the image plane z_I = 0, in closed form: the
// pixel (u, v) lies in the section when its distance from the axis is at most r (an ellipse
// for a shaft crossing the plane, a strip for one lying in it); pixels within 1e-6 of the
// boundary are left out (floating point decides them).
void ExpectLabelsAreTheSection(const NeedleShaft& shaft_L, const char* what) {
  const ProbeConfig probe;
  const ProbeGeometry g = MakeProbeGeometry(probe);
  const Eigen::Isometry3d X_LI = TransverseImage(g, 0, 0);
  const AnalyticScene base = Muscle();
  const NeedleScene scene(base, shaft_L);
  const cv::Mat mask = scene.LabelMask(X_LI, g.out_width, g.out_height, g.pixel_x_m, g.pixel_y_m);
  // The shaft in I: the plane's points p = (x, y, 0).
  const Eigen::Isometry3d X_IL = X_LI.inverse();
  const Eigen::Vector3d e = X_IL * shaft_L.entry_L, t = X_IL * shaft_L.tip_L;
  const Eigen::Vector3d a = (t - e).normalized();
  const double len = (t - e).norm();
  int inside = 0, checked = 0;
  for (int v = 0; v < g.out_height; ++v)
    for (int u = 0; u < g.out_width; ++u) {
      const Eigen::Vector3d p(u * g.pixel_x_m, v * g.pixel_y_m, 0);
      const double s = (p - e).dot(a);
      const double dist = ((p - e) - s * a).norm();
      const double margin = std::min({std::abs(dist - shaft_L.radius_m), std::abs(s), std::abs(s - len)});
      if (margin < 1e-6 * kMm) continue;
      const bool in = dist <= shaft_L.radius_m && s >= 0 && s <= len;
      ++checked;
      inside += in;
      ASSERT_EQ(mask.at<uint16_t>(v, u) == kNeedleLabel, in) << what << " at pixel (" << u << ", " << v << ")";
    }
  // The section's area in pixels: pi r^2 / sin(angle to the plane) (ellipse) or its strip.
  std::printf("%s: %d needle pixels of %d\n", what, inside, checked);
  EXPECT_GT(inside, 20);
}

TEST(NeedleSceneTest, LabelsAreTheShaftsSectionOutOfPlaneAnEllipse) {
  // Crossing the transverse plane (y_L = 0) at 45 deg, 12 mm deep, 1 mm right of centre; and its
  // area against pi r^2 / sin 45 deg.
  const double r = 0.5 * 1.27 * kMm;
  const NeedleShaft shaft = ShaftThrough(Eigen::Vector3d(1 * kMm, 0, -12 * kMm), Eigen::Vector3d(0, 1, -1), 20 * kMm, r);
  ExpectLabelsAreTheSection(shaft, "out of plane");
  const ProbeGeometry g = MakeProbeGeometry(ProbeConfig{});
  const AnalyticScene base = Muscle();
  const NeedleScene scene(base, shaft);
  const cv::Mat mask = scene.LabelMask(TransverseImage(g, 0, 0), g.out_width, g.out_height, g.pixel_x_m, g.pixel_y_m);
  const double area_px = M_PI * r * r / std::sin(M_PI / 4) / (g.pixel_x_m * g.pixel_y_m);
  EXPECT_NEAR(cv::countNonZero(mask == kNeedleLabel), area_px, 0.25 * area_px);
}

TEST(NeedleSceneTest, LabelsAreTheShaftsSectionInPlaneAStripToTheTip) {
  // In the image plane, 30 deg to the skin, tip 15 mm deep.
  const Eigen::Vector3d dir(std::cos(M_PI / 6), 0, -std::sin(M_PI / 6));
  const Eigen::Vector3d tip(2 * kMm, 0, -15 * kMm);
  ExpectLabelsAreTheSection({tip - 25 * kMm * dir, tip, 0.5 * 1.27 * kMm}, "in plane");
}

TEST(NeedleSceneTest, RaysCrossTheShaftWhereTheCylinderIs) {
  // A ray down through a flat shaft's axis: entry and exit at depth -+ r, normals along the ray,
  // steel between; the scene's own interfaces outside the shaft kept.
  const double r = 1 * kMm;
  const AnalyticScene base = Muscle();
  const NeedleScene scene(base, ShaftThrough(Eigen::Vector3d(0, 0, -10 * kMm), Eigen::Vector3d::UnitX(), 5 * kMm, r));
  std::vector<Interface> hits;
  scene.CastRay(Eigen::Vector3d(0, 0, 1 * kMm), -Eigen::Vector3d::UnitZ(), 0.05, &hits);
  ASSERT_EQ(hits.size(), 3u);
  EXPECT_NEAR(hits[0].distance_m, 1 * kMm, 1e-12);  // the skin
  EXPECT_NEAR(hits[1].distance_m, 10 * kMm, 1e-12);
  EXPECT_NEAR(hits[2].distance_m, 12 * kMm, 1e-12);
  EXPECT_EQ(hits[1].before, Tissue::kMuscle);
  EXPECT_EQ(hits[1].after, Tissue::kSteel);
  EXPECT_EQ(hits[2].before, Tissue::kSteel);
  EXPECT_EQ(hits[2].after, Tissue::kMuscle);
  EXPECT_NEAR(std::abs(hits[1].normal_L.z()), 1, 1e-12);
  // Through the flat end of the tip, along the axis from beyond it: the end's normal.
  scene.CastRay(Eigen::Vector3d(8 * kMm, 0, -10 * kMm), -Eigen::Vector3d::UnitX(), 0.05, &hits);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].distance_m, 3 * kMm, 1e-12);
  EXPECT_NEAR(hits[0].normal_L.x(), 1, 1e-12);
  EXPECT_EQ(scene.TissueAt(Eigen::Vector3d(0, 0, -10 * kMm)), Tissue::kSteel);
  EXPECT_EQ(scene.LabelAt(Eigen::Vector3d(0, 0, -10 * kMm)), kNeedleLabel);
  EXPECT_EQ(scene.TissueAt(Eigen::Vector3d(0, 0, -12.5 * kMm)), Tissue::kMuscle);
}

}  // namespace
}  // namespace bifurc
