// Suite files (tools/suite.h ParseSuite). Scenario paths resolve against scenarios/suites/ of
// the source tree, so `../default.yaml` (as in the regression suite) names a real scenario.
#include "pipeline/core/check.h"
#include "tests/fuzz/fuzz_check.h"
#include "tools/suite.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  try {
    const Suite s = ParseSuite(fuzz::Text(data, size), "fuzz_suite.yaml", BIFURC_SOURCE_DIR "/scenarios/suites", {});
    FUZZ_CHECK(!s.runs.empty(), "a suite without runs was accepted");
  } catch (const InputError&) {
  }
  return 0;
}
