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

}  // namespace
}  // namespace bifurc
