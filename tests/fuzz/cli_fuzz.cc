// The bifurc command line (tools/cli_app.h MakeApp(parse_only)): CLI11 over the real subcommand
// set; a command line that parses stops with ParsedOnly before any subcommand runs.
// Input: one argument per line (argv[0] is "bifurc").
#include <string>
#include <vector>

#include "pipeline/core/check.h"
#include "tests/fuzz/fuzz_check.h"
#include "tools/cli_app.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  const std::string text = bifurc::fuzz::Text(data, size);
  std::vector<std::string> args{"bifurc"};
  size_t start = 0;
  while (start <= text.size() && args.size() < 64) {
    const size_t nl = text.find('\n', start);
    args.push_back(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  const auto app = bifurc::cli::MakeApp(/*parse_only=*/true);
  try {
    app->parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError&) {
    return 0;  // a usage error (or --help, --version): bifurc prints it and exits 2 (0)
  } catch (const bifurc::cli::ParsedOnly&) {
    return 0;
  }
  FUZZ_CHECK(false, "a parse-only command line ran to the end: " + text);
  return 0;
}
