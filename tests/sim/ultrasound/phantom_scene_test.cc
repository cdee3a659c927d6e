// The phantom adapter: scanline crossings agree with point queries, and the synthesized image
// agrees with the phantom's own label mask.

#include "sim/ultrasound/phantom_scene.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "phantoms/femoral_scene.h"
#include "sim/ultrasound/bmode_simulator.h"
#include "test_util.h"

namespace bifurc {
namespace {

class PhantomSceneTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const DrawnScene drawn = MakeFemoralScene(PhantomConfig{}, 3);
    phantom_ = new Phantom(Phantom::Build(drawn.scene, PhantomConfig{}.mesh));
  }
  static void TearDownTestSuite() {
    delete phantom_;
    phantom_ = nullptr;
  }
  static Phantom* phantom_;
};
Phantom* PhantomSceneTest::phantom_ = nullptr;

TEST_F(PhantomSceneTest, CrossingsAgreeWithPointQueries) {
  // Brute force: sample TissueAt every 20 um down a few scanlines through the vessels; every
  // change must be a reported crossing within 25 um with the same tissues on both sides. The
  // added wall's outer boundary is an along-ray approximation (wall / |cos theta|), so this
  // exact check runs without walls; WallPrecedesEveryLumenEntry covers them.
  const PhantomAcousticScene scene(*phantom_, 0.0);
  const Eigen::AlignedBox3d b = phantom_->vessel_bounds();
  const double y = 0.5 * (phantom_->scene().scan_y_min_m + phantom_->scene().scan_y_max_m);
  int changes = 0;
  for (double x = b.min().x() + 1e-3; x < b.max().x(); x += 2.5e-3) {
    const Eigen::Vector3d o(x, y, 0.5e-3), d(0, 0, -1);
    std::vector<Interface> hits;
    scene.CastRay(o, d, 0.04, &hits);
    Tissue prev = scene.TissueAt(o + 1e-6 * d);
    for (double t = 20e-6; t < 0.04; t += 20e-6) {
      const Tissue cur = scene.TissueAt(o + t * d);
      if (cur == prev) continue;
      ++changes;
      const auto it = std::find_if(hits.begin(), hits.end(), [&](const Interface& h) {
        return std::abs(h.distance_m - (t - 10e-6)) <= 25e-6;
      });
      ASSERT_NE(it, hits.end()) << "x=" << x << " t=" << t << " " << TissueName(prev) << "->" << TissueName(cur);
      EXPECT_EQ(it->before, prev);
      EXPECT_EQ(it->after, cur);
      prev = cur;
    }
  }
  EXPECT_GT(changes, 10);
}

TEST_F(PhantomSceneTest, WallPrecedesEveryLumenEntry) {
  // With a 0.6 mm wall, each blood segment is bracketed by wall segments of length between
  // the wall thickness and 3 walls (the grazing clamp), unless clipped by a neighbour.
  const double w = 0.6e-3;
  const PhantomAcousticScene scene(*phantom_, w);
  const Eigen::AlignedBox3d b = phantom_->vessel_bounds();
  const double y = 0.5 * (phantom_->scene().scan_y_min_m + phantom_->scene().scan_y_max_m);
  int entries = 0;
  for (double x = b.min().x() + 1e-3; x < b.max().x(); x += 1e-3) {
    std::vector<Interface> hits;
    scene.CastRay({x, y, 0.5e-3}, {0, 0, -1}, 0.045, &hits);
    for (size_t k = 1; k < hits.size(); ++k) {
      if (hits[k].after != Tissue::kBlood) continue;
      ++entries;
      ASSERT_EQ(hits[k].before, Tissue::kVesselWall) << "x=" << x;
      ASSERT_EQ(hits[k - 1].after, Tissue::kVesselWall);
      const double len = hits[k].distance_m - hits[k - 1].distance_m;
      // Clipped: the crossing before the wall lies within 2 walls of the lumen entry, and the
      // wall starts halfway to it.
      const bool clipped = k >= 2 && hits[k].distance_m - hits[k - 2].distance_m < 2 * w;
      if (clipped) {
        EXPECT_NEAR(len, 0.5 * (hits[k].distance_m - hits[k - 2].distance_m), 1e-9) << "x=" << x;
      } else {
        EXPECT_GE(len, 0.999 * w) << "x=" << x;
      }
      EXPECT_LE(len, 3.001 * w) << "x=" << x;
    }
  }
  EXPECT_GT(entries, 5);
}

TEST_F(PhantomSceneTest, DarkLumensLieOnThePhantomMask) {
  // One transverse frame through the middle of the scan range: every vessel in the mask is at
  // least 15 dB darker inside (1 mm in from its edge) than the tissue ring 1.5-3 mm outside it.
  const PhantomAcousticScene scene(*phantom_, 0.6e-3);
  ProbeConfig probe;
  UltrasoundConfig cfg;
  BModeSimulator sim(probe, cfg, 3);
  BModeWorkspace ws;
  BModeFrame f;
  const double y = 0.5 * (phantom_->scene().scan_y_min_m + phantom_->scene().scan_y_max_m);
  const Eigen::Isometry3d X_LI = testing::TransverseImage(sim.geometry(), 0, y);
  sim.Render(scene, X_LI, 0, RenderOptions{}, &ws, &f);
  const ProbeGeometry& g = sim.geometry();
  // The mask is the phantom's own for the same plane and grid.
  const cv::Mat expect = phantom_->LabelMask(X_LI, g.out_width, g.out_height, g.pixel_x_m, g.pixel_y_m);
  EXPECT_EQ(cv::norm(f.mask, expect, cv::NORM_L1), 0);
  double max_label;
  cv::minMaxLoc(f.mask, nullptr, &max_label);
  int vessels = 0;
  for (int l = 1; l <= max_label; ++l) {
    const cv::Mat v = (f.mask == l);
    if (cv::countNonZero(v) < 200) continue;
    ++vessels;
    cv::Mat inner, near, far;
    cv::erode(v, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(13, 11)));
    cv::dilate(v, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(21, 17)));
    cv::dilate(v, far, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(41, 31)));
    const cv::Mat ring = far & ~near & (f.mask == 0);
    const double lumen_db = testing::GrayToDb(cfg, cv::mean(f.bmode, inner)[0]);
    const double ring_db = testing::GrayToDb(cfg, cv::mean(f.bmode, ring)[0]);
    EXPECT_GE(ring_db - lumen_db, 15.0) << "vessel " << l;
  }
  EXPECT_GE(vessels, 1);
}

}  // namespace
}  // namespace bifurc
