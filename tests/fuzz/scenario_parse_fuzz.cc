// The scenario parser alone (tools/scenario.h ParseScenario: yaml-cpp, --set overrides, the
// strict reader of every section with its ranges, presets and Validate()s), without what makes
// `scenario` slow: ValidateForRun (which loads the learned model) and the round trip of the
// whole resolved scenario (emit, parse and emit again some 20 KB of YAML per accepted input).
// Same inputs as `scenario` (its corpus). Property: a refused input gives one line that starts
// with the file name or the --set naming it, as a user sees it.
#include "pipeline/core/check.h"
#include "tests/fuzz/fuzz_check.h"
#include "tools/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  std::vector<std::string> sets;
  const std::string text = fuzz::ScenarioInput(data, size, &sets);
  try {
    ParseScenario(text, "fuzz.yaml", sets);
  } catch (const InputError& e) {
    const std::string m = e.what();
    FUZZ_CHECK(m.rfind("fuzz.yaml", 0) == 0 || m.rfind("--set ", 0) == 0, "message without its place: " + m);
    FUZZ_CHECK(m.find('\n') == std::string::npos, "message of more than one line: " + m);
  }
  return 0;
}
