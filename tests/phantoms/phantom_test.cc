// Tests of phantoms/phantom.h against closed forms: a straight round tube (volume, oblique
// section area, ray entry/exit, normals, distance), analytic layers and spheres, the label
// mask against the analytic circle and against CGAL's inside test, and mesh determinism.
#include "phantoms/phantom.h"

#include "phantoms/femoral_scene.h"

#include <gtest/gtest.h>

#include <random>

namespace bifurc {
namespace {

constexpr double kR = 0.004;      // tube radius (m)
constexpr double kDepth = 0.02;   // axis depth below the skin
constexpr double kLen = 0.08;     // axis from y = 0 to y = kLen

PhantomScene TubeScene() {
  PhantomScene s;
  VesselTree t;
  t.name = "tube";
  Vessel v{1, "T", VesselKind::kArtery, "blood", 0, {}};
  for (int i = 0; i <= 8; ++i) v.nodes.push_back({{0, kLen * i / 8, -kDepth}, kR, kR});
  t.vessels.push_back(v);
  s.trees.push_back(t);
  s.layers = {{101, "skin", "skin", 0, 0.002},
              {102, "fat", "fat", 0.002, 0.01},
              {103, "muscle", "muscle", 0.01, std::numeric_limits<double>::infinity()}};
  s.bones.push_back({201, "ball", "bone", {0.03, 0.04, -0.04}, 0.01, 0});
  s.scan_y_min_m = 0;
  s.scan_y_max_m = kLen;
  return s;
}

MeshConfig FineMesh() {
  MeshConfig m;
  m.facet_distance_mm = 0.02;
  m.facet_size_mm = 1.0;
  return m;
}

const Phantom& Tube() {
  static const Phantom p = Phantom::Build(TubeScene(), FineMesh());
  return p;
}

TEST(Phantom, TubeMeshIsClosedAndHasTheCapsuleVolume) {
  const MeshCheck c = Tube().CheckTreeMesh(0);
  EXPECT_TRUE(c.closed);
  EXPECT_TRUE(c.manifold);
  EXPECT_FALSE(c.self_intersecting);
  EXPECT_TRUE(c.outward);
  EXPECT_EQ(c.components, 1);
  const double expected = M_PI * kR * kR * kLen + 4.0 / 3.0 * M_PI * kR * kR * kR;
  EXPECT_NEAR(c.volume_m3, expected, 0.01 * expected);
  EXPECT_NEAR(MeshVolume(Tube().tree_mesh(0)), c.volume_m3, 1e-12);
}

TEST(Phantom, ObliqueCrossSectionHasTheEllipseArea) {
  for (double deg : {0.0, 30.0, 50.0}) {
    const double a = deg * M_PI / 180;
    const Eigen::Vector3d n(std::sin(a), std::cos(a), 0);
    const auto curves = Tube().CrossSection({0, 0.04, -kDepth}, n);
    ASSERT_EQ(curves.size(), 1u) << deg;
    const double expected = M_PI * kR * kR / std::cos(a);
    EXPECT_NEAR(curves[0].area_m2, expected, 0.01 * expected) << deg;
    EXPECT_EQ(curves[0].vessel_id, 1);
    for (const auto& p : curves[0].points_L) EXPECT_NEAR((p - Eigen::Vector3d(0, 0.04, -kDepth)).dot(n), 0, 1e-9);
  }
}

TEST(Phantom, RaysHitTheTubeAtTheAnalyticDistances) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 200; ++i) {
    // A ray perpendicular to the axis, at lateral offset b from it, starting 20 mm away.
    const double y = 0.01 + 0.06 * u(rng), phi = 2 * M_PI * u(rng), b = 0.9 * kR * (2 * u(rng) - 1);
    const Eigen::Vector3d radial(std::cos(phi), 0, std::sin(phi)), side(-std::sin(phi), 0, std::cos(phi));
    const Eigen::Vector3d origin = Eigen::Vector3d(0, y, -kDepth) + 0.02 * radial + b * side;
    const auto hits = Tube().CastRay(origin, -radial, 1.0, kRayVessels);
    ASSERT_EQ(hits.size(), 2u) << i;
    const double half = std::sqrt(kR * kR - b * b);
    EXPECT_NEAR(hits[0].distance_m, 0.02 - half, 5e-5);
    EXPECT_NEAR(hits[1].distance_m, 0.02 + half, 5e-5);
    EXPECT_TRUE(hits[0].entering);
    EXPECT_FALSE(hits[1].entering);
    EXPECT_EQ(hits[0].structure_id, 1);
    // Outward normals: the radial direction at the hit point (faceted: within a few degrees).
    for (const RayHit& h : hits) {
      Eigen::Vector3d expected = h.point_L - Eigen::Vector3d(0, h.point_L.y(), -kDepth);
      EXPECT_GT(h.normal_L.dot(expected.normalized()), 0.99);
      EXPECT_NEAR((h.point_L - (origin - radial * h.distance_m)).norm(), 0, 1e-12);
    }
  }
}

TEST(Phantom, RayThroughAMeshVertexIsReportedOnce) {
  const TriangleMesh& m = Tube().tree_mesh(0);
  int tested = 0;
  for (size_t i = 0; i < m.vertices.size() && tested < 50; i += 37) {
    const Eigen::Vector3d v = m.vertices[i];
    if (v.y() < 0.005 || v.y() > 0.075) continue;
    const Eigen::Vector3d out_dir = Eigen::Vector3d(v.x(), 0, v.z() + kDepth).normalized();
    const auto hits = Tube().CastRay(v + 0.01 * out_dir, -out_dir, 1.0, kRayVessels);
    EXPECT_EQ(hits.size(), 2u) << "vertex " << i;
    ++tested;
  }
  EXPECT_GT(tested, 10);
}

