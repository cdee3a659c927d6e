#include "pipeline/core/check.h"

#include <cstdio>

namespace bifurc {

std::string Printable(const std::string& text, size_t max_chars) {
  std::string out;
  for (unsigned char c : text) {
    if (out.size() >= max_chars) {
      out += "...";
      break;
    }
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02X", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

namespace internal {

void CheckFailed(const char* condition, const char* file, int line, const std::string& detail) {
  std::ostringstream os;
  os << "internal error: check failed: " << condition << " at " << file << ":" << line;
  if (!detail.empty()) os << " (" << detail << ")";
  throw std::logic_error(os.str());
}

}  // namespace internal
}  // namespace bifurc
