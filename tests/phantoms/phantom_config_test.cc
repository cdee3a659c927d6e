// Tests of phantoms/phantom_config.h: strict loading, presets, validation text, round trips.
#include "phantoms/phantom_config.h"

#include <gtest/gtest.h>

namespace bifurc {
namespace {

PhantomConfig Load(const std::string& text, const std::vector<std::string>& overrides = {}) {
  YamlSource source{"test.yaml", {}, {}};
  YAML::Node root = ParseYamlText(text, "test.yaml");
  for (const auto& o : overrides) ApplyOverride(&root, o, &source);
  PhantomConfig c;
  ReadConfig(root["phantom"], "phantom", &source, &c);
  return c;
}

std::string ErrorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    Load(text, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PhantomConfig, EveryPresetValidates) {
  for (auto p : {PhantomPreset::kHuman, PhantomPreset::kPig, PhantomPreset::kPhantom})
    EXPECT_NO_THROW(PresetPhantomConfig(p).Validate()) << EnumName(p);
}

TEST(PhantomConfig, PresetKeyResetsOtherFieldsThenKeysApply) {
  const PhantomConfig pig = Load("phantom:\n  preset: pig\n");
  EXPECT_EQ(pig.preset, PhantomPreset::kPig);
  EXPECT_DOUBLE_EQ(pig.artery.cfa_diameter_mm.mean, 4.6);
  const PhantomConfig pig2 =
      Load("phantom:\n  preset: pig\n  artery:\n    cfa_diameter_mm: {mean: 5, sd: 0, min: 5, max: 5}\n");
  EXPECT_DOUBLE_EQ(pig2.artery.cfa_diameter_mm.mean, 5);
  EXPECT_DOUBLE_EQ(pig2.vein.cfv_width_mm.mean, 7);  // still pig
  const PhantomConfig ph = Load("phantom: {}\n", {"phantom.preset=phantom"});
  EXPECT_FALSE(ph.bone.enabled);
  EXPECT_EQ(ph.tissue.fat_material, "phantom_gel");
}

TEST(PhantomConfig, LoadSaveLoadRoundTrip) {
  for (auto p : {PhantomPreset::kHuman, PhantomPreset::kPig, PhantomPreset::kPhantom}) {
    PhantomConfig a = PresetPhantomConfig(p);
    a.artery.cfa_depth_mm = {17.25, 2, 10, 30};
    a.plaque.enabled = true;
    a.insertion_range_mm = {22, 44};
    YAML::Node root;
    root["phantom"] = YamlWriter::Write(a);
    const std::string text = EmitYaml(root);
    const PhantomConfig b = Load(text);
    YAML::Node again;
    again["phantom"] = YamlWriter::Write(b);
    EXPECT_EQ(EmitYaml(again), text);
    EXPECT_DOUBLE_EQ(b.artery.cfa_depth_mm.mean, 17.25);
    EXPECT_EQ(b.preset, p);
  }
}

TEST(PhantomConfig, UnknownKeyAndBadValuesNameFileKeyValue) {
  EXPECT_EQ(ErrorOf("phantom:\n  artery:\n    cfa_width_mm: 3\n"),
            "test.yaml:3:5: phantom.artery.cfa_width_mm: unknown key (known keys here: "
            "cfa_diameter_mm, aspect_ratio, cfa_depth_mm, cfa_slope_deg, cfa_length_mm, "
            "sfa_diameter_ratio, pfa_diameter_ratio, sfa_angle_deg, pfa_angle_deg, "
            "sfa_azimuth_deg, pfa_azimuth_deg, pfa_length_mm)");
  EXPECT_EQ(ErrorOf("phantom:\n  preset: cow\n"),
            "test.yaml:2:11: phantom.preset: must be one of human | pig | phantom (got cow)");
  EXPECT_EQ(ErrorOf("phantom:\n  mesh:\n    facet_distance_mm: 0\n"),
            "test.yaml:3:24: phantom.mesh.facet_distance_mm: must be in [0.001, 1] (got 0)");
}

TEST(PhantomConfig, ValidationErrorsPinned) {
  EXPECT_EQ(ErrorOf("phantom:\n  artery:\n    sfa_diameter_ratio: {mean: 1.1, sd: 0, min: 1.1, max: 1.1}\n"),
            "test.yaml:3:32: phantom.artery.sfa_diameter_ratio.mean: must be in (0, 1] (got 1.1)");
  EXPECT_EQ(ErrorOf("phantom:\n  vein:\n    cfv_width_mm: {mean: 30, sd: 1, min: 8, max: 18}\n"),
            "test.yaml:3:26: phantom.vein.cfv_width_mm.mean: must lie in [min, max] = [8, 18] "
            "(got 30)");
  EXPECT_EQ(ErrorOf("phantom:\n  insertion_range_mm: [50, 20]\n"),
            "test.yaml:2:23: phantom.insertion_range_mm: the near end must be below the far end "
            "(got [50, 20])");
  EXPECT_EQ(ErrorOf("phantom:\n  insertion_range_mm: [20, 90]\n"),
            "test.yaml:2:23: phantom.insertion_range_mm: the far end must be <= "
            "geometry.cranial_extent_mm + artery.cfa_length_mm.min = 80 mm (the parent artery "
            "ends there) (got [20, 90])");
}

}  // namespace
}  // namespace bifurc
