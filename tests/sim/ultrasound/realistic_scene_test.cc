// Realism on a meshed phantom: pulsation period and amplitude measured from the
// label masks, vein flattening versus contact force, collapse at the closed-form force,
// arteries unchanged by the probe, images following the masks, and a lymph node that is dark
// in the envelope and absent from the vessel masks.

#include "sim/ultrasound/realistic_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "phantoms/femoral_scene.h"
#include "sim/ultrasound/bmode_simulator.h"
#include "sim/ultrasound/realism.h"
#include "test_util.h"

namespace bifurc {
namespace {

class RealisticSceneTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const DrawnScene drawn = MakeFemoralScene(PhantomConfig{}, 3);
    phantom_ = new Phantom(Phantom::Build(drawn.scene, PhantomConfig{}.mesh));
    base_ = new PhantomAcousticScene(*phantom_, 0.6e-3);
  }
  static void TearDownTestSuite() {
    delete base_;
    delete phantom_;
  }
  // The CFA and CFV centreline nodes nearest y_L = y.
  static CentrelineNode NodeNear(int id, double y) {
    for (const VesselTree& t : phantom_->scene().trees)
      for (const Vessel& v : t.vessels)
        if (v.id == id) {
          CentrelineNode best = v.nodes.front();
          for (const CentrelineNode& n : v.nodes)
            if (std::abs(n.p_L.y() - y) < std::abs(best.p_L.y() - y)) best = n;
          return best;
        }
    ADD_FAILURE() << "no vessel " << id;
    return {};
  }
  // A transverse image at y = 10 mm (CFA and CFV, cranial of the junctions), centred between them.
  static Eigen::Isometry3d Plane(const ProbeGeometry& g) {
    const double y = 10e-3;
    const double x = 0.5 * (NodeNear(kCfaId, y).p_L.x() + NodeNear(kCfvId, y).p_L.x());
    return testing::TransverseImage(g, x, y);
  }
  static int Count(const cv::Mat& mask, int id) {
    int n = 0;
    for (int v = 0; v < mask.rows; ++v)
      for (int u = 0; u < mask.cols; ++u) n += mask.at<uint16_t>(v, u) == id;
    return n;
  }
  static Phantom* phantom_;
  static PhantomAcousticScene* base_;
  const Lookalikes none_{};
};
Phantom* RealisticSceneTest::phantom_ = nullptr;
PhantomAcousticScene* RealisticSceneTest::base_ = nullptr;

TEST_F(RealisticSceneTest, PulsationPeriodAndAmplitudeFromTheMasks) {
  const ProbeGeometry g = MakeProbeGeometry(ProbeConfig{});
  const Eigen::Isometry3d X_LI = Plane(g);
  RealismConfig rc;
  rc.compression.enabled = false;
  rc.pulsation.heart_rate_bpm = 72;  // 1.2 Hz
  rc.pulsation.diameter_change_percent = 6;
  const int n = 240;
  const double fps = 60;
  std::vector<double> area(n);
  for (int k = 0; k < n; ++k) {
    const FrameDeformation def = ComputeFrameDeformation(*phantom_, rc, X_LI, k / fps, 0, 0.038);
    const RealisticScene scene(*base_, none_, def);
    area[k] = Count(scene.LabelMask(X_LI, g.out_width, g.out_height, g.pixel_x_m, g.pixel_y_m), kCfaId);
  }
  const double lo = *std::min_element(area.begin(), area.end()), hi = *std::max_element(area.begin(), area.end());
  ASSERT_GT(lo, 300);
  // Area scales with the diameter squared.
  EXPECT_NEAR(std::sqrt(hi / lo) - 1, 0.06, 0.01);
  // Period: the strongest spectral line of the area signal is the heart rate.
  double mean = 0;
  for (double a : area) mean += a / n;
  double best_f = 0, best = 0;
  for (double f = 0.5; f <= 3; f += 0.002) {
    std::complex<double> s = 0;
    for (int k = 0; k < n; ++k) s += (area[k] - mean) * std::polar(1.0, -2 * M_PI * f * k / fps);
    if (std::abs(s) > best) best = std::abs(s), best_f = f;
  }
  EXPECT_NEAR(best_f, 1.2, 0.02);
  // Consecutive frames disagree during systole.
  EXPECT_NE(area[2], area[3]);
}

