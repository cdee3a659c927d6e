#pragma once
/// @file
/// Helpers of the fuzz targets (tests/fuzz/README.md): a property that must hold, and what an
/// input is. A target returns normally for inputs its parser accepts or rejects with an
/// InputError (the one-line message a user sees); anything else is a finding: another exception
/// escapes (libFuzzer reports it as a crash), a sanitizer report, a hang, or a FUZZ_CHECK that
/// fails (a broken round trip).

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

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

/// A file of this process under $TMPDIR (else /tmp), for readers that take a path: removed when
/// the process exits (a target holds it in a function-local static).
class ScratchFile {
 public:
  ScratchFile(const std::string& stem, const std::string& extension) {
    const char* dir = std::getenv("TMPDIR");
    path = std::string(dir && *dir ? dir : "/tmp") + "/bifurc_fuzz_" + stem + "_" + std::to_string(::getpid()) +
           extension;
  }
  ~ScratchFile() { std::remove(path.c_str()); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  std::string path;
};

/// A scenario input (targets `scenario`, `scenario_parse`): the YAML text, then after a line
/// "#--set" one KEY=VALUE override per line (at most 16). Returns the text; fills `sets`.
inline std::string ScenarioInput(const unsigned char* data, size_t size, std::vector<std::string>* sets) {
  std::string text = Text(data, size);
  const std::string marker = "#--set\n";
  const size_t at = text.find(marker);
  if (at != std::string::npos) {
    std::string rest = text.substr(at + marker.size());
    text.resize(at);
    size_t start = 0;
    while (start <= rest.size() && sets->size() < 16) {
      const size_t nl = rest.find('\n', start);
      const std::string line = rest.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
      if (!line.empty()) sets->push_back(line);
      if (nl == std::string::npos) break;
      start = nl + 1;
    }
  }
  return text;
}

}  // namespace bifurc::fuzz
