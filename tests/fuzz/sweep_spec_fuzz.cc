// Sweep parameter specs (tools/sweep_spec.h): `--param KEY=SPEC` as the first line of the input,
// more --param lines after it. Every accepted spec expands to a bounded, non-empty grid or is a
// distribution; a Latin hypercube over the accepted specs gives one value per sample and spec,
// the same for the same seed.
#include "pipeline/core/check.h"
#include "tests/fuzz/fuzz_check.h"
#include "tools/sweep_spec.h"

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  std::istringstream in(fuzz::Text(data, size));
  std::vector<ParamSpec> specs;
  std::string line;
  while (specs.size() < 4 && std::getline(in, line)) {
    try {
      ParamSpec p = ParseParam(line);
      if (p.kind == ParamSpec::Kind::kGrid) {
        const std::vector<std::string> v = GridValues(p);
        FUZZ_CHECK(!v.empty() && v.size() <= 1000001, line);
      }
      specs.push_back(std::move(p));
    } catch (const InputError&) {
    }
  }
  if (specs.empty()) return 0;
  const auto a = LatinHypercube(specs, 7, 42);
  FUZZ_CHECK(a.size() == 7, "hypercube size");
  for (const auto& row : a) FUZZ_CHECK(row.size() == specs.size(), "hypercube row");
  FUZZ_CHECK(LatinHypercube(specs, 7, 42) == a, "hypercube not deterministic");
  try {
    // The size comes first and bounds the product (a grid of millions of rows is legal but
    // takes seconds to build: built here only when small).
    const size_t n = GridSize(specs);
    FUZZ_CHECK(n >= 1 && n <= kMaxGridConfigurations, "grid size out of bounds");
    if (n <= 100000) {
      const auto g = GridProduct(specs);
      FUZZ_CHECK(g.size() == n, "grid product size differs from GridSize");
    }
  } catch (const InputError&) {
  }
  return 0;
}
