// Suite baselines (tools/suite.h CheckBaseline, CompareWithBaseline, RunRegressions, SuiteJUnit)
// against the regression suite (scenarios/suites/regression.yaml), whose baseline file seeds the
// corpus. A baseline that passes CheckBaseline must be usable by everything after the runs.
#include "pipeline/core/check.h"
#include "pipeline/core/strict_json.h"
#include "tests/fuzz/fuzz_check.h"
#include "tools/suite.h"

namespace {
const bifurc::Suite& RegressionSuite() {
  static const bifurc::Suite s = bifurc::LoadSuite(BIFURC_SOURCE_DIR "/scenarios/suites/regression.yaml", {});
  return s;
}

std::vector<bifurc::SuiteRunResult> Results(const bifurc::Suite& suite) {
  std::vector<bifurc::SuiteRunResult> runs;
  for (const bifurc::SuiteRun& run : suite.runs) {
    bifurc::SuiteRunResult r;
    r.run = run;
    r.metrics = {{"target_covered", true},        {"target_found", true},
                 {"target_bifurcation_error_mm", 1.5}, {"junction_error_mm", 4.0},
                 {"true_positives", 1},           {"false_positives", 0},
                 {"false_negatives", 0},          {"success", true},
                 {"insertion_range_available", true}, {"insertion_hit", run.seed % 2 == 0},
                 {"insertion_distance_to_range_mm", 0.0}, {"mean_iou", 0.9}, {"mean_dice", 0.95}};
    r.seconds = 1;
    runs.push_back(r);
  }
  return runs;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  const Suite& suite = RegressionSuite();
  static const std::vector<SuiteRunResult> runs = Results(suite);
  nlohmann::json baseline;
  try {
    baseline = ParseJsonStrict(std::string(reinterpret_cast<const char*>(data), size), "baseline.json");
    CheckBaseline(suite, baseline, "baseline.json");
  } catch (const InputError&) {
    return 0;
  }
  // Checked before the runs: nothing after them may fail on this baseline.
  try {
    CompareWithBaseline(suite, runs, baseline, "baseline.json");
    for (const SuiteRunResult& r : runs) RunRegressions(r, baseline["runs"][r.run.id], suite);
    SuiteJUnit(suite, runs, &baseline);
  } catch (const InputError& e) {
    FUZZ_CHECK(false, std::string("a checked baseline failed after the runs: ") + e.what());
  }
  return 0;
}
