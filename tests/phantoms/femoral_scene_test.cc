// Tests of phantoms/femoral_scene.h: draws stay in bounds over thousands of seeds, the same
// seed gives the same anatomy, the frame-L conventions hold, impossible geometry is an error
// naming the parameter.
#include "phantoms/femoral_scene.h"
#include "tests/test_size.h"

#include <gtest/gtest.h>

namespace bifurc {
namespace {

// Walks the YAML of the original and the drawn config in parallel: every distribution's drawn
// value must lie inside the original's [min, max] and be fixed.
void ExpectDrawInside(const YAML::Node& orig, const YAML::Node& drawn, const std::string& path,
                      int* count) {
  if (!orig.IsMap()) return;
  if (orig["mean"] && orig["sd"] && orig["min"] && orig["max"]) {
    const double v = drawn["mean"].as<double>();
    EXPECT_GE(v, orig["min"].as<double>()) << path;
    EXPECT_LE(v, orig["max"].as<double>()) << path;
    EXPECT_EQ(drawn["sd"].as<double>(), 0) << path;
    ++*count;
    return;
  }
  for (auto it = orig.begin(); it != orig.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    ExpectDrawInside(it->second, drawn[key], path + "." + key, count);
  }
}

TEST(FemoralScene, DrawsStayInsideTheirBounds) {
  for (auto preset : {PhantomPreset::kHuman, PhantomPreset::kPig, PhantomPreset::kPhantom}) {
    const PhantomConfig c = PresetPhantomConfig(preset);
    const YAML::Node orig = YamlWriter::Write(c);
    std::mt19937_64 rng = PhantomRng(7);
    int count = 0;
    const int draws = testing_size::Size(2000, 300);  // fewer under the sanitizers
    for (int seed = 0; seed < draws; ++seed) {
      const PhantomConfig d = DrawParameters(c, &rng);
      ExpectDrawInside(orig, YamlWriter::Write(d), "phantom", &count);
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(count, draws * 30);
  }
}

TEST(FemoralScene, DrawIsATruncatedNormal) {
  // Mean and sd of many draws of N(10, 2) truncated far away match the normal's.
  std::mt19937_64 rng = PhantomRng(1);
  const Distribution d{10, 2, -100, 100};
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = Draw(d, &rng);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 10, 0.02);
  EXPECT_NEAR(sd, 2, 0.02);
  EXPECT_EQ(Draw(Distribution::Fixed(3.5), &rng), 3.5);
}

TEST(FemoralScene, SameSeedSameAnatomy) {
  const PhantomConfig c = PresetPhantomConfig(PhantomPreset::kHuman);
  const DrawnScene a = MakeFemoralScene(c, 42), b = MakeFemoralScene(c, 42),
                   other = MakeFemoralScene(c, 43);
  EXPECT_EQ(EmitYaml(YamlWriter::Write(a.parameters)), EmitYaml(YamlWriter::Write(b.parameters)));
  ASSERT_EQ(a.scene.trees.size(), b.scene.trees.size());
  for (size_t t = 0; t < a.scene.trees.size(); ++t)
    for (size_t v = 0; v < a.scene.trees[t].vessels.size(); ++v)
      for (size_t n = 0; n < a.scene.trees[t].vessels[v].nodes.size(); ++n)
        EXPECT_EQ(a.scene.trees[t].vessels[v].nodes[n].p_L, b.scene.trees[t].vessels[v].nodes[n].p_L);
  EXPECT_NE(EmitYaml(YamlWriter::Write(a.parameters)),
            EmitYaml(YamlWriter::Write(other.parameters)));
}

PhantomConfig FixedHuman() {
  PhantomConfig c = PresetPhantomConfig(PhantomPreset::kHuman);
  std::mt19937_64 rng(0);
  // Every distribution fixed at its mean: sd 0 draws return the mean.
  YAML::Node n = YamlWriter::Write(c);
  std::function<void(YAML::Node)> fix = [&](YAML::Node m) {
    if (!m.IsMap()) return;
    if (m["sd"]) m["sd"] = 0;
    for (auto it = m.begin(); it != m.end(); ++it) fix(it->second);
  };
  fix(n);
  YamlSource src{"fixed", {}, {}};
  PhantomConfig out;
  ReadConfig(n, "phantom", &src, &out);
  EXPECT_FALSE(HasRandomParameters(out));
  return out;
}

TEST(FemoralScene, FrameLConventions) {
  PhantomConfig c = FixedHuman();
  c.geometry.tortuosity_mm = Distribution::Fixed(0);  // straight CFA: the line test is exact
  const PhantomScene s = MakeFemoralScene(c, 1).scene;
  ASSERT_EQ(s.trees.size(), 2u);
  const Vessel& cfa = s.trees[0].vessels[0];
  EXPECT_EQ(cfa.name, "CFA");
  EXPECT_EQ(cfa.id, kCfaId);
  // The CFA centreline passes below the origin at the depth set, and runs along +y_L.
  const Eigen::Vector3d t = (cfa.nodes.back().p_L - cfa.nodes.front().p_L).normalized();
  const Eigen::Vector3d at0 = cfa.nodes.front().p_L - t * (cfa.nodes.front().p_L.y() / t.y());
  EXPECT_NEAR(at0.x(), 0, 1e-12);
  EXPECT_NEAR(at0.z(), -c.artery.cfa_depth_mm.mean * 1e-3, 1e-12);
  EXPECT_GT(t.y(), 0.99);
  // The vein is medial: x_L < 0 in the right-leg scene.
  EXPECT_EQ(s.trees[1].vessels[0].name, "CFV");
  EXPECT_LT(s.trees[1].vessels[0].nodes[0].p_L.x(), -0.005);
  // The PFA deviates laterally and deep (azimuth 40 deg): x > 0, z below the junction.
  const Vessel& pfa = s.trees[0].vessels[2];
  EXPECT_GT(pfa.nodes.back().p_L.x(), pfa.nodes.front().p_L.x());
  EXPECT_LT(pfa.nodes.back().p_L.z(), pfa.nodes.front().p_L.z());
  // Layers are contiguous from the skin down.
  ASSERT_EQ(s.layers.size(), 3u);
  EXPECT_EQ(s.layers[0].top_depth_m, 0);
  EXPECT_EQ(s.layers[1].top_depth_m, s.layers[0].bottom_depth_m);
  EXPECT_EQ(s.layers[2].material, "muscle");
}

TEST(FemoralScene, ImpossibleGeometryNamesTheParameter) {
  PhantomConfig c = FixedHuman();
  c.vein.medial_offset_mm = Distribution::Fixed(5);
  try {
    MakeFemoralScene(c, 1);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("phantom.vein.medial_offset_mm: the arterial and venous lumen walls come ", 0), 0u) << m;
    EXPECT_NE(m.find("less than geometry.min_vessel_gap_mm = 0.1 (got 5)"), std::string::npos) << m;
  }
  c = FixedHuman();
  c.artery.cfa_depth_mm = Distribution::Fixed(4);
  try {
    MakeFemoralScene(c, 1);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("phantom.artery.cfa_depth_mm: the CFA lumen comes within ", 0), 0u) << m;
  }
  c = FixedHuman();
  c.artery.cfa_depth_mm = Distribution::Fixed(48);
  c.bone.enabled = false;
  try {
    MakeFemoralScene(c, 1);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("below geometry.imaging_depth_mm = 50 (got 48)"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace bifurc
