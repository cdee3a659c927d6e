// sweep.yaml (pipeline/core/recorded_sweep.h ParseSweepHeader): strict loading, and the header a
// recorded sweep is written with reads back to the same header.
#include "pipeline/core/check.h"
#include "pipeline/core/recorded_sweep.h"
#include "pipeline/core/yaml_archive.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  SweepHeader h;
  try {
    h = ParseSweepHeader(fuzz::Text(data, size), "sweep.yaml");
  } catch (const InputError&) {
    return 0;
  }
  const std::string written = EmitYaml(YamlWriter::Write(h));
  SweepHeader back;
  try {
    back = ParseSweepHeader(written, "written sweep.yaml");
  } catch (const InputError& e) {
    FUZZ_CHECK(false, std::string("a written header does not read back: ") + e.what());
  }
  FUZZ_CHECK(EmitYaml(YamlWriter::Write(back)) == written, "header round trip changed it:\n" + written);
  return 0;
}
