#pragma once
/// @file
/// Test sizes under the sanitizers. `BIFURC_REDUCED_TESTS=1` (set for every test of a sanitizer
/// build, cmake/BifurcSanitizers.cmake) makes slow tests run a smaller size: fewer seeds,
/// shorter sweeps. No test is skipped; each still checks what it checks, on less data.

#include <cstdlib>
#include <string>

namespace bifurc::testing_size {

/// True when the tests run at the reduced size.
inline bool Reduced() {
  const char* v = std::getenv("BIFURC_REDUCED_TESTS");
  return v != nullptr && *v != '\0' && std::string(v) != "0";
}

/// `full` normally, `reduced` under BIFURC_REDUCED_TESTS.
template <typename T>
T Size(T full, T reduced) {
  return Reduced() ? reduced : full;
}

}  // namespace bifurc::testing_size
