#include "pipeline/method/pipeline_config.h"

#include <gtest/gtest.h>

namespace bifurc {
namespace {

PipelineConfig Load(const std::string& text, const std::string& preset = "pigs") {
  YamlSource src{"p.yaml", {}, {}};
  const YAML::Node root = ParseYamlText(text, "p.yaml");
  return ReadPipelineConfig(root["pipeline"], "pipeline", preset, &src);
}

std::string ConfigErrorOf(const std::string& text) {
  try {
    Load(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(PipelineConfig, PresetsFollowThePaperTable) {
  const PipelineConfig pigs = PipelinePreset("pigs");
  EXPECT_EQ(pigs.delta_n_px, 3);
  EXPECT_EQ(pigs.delta_s_px, 6);
  EXPECT_EQ(pigs.delta_td_mm, 100);
  EXPECT_EQ(pigs.delta_h_mm, 200);
  EXPECT_EQ(pigs.delta_theta_deg, 10);
  EXPECT_EQ(pigs.delta_sd_mm, 10);
  EXPECT_EQ(pigs.delta_t_s, 0.01);
  EXPECT_EQ(pigs.delta_bd_mm, 10);
  const PipelineConfig phantom = PipelinePreset("phantom");
  EXPECT_EQ(phantom.delta_n_px, 8);
  EXPECT_EQ(phantom.delta_s_px, 23);
  EXPECT_EQ(phantom.delta_bd_mm, 40);
  const PipelineConfig pig4 = PipelinePreset("pig4");
  EXPECT_EQ(pig4.delta_t_s, 0.1);
  EXPECT_EQ(pig4.delta_bd_mm, 20);
  EXPECT_EQ(pig4.delta_s_px, 6);
}

TEST(PipelineConfig, FileStartsFromItsPresetThenItsKeys) {
  const PipelineConfig c = Load("pipeline:\n  preset: phantom\n  delta_bd_mm: 33\n");
  EXPECT_EQ(c.preset, "phantom");
  EXPECT_EQ(c.delta_s_px, 23);
  EXPECT_EQ(c.delta_bd_mm, 33);
  EXPECT_EQ(Load("", "pig4").delta_t_s, 0.1);
}

TEST(PipelineConfig, ValidationErrorsNameTheKey) {
  EXPECT_EQ(ConfigErrorOf("pipeline:\n  preset: cows\n"),
            "p.yaml:2:11: pipeline.preset: must be one of pigs | phantom | pig4 (got cows)");
  // A control character in the value is shown escaped: the error stays one line (fuzzing,
  // tests/fuzz/corpus/scenario/regression-nul-in-pipeline-preset.yaml).
  const std::string nul = ConfigErrorOf(std::string("pipeline:\n  preset: \"ph\\0n\\ntom\"\n"));
  EXPECT_EQ(nul.find('\n'), std::string::npos) << nul;
  EXPECT_EQ(nul.find('\0'), std::string::npos) << nul;
  EXPECT_NE(nul.find("pipeline.preset: must be one of"), std::string::npos) << nul;
  EXPECT_EQ(ConfigErrorOf("pipeline:\n  delta_n_px: 7\n"),
            "p.yaml:2:15: pipeline.delta_n_px: must be below delta_s_px (segments are eroded to "
            "below delta_s_px before the noise test) (got 7)");
  EXPECT_EQ(ConfigErrorOf("pipeline:\n  delta_theta_deg: 95\n"),
            "p.yaml:2:20: pipeline.delta_theta_deg: must be in [0, 90] (got 95)");
  EXPECT_EQ(ConfigErrorOf("pipeline:\n  erosion_rule: dilate\n"),
            "p.yaml:2:17: pipeline.erosion_rule: must be one of erode | box_threshold (got dilate)");
  EXPECT_EQ(ConfigErrorOf("pipeline:\n  delta_t: 0.1\n").substr(0, 45),
            "p.yaml:2:3: pipeline.delta_t: unknown key (kn");
}

TEST(PipelineConfig, LoadSaveLoadRoundTrip) {
  PipelineConfig c = PipelinePreset("phantom");
  c.erosion_rule = ErosionRule::kBoxThreshold;
  c.erosion_stop = ErosionStop::kGlobal;
  c.closest_distance = ClosestDistance::kSquared;
  c.gating = TrackGating::kForbidInCost;
  c.bifurcation_point = BifurcationPoint::kMeanOfPairs;
  c.cranial = CranialDirection::kLater;
  c.bbox_margin_mm = 2.5;
  YAML::Node root;
  root["pipeline"] = YamlWriter::Write(c);
  const std::string text = EmitYaml(root);
  const PipelineConfig back = Load(text);
  EXPECT_EQ(EmitYaml(YamlWriter::Write(back)), EmitYaml(YamlWriter::Write(c)));
  EXPECT_EQ(back.erosion_rule, ErosionRule::kBoxThreshold);
  EXPECT_EQ(back.delta_s_px, 23);
}

}  // namespace
}  // namespace bifurc
