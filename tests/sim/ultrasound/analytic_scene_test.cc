#include "sim/ultrasound/analytic_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/core/check.h"

namespace bifurc {
namespace {

TEST(AnalyticScene, CylinderCrossingsMatchClosedForm) {
  // A vessel along y_L, lumen radius 4 mm + 1 mm wall, centre 15 mm deep, under muscle.
  AnalyticScene scene(Tissue::kGel);
  scene.AddLayerBelow(0, Tissue::kMuscle).AddVessel({0, 0, -0.015}, {0, 1, 0}, 0.004, 0.001, 7);
  std::vector<Interface> hits;
  const double x = 0.002;  // ray offset from the axis
  scene.CastRay({x, 0.01, 0.001}, {0, 0, -1}, 0.05, &hits);
  ASSERT_EQ(hits.size(), 5u);
  const double wall = std::sqrt(0.005 * 0.005 - x * x), lumen = std::sqrt(0.004 * 0.004 - x * x);
  const double expect[] = {0.001, 0.016 - wall, 0.016 - lumen, 0.016 + lumen, 0.016 + wall};
  const Tissue after[] = {Tissue::kMuscle, Tissue::kVesselWall, Tissue::kBlood, Tissue::kVesselWall,
                          Tissue::kMuscle};
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(hits[k].distance_m, expect[k], 1e-12) << k;
    EXPECT_EQ(hits[k].after, after[k]) << k;
    if (k > 0) {
      EXPECT_EQ(hits[k].before, after[k - 1]) << k;
    }
  }
  // The normal at the lumen entry is radial: (x, 0, lumen) / r up to sign.
  EXPECT_NEAR(std::abs(hits[2].normal_L.dot(Eigen::Vector3d(x, 0, lumen) / 0.004)), 1, 1e-9);
}

TEST(AnalyticScene, RayCastAgreesWithPointQueries) {
  AnalyticScene scene(Tissue::kGel);
  scene.AddLayerBelow(0, Tissue::kSkin)
      .AddLayerBelow(0.002, Tissue::kFat)
      .AddLayerBelow(0.006, Tissue::kMuscle)
      .AddVessel({0.003, 0, -0.02}, Eigen::Vector3d(0.2, 1, 0.1), 0.004, 0.0008, 1)
      .AddSphere({-0.004, 0.001, -0.03}, 0.005, Tissue::kBone);
  // Brute force: sample the tissue along each ray at 1 um and compare with the crossings.
  for (double x : {-0.008, -0.004, 0.0, 0.002, 0.005}) {
    const Eigen::Vector3d o(x, 0.0005, 0.0005), d(0, 0, -1);
    std::vector<Interface> hits;
    scene.CastRay(o, d, 0.045, &hits);
    size_t h = 0;
    Tissue prev = scene.TissueAt(o);
    for (double t = 1e-6; t < 0.045; t += 1e-6) {
      const Tissue cur = scene.TissueAt(o + t * d);
      if (cur != prev) {
        ASSERT_LT(h, hits.size()) << "x=" << x << " t=" << t;
        EXPECT_NEAR(hits[h].distance_m, t, 1.01e-6);
        EXPECT_EQ(hits[h].before, prev);
        EXPECT_EQ(hits[h].after, cur);
        ++h;
        prev = cur;
      }
    }
    EXPECT_EQ(h, hits.size()) << "x=" << x;
  }
}

TEST(AnalyticScene, LabelsOnlyTheLumen) {
  AnalyticScene scene(Tissue::kMuscle);
  scene.AddVessel({0, 0, -0.01}, {0, 1, 0}, 0.003, 0.001, 5);
  EXPECT_EQ(scene.LabelAt({0, 0, -0.01}), 5);
  EXPECT_EQ(scene.LabelAt({0.0035, 0, -0.01}), 0);  // wall
  EXPECT_EQ(scene.TissueAt({0.0035, 0, -0.01}), Tissue::kVesselWall);
  EXPECT_EQ(scene.LabelAt({0.005, 0, -0.01}), 0);
}

TEST(TissueNames, RoundTripAndUnknownNameError) {
  for (int i = 0; i < kNumTissues; ++i)
    EXPECT_EQ(static_cast<int>(TissueFromName(TissueName(static_cast<Tissue>(i)), "x")), i);
  try {
    TissueFromName("cartilage", "phantom structure 7");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "phantom structure 7: unknown material, must be one of gel | water | air | skin | fat | "
              "muscle | vessel_wall | blood | bone | plaque | phantom_skin | phantom_gel | phantom_fluid | "
              "phantom_inclusion | lymph_node | node_hilum | nerve | fascia | steel (got cartilage)");
  }
}

}  // namespace
}  // namespace bifurc
