#include "tools/runner/scenario.h"

#include <gtest/gtest.h>

namespace bifurc {
namespace {

std::string ErrorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    ParseScenario(text, "s.yaml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(Scenario, DefaultScenarioLoadsAndRoundTrips) {
  const Scenario s = LoadScenario("scenarios/default.yaml", {});
  EXPECT_EQ(s.pipeline.preset, "pigs");
  const std::string text = ScenarioToYaml(s);
  const Scenario back = ParseScenario(text, "resolved", {});
  EXPECT_EQ(ScenarioToYaml(back), text);
}

TEST(Scenario, OverridesAndPresetLayering) {
  const Scenario s = ParseScenario("seed: 4\npipeline:\n  preset: phantom\n", "s.yaml",
                                   {"pipeline.delta_bd_mm=25", "seed=9"});
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.pipeline.delta_s_px, 23);  // from the phantom preset
  EXPECT_EQ(s.pipeline.delta_bd_mm, 25);
  EXPECT_EQ(ParseScenario("", "s.yaml", {"pipeline.preset=pig4"}).pipeline.delta_t_s, 0.1);
}

TEST(Scenario, StrictTopLevelAndNestedErrors) {
  EXPECT_EQ(ErrorOf("sede: 3\n").substr(0, 35), "s.yaml:1:1: sede: unknown key (know");
  EXPECT_EQ(ErrorOf("seed: -1\n"), "s.yaml:1:7: seed: must be in [0, 9007199254740992] (got -1)");
  EXPECT_EQ(ErrorOf("pipeline:\n  delta_t_s: 0\n"),
            "s.yaml:2:14: pipeline.delta_t_s: must be in (0, 3600] (got 0)");
  EXPECT_EQ(ErrorOf("", {"pipeline.delta_h_mm=high"}),
            "--set pipeline.delta_h_mm=high: pipeline.delta_h_mm: must be a number (got 'high')");
  EXPECT_EQ(ErrorOf("[1, 2]\n"), "s.yaml: a scenario must be a mapping of sections");
}

}  // namespace
}  // namespace bifurc
