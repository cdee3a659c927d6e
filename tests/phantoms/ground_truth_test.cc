// Tests of phantoms/ground_truth.h: the carina of a symmetric Y against the closed form
// (r + k/4) / sin(theta), and the insertion range of a straight parent.
#include "phantoms/ground_truth.h"

#include <gtest/gtest.h>

namespace bifurc {
namespace {

// Parent along +y to J = (0, 0, -20 mm); branches at +-theta in the x-y plane, all radius r.
VesselTree SymmetricY(double theta_deg, double r, double blend) {
  VesselTree t;
  t.name = "y";
  t.blend_m = blend;
  const Eigen::Vector3d J(0, 0, -0.02);
  const double th = theta_deg * M_PI / 180;
  Vessel p{1, "P", VesselKind::kArtery, "blood", 0, {}};
  for (int i = 0; i <= 6; ++i) p.nodes.push_back({J + Eigen::Vector3d(0, -0.06 + 0.01 * i, 0), r, r});
  Vessel a{2, "A", VesselKind::kArtery, "blood", 1, {}};
  Vessel b{3, "B", VesselKind::kArtery, "blood", 1, {}};
  a.nodes = {{J, r, r}, {J + 0.05 * Eigen::Vector3d(std::sin(th), std::cos(th), 0), r, r}};
  b.nodes = {{J, r, r}, {J + 0.05 * Eigen::Vector3d(-std::sin(th), std::cos(th), 0), r, r}};
  t.vessels = {p, a, b};
  t.junctions.push_back({"y_junction", 1, {2, 3}});
  return t;
}

TEST(GroundTruth, CarinaOfSymmetricYIsWhereGeometrySays) {
  for (double theta : {20.0, 30.0, 45.0}) {
    for (double k : {0.0, 0.001}) {
      const double r = 0.003;
      const VesselTree t = SymmetricY(theta, r, k);
      double offset = 0;
      const Eigen::Vector3d c = FindCarina(t, t.junctions[0], 0.05e-3, &offset);
      const double expected = (r + k / 4) / std::sin(theta * M_PI / 180);
      EXPECT_NEAR(offset, expected, 0.1e-3) << theta << " " << k;
      EXPECT_NEAR(c.x(), 0, 0.1e-3);
      EXPECT_NEAR(c.y(), expected, 0.1e-3);
      EXPECT_NEAR(c.z(), -0.02, 0.1e-3);
    }
  }
}

// A narrow Y whose branches end (the scene's edge) before their lumens part: the split at
// r / sin(20 deg) = 8.8 mm lies beyond branches 5 mm long (4.7 mm along the parent), so the
// carina is taken in the last plane both cross, midway between their centres. It threw before.
TEST(GroundTruth, CarinaBeyondTheSceneIsInTheLastPlaneBothBranchesCross) {
  VesselTree t = SymmetricY(20, 0.003, 0);
  const double th = 20 * M_PI / 180;
  const Eigen::Vector3d J(0, 0, -0.02);
  t.vessels[1].nodes.back().p_L = J + 0.005 * Eigen::Vector3d(std::sin(th), std::cos(th), 0);
  t.vessels[2].nodes.back().p_L = J + 0.005 * Eigen::Vector3d(-std::sin(th), std::cos(th), 0);
  double offset = 0;
  const Eigen::Vector3d c = FindCarina(t, t.junctions[0], 0.05e-3, &offset);
  EXPECT_NEAR(offset, 0.005 * std::cos(th), 1e-9);
  EXPECT_NEAR(c.x(), 0, 1e-9);
  EXPECT_NEAR(c.y(), 0.005 * std::cos(th), 1e-9);
  EXPECT_NEAR(c.z(), -0.02, 1e-9);
}

TEST(GroundTruth, InsertionRangeAlongAStraightParent) {
  PhantomScene s;
  s.trees.push_back(SymmetricY(30, 0.003, 0.001));
  const GroundTruth gt = ComputeGroundTruth(s, {0.02, 0.05}, 0.001);
  EXPECT_EQ(gt.insertion_vessel, "P");
  // From the junction: arc length above it (the parent runs along -y from the junction at 0).
  const InsertionRangeTruth& j = gt.insertion_from_junction;
  ASSERT_EQ(j.samples.size(), 31u);
  EXPECT_TRUE(j.available);
  EXPECT_FALSE(j.clipped);
  for (const InsertionSample& x : j.samples) {
    EXPECT_NEAR(x.p_L.y(), -x.cranial_distance_m, 1e-12);
    EXPECT_NEAR(x.p_L.z(), -0.02, 1e-12);
    EXPECT_DOUBLE_EQ(x.radius_m, 0.003);
  }
  EXPECT_DOUBLE_EQ(j.samples.front().cranial_distance_m, 0.02);
  EXPECT_NEAR(j.samples.back().cranial_distance_m, 0.05, 1e-12);
  // From the carina, which lies (r + k/4) / sin(30 deg) = 6.5 mm distal of the junction.
  const double offset = gt.bifurcations[0].carina_offset_m;
  EXPECT_NEAR(offset, 0.0065, 0.1e-3);
  const InsertionRangeTruth& c = gt.insertion;
  EXPECT_EQ(c.reference, "carina");
  ASSERT_EQ(c.samples.size(), 31u);
  for (const InsertionSample& x : c.samples) EXPECT_NEAR(x.p_L.y(), -(x.cranial_distance_m - offset), 1e-12);
  ASSERT_EQ(gt.bifurcations.size(), 1u);
  EXPECT_EQ(gt.bifurcations[0].parent, "P");
  EXPECT_EQ(gt.bifurcations[0].branches[1], "B");
  EXPECT_NEAR(gt.bifurcations[0].junction_L.z(), -0.02, 1e-15);
}

TEST(GroundTruth, RangeIsClippedAtTheCranialEnd) {
  PhantomScene s;
  s.trees.push_back(SymmetricY(30, 0.003, 0.001));  // parent: 60 mm above the junction
  const double offset = 0.0065;                      // carina offset, closed form (above)
  // The centreline's own end.
  GroundTruth gt = ComputeGroundTruth(s, {0.02, 0.07}, 0.001);
  EXPECT_TRUE(gt.insertion_from_junction.clipped);
  EXPECT_NEAR(gt.insertion_from_junction.far_m, 0.060, 1e-6);
  EXPECT_NEAR(gt.insertion_from_junction.samples.back().p_L.y(), -0.060, 1e-6);
  EXPECT_NEAR(gt.insertion.far_m, 0.060 + offset, 0.1e-3);
  // A ligament plane 30 mm above the junction.
  gt = ComputeGroundTruth(s, {0.02, 0.05}, 0.001, -0.030);
  EXPECT_TRUE(gt.insertion_from_junction.clipped && gt.insertion_from_junction.available);
  EXPECT_NEAR(gt.insertion_from_junction.far_m, 0.030, 1e-6);
  EXPECT_NEAR(gt.insertion.far_m, 0.030 + offset, 0.1e-3);
  for (const InsertionSample& x : gt.insertion.samples) EXPECT_GE(x.p_L.y(), -0.030 - 1e-9);
  // 10 mm above the junction: no safe range from either reference.
  gt = ComputeGroundTruth(s, {0.02, 0.05}, 0.001, -0.010);
  EXPECT_FALSE(gt.insertion_from_junction.available);
  EXPECT_FALSE(gt.insertion.available);
}

}  // namespace
}  // namespace bifurc
