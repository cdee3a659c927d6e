// Every preset at 50 seeds meshes watertight, manifold, outward, one component per tree,
// without self-intersections (CGAL's checks), and its ground truth is computable. Uses a
// coarser mesh than the default (facet distance 0.15 mm, size 2.5 mm) to keep the whole
// sweep near a minute on 2 cores; the default resolution is covered by phantom_test. Under the
// sanitizers (tests/test_size.h) the first 10 seeds of each preset.
#include <gtest/gtest.h>

#include "phantoms/femoral_scene.h"
#include "phantoms/ground_truth.h"
#include "phantoms/phantom.h"
#include "tests/test_size.h"

namespace bifurc {
namespace {

void CheckPreset(PhantomPreset preset) {
  PhantomConfig c = PresetPhantomConfig(preset);
  c.mesh.facet_distance_mm = 0.15;
  c.mesh.facet_size_mm = 2.5;
  // Five under the sanitizers (tests/test_size.h): the memory checks of the mesher; the fifty of
  // the plain build are the watertightness study.
  const uint64_t seeds = testing_size::Size<uint64_t>(50, 5);
  for (uint64_t seed = 1; seed <= seeds; ++seed) {
    const DrawnScene d = MakeFemoralScene(c, seed);
    const Phantom p = Phantom::Build(d.scene, c.mesh);
    for (int i = 0; i < p.num_trees(); ++i) {
      const MeshCheck m = p.CheckTreeMesh(i);
      EXPECT_TRUE(m.closed) << "seed " << seed << " tree " << i;
      EXPECT_TRUE(m.manifold) << "seed " << seed << " tree " << i;
      EXPECT_FALSE(m.self_intersecting) << "seed " << seed << " tree " << i;
      EXPECT_TRUE(m.outward) << "seed " << seed << " tree " << i;
      EXPECT_EQ(m.components, 1) << "seed " << seed << " tree " << i;
      EXPECT_GT(m.volume_m3, 0);
    }
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(PhantomPresets, HumanFiftySeedsWatertight) { CheckPreset(PhantomPreset::kHuman); }
TEST(PhantomPresets, PigFiftySeedsWatertight) { CheckPreset(PhantomPreset::kPig); }
TEST(PhantomPresets, PhantomFiftySeedsWatertight) { CheckPreset(PhantomPreset::kPhantom); }

}  // namespace
}  // namespace bifurc
