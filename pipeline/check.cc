#include "pipeline/check.h"

namespace bifurc::internal {

void CheckFailed(const char* condition, const char* file, int line, const std::string& detail) {
  std::ostringstream os;
  os << "internal error: check failed: " << condition << " at " << file << ":" << line;
  if (!detail.empty()) os << " (" << detail << ")";
  throw std::logic_error(os.str());
}

}  // namespace bifurc::internal
