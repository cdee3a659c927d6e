// Tests of phantoms/vessel_tree.h against closed forms: the field of a round tube is the
// signed distance; an elliptical lumen's zero set is the ellipse; smooth min at a = b.
#include "phantoms/vessel_tree.h"

#include <gtest/gtest.h>

#include <random>

namespace bifurc {
namespace {

VesselTree Tube(double r_w, double r_h, double length) {
  VesselTree t;
  t.name = "tube";
  Vessel v{1, "T", VesselKind::kArtery, "blood", 0, {}};
  for (int i = 0; i <= 10; ++i) v.nodes.push_back({{0, length * i / 10, -0.02}, r_w, r_h});
  t.vessels.push_back(v);
  return t;
}

TEST(SmoothMin, ClosedForm) {
  EXPECT_DOUBLE_EQ(SmoothMin(1, 3, 1), 1);
  EXPECT_DOUBLE_EQ(SmoothMin(2, 2, 1), 2 - 0.25);
  EXPECT_DOUBLE_EQ(SmoothMin(2, 2, 0), 2);
  EXPECT_LE(SmoothMin(0.3, 0.5, 1), 0.3);
}

TEST(TreeField, RoundTubeIsSignedDistance) {
  const TreeField f(Tube(0.003, 0.003, 0.1));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.01, 0.01), y(0.005, 0.095);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d p(u(rng), y(rng), -0.02 + u(rng));
    const double expected = std::hypot(p.x(), p.z() + 0.02) - 0.003;
    EXPECT_NEAR(f(p), expected, 1e-12);
  }
  // Rounded cap beyond the end: distance to the end point minus r.
  EXPECT_NEAR(f({0, 0.11, -0.02}), 0.01 - 0.003, 1e-12);
}

TEST(TreeField, EllipseZeroSetAndNearestVessel) {
  const TreeField f(Tube(0.005, 0.002, 0.1));
  for (int k = 0; k < 36; ++k) {
    const double a = 2 * M_PI * k / 36;
    const Eigen::Vector3d p(0.005 * std::cos(a), 0.05, -0.02 + 0.002 * std::sin(a));
    EXPECT_NEAR(f(p), 0, 1e-12);
  }
  EXPECT_LT(f({0.0049, 0.05, -0.02}), 0);
  EXPECT_GT(f({0, 0.05, -0.02 + 0.0021}), 0);
  EXPECT_EQ(f.NearestVesselId({0, 0.05, -0.02}), 1);
}

TEST(TreeField, BinnedFieldMatchesBruteForceNearTheSurface) {
  // Two vessels; compare the (accelerated) tree field with the smooth min of the per-vessel
  // values computed without acceleration.
  VesselTree t = Tube(0.003, 0.003, 0.1);
  t.blend_m = 0.001;
  Vessel b{2, "B", VesselKind::kArtery, "blood", 1, {}};
  b.nodes = {{{0, 0.1, -0.02}, 0.0025, 0.0025}, {{0.03, 0.15, -0.02}, 0.0025, 0.0025}};
  t.vessels.push_back(b);
  const TreeField f(t);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-0.01, 0.04), y(-0.01, 0.16), z(-0.03, -0.01);
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    const double brute = SmoothMin(f.VesselValue(0, p), f.VesselValue(1, p), 0.001);
    if (brute < 0.004) {
      EXPECT_NEAR(f(p), brute, 1e-12);
    }
    EXPECT_EQ(f(p) < 0, brute < 0);
  }
}

// The accelerated field skips segments and whole vessels only on proof: near the surface its
// value must be, bit for bit, the smooth-min fold over the vessels of the plain minimum over
// every segment. Each segment's own value comes from a one-segment tree (whose field is that
// segment's value wherever it is below the far value), so the reference shares no pruning.
TEST(TreeField, SkippedSegmentsAndVesselsChangeNoBit) {
  VesselTree t;
  t.name = "y";
  t.blend_m = 0.001;
  // A tapered elliptical parent and two branches that leave it at a junction, like the femoral
  // trees: the regions where one, two or three vessels matter.
  Vessel parent{1, "P", VesselKind::kArtery, "blood", 0, {}};
  for (int i = 0; i <= 8; ++i)
    parent.nodes.push_back({{0.0005 * i, -0.04 + 0.005 * i, -0.02 - 0.0002 * i}, 0.0035 - 0.0001 * i, 0.003});
  const Eigen::Vector3d j = parent.nodes.back().p_L;
  Vessel a{2, "A", VesselKind::kArtery, "blood", 1, {}}, b{3, "B", VesselKind::kArtery, "blood", 1, {}};
  for (int i = 0; i <= 8; ++i) {
    a.nodes.push_back({j + Eigen::Vector3d(0.0004 * i, 0.005 * i, 0.0003 * i), 0.003, 0.0026});
    b.nodes.push_back({j + Eigen::Vector3d(0.0022 * i, 0.0045 * i, -0.0012 * i), 0.0024, 0.0016 + 0.00005 * i});
  }
  t.vessels = {parent, a, b};
  const TreeField f(t);
  std::vector<std::pair<int, TreeField>> pieces;  // vessel index, one-segment field
  for (int vi = 0; vi < 3; ++vi)
    for (size_t i = 0; i + 1 < t.vessels[vi].nodes.size(); ++i) {
      VesselTree one;
      one.name = "one";
      one.blend_m = 0;
      Vessel v = t.vessels[vi];
      v.nodes = {t.vessels[vi].nodes[i], t.vessels[vi].nodes[i + 1]};
      one.vessels = {v};
      pieces.emplace_back(vi, TreeField(one));
    }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(-0.01, 0.03), y(-0.045, 0.045), z(-0.035, -0.005);
  int compared = 0;
  for (int i = 0; i < 60000; ++i) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    double v[3] = {1, 1, 1};
    for (const auto& [vi, piece] : pieces) v[vi] = std::min(v[vi], piece(p));
    const double brute = SmoothMin(SmoothMin(v[0], v[1], t.blend_m), v[2], t.blend_m);
    if (brute > 0.002) continue;  // near the surface and inside: every piece is exact there
    ++compared;
    ASSERT_EQ(f(p), brute) << "at " << p.transpose();
    for (int vi = 0; vi < 3; ++vi) {
      if (v[vi] < 0.002) {
        ASSERT_EQ(f.VesselValue(vi, p), v[vi]) << "vessel " << vi << " at " << p.transpose();
      }
    }
  }
  EXPECT_GT(compared, 4000);
}

}  // namespace
}  // namespace bifurc
