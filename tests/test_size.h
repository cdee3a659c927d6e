#pragma once
/// @file
/// Test sizes under the sanitizers. A sanitizer build (BIFURC_SANITIZE_BUILD, set by
/// cmake/BifurcSanitizers.cmake) runs slow tests at a smaller size: fewer seeds, fewer anatomies,
/// shorter sweeps. Each still checks what it checks, on less data; only the two tests of the full
/// regression suite are skipped there (its code runs in the small-suite tests).
/// `BIFURC_REDUCED_TESTS=1` asks for the reduced size in any build, `=0` for the full size in a
/// sanitizer build.

#include <cstdlib>
#include <string>

namespace bifurc::testing_size {

/// True when the tests run at the reduced size.
inline bool Reduced() {
  const char* v = std::getenv("BIFURC_REDUCED_TESTS");
  if (v != nullptr && *v != '\0') return std::string(v) != "0";
#ifdef BIFURC_SANITIZE_BUILD
  return true;
#else
  return false;
#endif
}

/// `full` normally, `reduced` under the sanitizers (or BIFURC_REDUCED_TESTS=1).
template <typename T>
T Size(T full, T reduced) {
  return Reduced() ? reduced : full;
}

}  // namespace bifurc::testing_size
