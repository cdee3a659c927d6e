#pragma once
/// @file
/// Helpers of the fuzz targets (tests/fuzz/README.md): a property that must hold, and what an
/// input is. A target returns normally for inputs its parser accepts or rejects with an
/// InputError (the one-line message a user sees); anything else is a finding: another exception
/// escapes (libFuzzer reports it as a crash), a sanitizer report, a hang, or a FUZZ_CHECK that
/// fails (a broken round trip).

#include <cstdio>
#include <cstdlib>
#include <string>

/// Aborts with a message when a property of the parser does not hold.
#define FUZZ_CHECK(cond, what)                                                      \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::fprintf(stderr, "FUZZ_CHECK failed: %s: %s\n", #cond, std::string(what).c_str()); \
      std::abort();                                                                 \
    }                                                                               \
  } while (0)

namespace bifurc::fuzz {

/// The input as text.
inline std::string Text(const unsigned char* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace bifurc::fuzz
