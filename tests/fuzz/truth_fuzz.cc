// ground_truth.json (pipeline/scoring/truth.h ParseTruth): strict reading, and the truth as
// TruthToJson writes it reads back (the form result.json and ground_truth.json hold).
#include "pipeline/core/check.h"
#include "pipeline/scoring/truth.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  SweepTruth t;
  try {
    t = ParseTruth(fuzz::Text(data, size), "ground_truth.json");
  } catch (const InputError&) {
    return 0;
  }
  const std::string written = TruthToJson(t).dump();
  try {
    const SweepTruth back = ParseTruth(written, "written ground_truth.json");
    FUZZ_CHECK(back.bifurcations.size() == t.bifurcations.size(), "bifurcation count changed");
    FUZZ_CHECK(back.target == t.target, "target changed");
    FUZZ_CHECK(back.insertion.samples.size() == t.insertion.samples.size(), "insertion samples changed");
  } catch (const InputError& e) {
    FUZZ_CHECK(false, std::string("written truth does not read back: ") + e.what());
  }
  return 0;
}
