// Scenario YAML with --set overrides (tools/scenario.h ParseScenario, tools/runner.h
// ValidateForRun). Input: the scenario text; after a line "#--set", one KEY=VALUE override per
// line. Property: the resolved scenario (scenario.resolved.yaml, which "reproduces the run")
// loads again and resolves to the same text.
#include "pipeline/check.h"
#include "tests/fuzz/fuzz_check.h"
#include "tools/runner.h"
#include "tools/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  std::string text = fuzz::Text(data, size);
  std::vector<std::string> sets;
  const std::string marker = "#--set\n";
  const size_t at = text.find(marker);
  if (at != std::string::npos) {
    std::string rest = text.substr(at + marker.size());
    text.resize(at);
    size_t start = 0;
    while (start <= rest.size() && sets.size() < 16) {
      const size_t nl = rest.find('\n', start);
      const std::string line = rest.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
      if (!line.empty()) sets.push_back(line);
      if (nl == std::string::npos) break;
      start = nl + 1;
    }
  }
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