TEST_F(RealisticSceneTest, ImagesFollowTheMasks) {
  // The ring that is lumen in systole and wall in diastole is darker in the systolic image.
  ProbeConfig probe;
  UltrasoundConfig uc;
  uc.realism.compression.enabled = false;
  uc.realism.pulsation.diameter_change_percent = 10;
  const BModeSimulator sim(probe, uc, 5);
  const ProbeGeometry& g = sim.geometry();
  const Eigen::Isometry3d X_LI = Plane(g);
  const double period = 60 / uc.realism.pulsation.heart_rate_bpm;
  const double t_sys = 0.5 * uc.realism.pulsation.systole_fraction * period, t_dia = 0.8 * period;
  BModeWorkspace ws;
  BModeFrame sys, dia;
  const FrameDeformation ds = ComputeFrameDeformation(*phantom_, uc.realism, X_LI, t_sys, 0, 0.038);
  const FrameDeformation dd = ComputeFrameDeformation(*phantom_, uc.realism, X_LI, t_dia, 0, 0.038);
  sim.Render(RealisticScene(*base_, none_, ds), X_LI, 0, RenderOptions{}, &ws, &sys);
  sim.Render(RealisticScene(*base_, none_, dd), X_LI, 0, RenderOptions{}, &ws, &dia);
  double gs = 0, gd = 0;
  int ring = 0;
  for (int v = 0; v < sys.mask.rows; ++v)
    for (int u = 0; u < sys.mask.cols; ++u)
      if (sys.mask.at<uint16_t>(v, u) == kCfaId && dia.mask.at<uint16_t>(v, u) == 0) {
        gs += sys.bmode.at<uint8_t>(v, u);
        gd += dia.bmode.at<uint8_t>(v, u);
        ++ring;
      }
  ASSERT_GT(ring, 40);
  EXPECT_LT(gs / ring, gd / ring - 10) << "ring " << ring;
  // Same frame, same bytes.
  BModeWorkspace other;
  BModeFrame again;
  sim.Render(RealisticScene(*base_, none_, ds), X_LI, 0, RenderOptions{}, &other, &again);
  EXPECT_EQ(cv::norm(sys.bmode, again.bmode, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(sys.mask, again.mask, cv::NORM_INF), 0);
}

TEST_F(RealisticSceneTest, VeinsFlattenWithForceAndCloseAtTheClosedFormForce) {
  const ProbeGeometry g = MakeProbeGeometry(ProbeConfig{});
  const Eigen::Isometry3d X_LI = Plane(g);
  RealismConfig rc;
  rc.pulsation.enabled = false;
  const double aperture = 0.038;
  auto mask_at = [&](double force) {
    const FrameDeformation def = ComputeFrameDeformation(*phantom_, rc, X_LI, 0, force, aperture);
    return RealisticScene(*base_, none_, def).LabelMask(X_LI, g.out_width, g.out_height, g.pixel_x_m, g.pixel_y_m);
  };
  auto aspect = [&](const cv::Mat& m) {
    int u0 = m.cols, u1 = -1, v0 = m.rows, v1 = -1;
    for (int v = 0; v < m.rows; ++v)
      for (int u = 0; u < m.cols; ++u)
        if (m.at<uint16_t>(v, u) == kCfvId) u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
    if (u1 < 0) return 0.0;
    return ((v1 - v0 + 1) * g.pixel_y_m) / ((u1 - u0 + 1) * g.pixel_x_m);
  };
  const cv::Mat rest = mask_at(0);
  const double artery0 = Count(rest, kCfaId);
  ASSERT_GT(Count(rest, kCfvId), 300);
  // Closed form of the collapse force for this vein's centre depth.
  const double depth = -NodeNear(kCfvId, 10e-3).p_L.z();
  const CompressionConfig& c = rc.compression;
  const double b = 0.5 * c.footprint_mm * 1e-3, alpha = std::atan(b / depth);
  const double factor = (2 * alpha + std::sin(2 * alpha)) / M_PI;
  const double f_c = (c.venous_pressure_mmhg + (1 - c.closed_height_fraction) * c.collapse_pressure_mmhg) *
                     kPascalPerMmHg / factor * aperture * c.footprint_mm * 1e-3;
  double prev = aspect(rest);
  for (double f = 0.5; f < 0.97 * f_c; f += 0.5) {
    const cv::Mat m = mask_at(f);
    const double a = aspect(m);
    EXPECT_LE(a, prev + 0.01) << "force " << f;
    prev = a;
    EXPECT_NEAR(Count(m, kCfaId), artery0, 0.05 * artery0) << "force " << f;
  }
  EXPECT_LT(aspect(mask_at(0.9 * f_c)), 0.6 * aspect(rest));
  EXPECT_GT(Count(mask_at(0.97 * f_c), kCfvId), 0);
  const cv::Mat closed = mask_at(1.03 * f_c);
  EXPECT_EQ(Count(closed, kCfvId), 0);
  EXPECT_NEAR(Count(closed, kCfaId), artery0, 0.05 * artery0);
}

TEST_F(RealisticSceneTest, LymphNodeIsDarkAndAbsentFromTheMasks) {
  const Lookalikes look = PlaceLookalikes(*phantom_, LookalikesConfig{}, 0.6e-3, 3);
  const LookalikeEllipsoid* node = nullptr;
  for (const LookalikeEllipsoid& e : look.ellipsoids)
    if (e.tissue == Tissue::kLymphNode && node == nullptr) node = &e;
  ASSERT_NE(node, nullptr);
  // Same placement for the same seed.
  const Lookalikes again = PlaceLookalikes(*phantom_, LookalikesConfig{}, 0.6e-3, 3);
  ASSERT_EQ(again.ellipsoids.size(), look.ellipsoids.size());
  EXPECT_EQ(again.ellipsoids[0].centre_L, look.ellipsoids[0].centre_L);

  ProbeConfig probe;
  UltrasoundConfig uc;
  uc.physics.tgc = false;
  const BModeSimulator sim(probe, uc, 9);
  const ProbeGeometry& g = sim.geometry();
  const Eigen::Isometry3d X_LI = testing::TransverseImage(g, node->centre_L.x(), node->centre_L.y());
  const FrameDeformation def = ComputeFrameDeformation(*phantom_, uc.realism, X_LI, 0, 2, 0.038);
  const RealisticScene scene(*base_, look, def);
  BModeWorkspace ws;
  BModeFrame f;
  RenderOptions ro;
  ro.envelope = true;
  sim.Render(scene, X_LI, 0, ro, &ws, &f);
  // Envelope power in the node cortex against the fat within 6 mm of it, each at least 0.5 mm
  // (about the PSF) from any other tissue.
  double p_node = 0, p_fat = 0;
  int n_node = 0, n_fat = 0;
  const Eigen::Vector3d p_I = X_LI.inverse() * node->centre_L;
  for (int i = 0; i < g.num_lines; ++i)
    for (int j = 0; j < g.num_samples; ++j) {
      const Eigen::Vector3d q(g.LineX(i), g.SampleY(j), 0);
      if ((q - p_I).norm() > 6e-3) continue;
      const Tissue t = scene.TissueAt(X_LI * q);
      bool interior = true;
      for (const Eigen::Vector3d& e : {Eigen::Vector3d(5e-4, 0, 0), Eigen::Vector3d(-5e-4, 0, 0),
                                       Eigen::Vector3d(0, 5e-4, 0), Eigen::Vector3d(0, -5e-4, 0)})
        interior = interior && scene.TissueAt(X_LI * (q + e)) == t;
      if (!interior) continue;
      const double p = std::pow(f.envelope.at<float>(j, i), 2);
      if (t == Tissue::kLymphNode) p_node += p, ++n_node;
      if (t == Tissue::kFat) p_fat += p, ++n_fat;
    }
  ASSERT_GT(n_node, 30);
  ASSERT_GT(n_fat, 100);
  EXPECT_LT(10 * std::log10((p_node / n_node) / (p_fat / n_fat)), -6);
  // Not a vessel: no label anywhere in the node.
  int inside = 0;
  for (int v = 0; v < f.mask.rows; ++v)
    for (int u = 0; u < f.mask.cols; ++u) {
      const Eigen::Vector3d p = X_LI * Eigen::Vector3d(u * g.pixel_x_m, v * g.pixel_y_m, 0);
      for (const LookalikeEllipsoid& e : look.ellipsoids)
        if (e.tissue != Tissue::kNerve && e.Contains(p)) {
          ++inside;
          EXPECT_EQ(f.mask.at<uint16_t>(v, u), 0) << "u=" << u << " v=" << v;
        }
    }
  EXPECT_GT(inside, 50);
}

}  // namespace
}  // namespace bifurc
