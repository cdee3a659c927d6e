#pragma once
/// @file
/// Error types and the always-on invariant check used throughout the project.
///
/// Two kinds of failure exist:
///  - `InputError`: the user gave something wrong (a file, a key, a value). Its message is one
///    line that names the file, the key or row, and the value. `main` prints it and exits 2.
///  - `BIFURC_CHECK` failures: a broken internal invariant (a bug). They throw
///    `std::logic_error` with the source location; `main` prints it and exits 3.

#include <sstream>
#include <stdexcept>
#include <string>

namespace bifurc {

/// A user-facing failure: bad input file, bad key, bad value. One line, no trailing newline.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `text` made safe for a one-line message: control characters and bytes outside printable
/// ASCII become `\xNN` (newline `\n`), and text longer than `max_chars` is cut with "...".
std::string Printable(const std::string& text, size_t max_chars = 80);

namespace internal {
[[noreturn]] void CheckFailed(const char* condition, const char* file, int line,
                              const std::string& detail);
}  // namespace internal

}  // namespace bifurc

/// Always-on invariant check (not compiled out in release builds, unlike assert).
#define BIFURC_CHECK(cond)                                                       \
  do {                                                                           \
    if (!(cond)) ::bifurc::internal::CheckFailed(#cond, __FILE__, __LINE__, ""); \
  } while (0)

/// Always-on check with a streamed detail message: BIFURC_CHECK_MSG(n > 0, "n=" << n).
#define BIFURC_CHECK_MSG(cond, msg)                                                        \
  do {                                                                                     \
    if (!(cond)) {                                                                         \
      std::ostringstream bifurc_check_os_;                                                 \
      bifurc_check_os_ << msg;                                                             \
      ::bifurc::internal::CheckFailed(#cond, __FILE__, __LINE__, bifurc_check_os_.str()); \
    }                                                                                      \
  } while (0)