TEST(Phantom, LayerAndSphereHitsAreAnalytic) {
  // Straight down through the skin at x = 0.03 (misses the tube, crosses the ball).
  const auto hits = Tube().CastRay({0.03, 0.04, 0.01}, {0, 0, -1}, 0.1);
  ASSERT_EQ(hits.size(), 5u);
  const double expected[] = {0.01, 0.012, 0.02, 0.04, 0.06};
  const int ids[] = {101, 102, 103, 201, 201};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(hits[i].distance_m, expected[i], 1e-12) << i;
    EXPECT_EQ(hits[i].structure_id, ids[i]) << i;
  }
  EXPECT_TRUE(hits[3].entering);
  EXPECT_FALSE(hits[4].entering);
  EXPECT_NEAR(hits[3].normal_L.z(), 1, 1e-12);
  EXPECT_EQ(Tube().MaterialAt({0, 0.04, -kDepth}), "blood");
  EXPECT_EQ(Tube().MaterialAt({0.03, 0.04, -0.04}), "bone");
  EXPECT_EQ(Tube().MaterialAt({0.03, 0.04, -0.005}), "fat");
  EXPECT_EQ(Tube().MaterialAt({0.03, 0.04, 0.001}), "air");
  EXPECT_EQ(Tube().structure(102).kind, StructureKind::kLayer);
}

TEST(Phantom, InsideLabelAndDistance) {
  EXPECT_TRUE(Tube().Inside({0, 0.04, -kDepth}));
  EXPECT_FALSE(Tube().Inside({0, 0.04, -kDepth + 1.1 * kR}));
  EXPECT_EQ(Tube().LabelAt({0.001, 0.04, -kDepth}), 1);
  EXPECT_EQ(Tube().LabelAt({0.01, 0.04, -kDepth}), 0);
  EXPECT_NEAR(Tube().SignedDistance({0, 0.04, -kDepth}), -kR, 5e-5);
  EXPECT_NEAR(Tube().SignedDistance({0.01, 0.04, -kDepth}), 0.01 - kR, 5e-5);
}

// A transverse image plane at y: x_I = +x_L, y_I = -z_L (down), origin at the top-left pixel.
Eigen::Isometry3d TransversePlane(double y, double x0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  X.translation() << x0, y, 0;
  return X;
}

TEST(Phantom, LabelMaskMatchesTheCircleAndTheInsideTest) {
  const double sl = 0.1e-3, sa = 0.1e-3;
  const int w = 120, h = 300;
  const Eigen::Isometry3d X = TransversePlane(0.04, -0.006);
  const cv::Mat mask = Tube().LabelMask(X, w, h, sl, sa);
  ASSERT_EQ(mask.type(), CV_16UC1);
  ASSERT_EQ(mask.rows, h);
  ASSERT_EQ(mask.cols, w);
  int inside_count = 0, mismatches_inside_test = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3d p = X * Eigen::Vector3d(u * sl, v * sa, 0);
      const int label = mask.at<uint16_t>(v, u);
      const double r = std::hypot(p.x(), p.z() + kDepth);
      // Analytic circle, except within the mesh tolerance of the wall.
      if (std::abs(r - kR) > 6e-5) {
        EXPECT_EQ(label, r < kR ? 1 : 0) << u << "," << v;
      }
      // Brute force: CGAL's inside test on the same mesh, per pixel centre.
      if (label != Tube().LabelAt(p)) ++mismatches_inside_test;
      inside_count += label == 1;
    }
  }
  EXPECT_EQ(mismatches_inside_test, 0);
  EXPECT_NEAR(inside_count * sl * sa, M_PI * kR * kR, 0.02 * M_PI * kR * kR);
}

TEST(Phantom, ImagedDiameterIsRightToATenthOfAMillimetre) {
  // Fine pixels across the tube centre row: width of the label run vs 2 r.
  const double s = 0.01e-3;
  const int w = 1000;
  for (double y : {0.02, 0.037, 0.061}) {
    const Eigen::Isometry3d X = TransversePlane(y, -0.005);
    const cv::Mat mask = Tube().LabelMask(X, w, 2001, s, s);
    int run = 0;
    for (int u = 0; u < w; ++u) run += mask.at<uint16_t>(2000, u) == 1;  // v = 20 mm: the axis
    EXPECT_NEAR(run * s, 2 * kR, 0.1e-3) << y;
  }
}

// The issue asks the *default* resolution to image diameters right to 0.1 mm: same check on a
// tube meshed with the default MeshConfig, at many positions along it.
TEST(Phantom, DefaultResolutionImagesDiametersToATenthOfAMillimetre) {
  const Phantom p = Phantom::Build(TubeScene(), MeshConfig{});
  const double s = 0.01e-3;
  const int w = 1000;
  for (double y = 0.012; y < 0.07; y += 0.0043) {
    const cv::Mat mask = p.LabelMask(TransversePlane(y, -0.005), w, 2001, s, s);
    int run = 0;
    for (int u = 0; u < w; ++u) run += mask.at<uint16_t>(2000, u) == 1;
    EXPECT_NEAR(run * s, 2 * kR, 0.1e-3) << y;
  }
}

// Mesh bytes are NOT compared here: CGAL's Surface_mesher breaks exact ties in facet quality
// by memory address, so two builds in one process can differ (known problem, docs/phantoms.md).
// Scene determinism is tested in femoral_scene_test; mesh bytes across two CLI runs in
// tests/tools/cli_test.cc (CliPhantom).

}  // namespace
}  // namespace bifurc
