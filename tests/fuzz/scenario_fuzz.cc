// Scenario YAML with --set overrides, the whole scenario (tools/scenario.h ParseScenario,
// tools/runner.h ValidateForRun). Input: the scenario text; after a line "#--set", one
// KEY=VALUE override per line. Property: the resolved scenario (scenario.resolved.yaml, which
// "reproduces the run") loads again and resolves to the same text. The parser alone, many
// times faster, is `scenario_parse` (same inputs).
#include "pipeline/core/check.h"
#include "tests/fuzz/fuzz_check.h"
#include "tools/runner.h"
#include "tools/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  std::vector<std::string> sets;
  const std::string text = fuzz::ScenarioInput(data, size, &sets);
  Scenario s;
  try {
    s = ParseScenario(text, "fuzz.yaml", sets);
    ValidateForRun(s);
  } catch (const InputError&) {
    return 0;
  }
  const std::string resolved = ScenarioToYaml(s);
  Scenario back;
  try {
    back = ParseScenario(resolved, "scenario.resolved.yaml", {});
  } catch (const InputError& e) {
    FUZZ_CHECK(false, std::string("the resolved scenario does not load: ") + e.what());
  }
  FUZZ_CHECK(ScenarioToYaml(back) == resolved, "the resolved scenario resolves differently");
  return 0;
}
