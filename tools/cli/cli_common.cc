#include "tools/cli/cli_common.h"

#include <cmath>
#include <cstdlib>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "pipeline/core/check.h"

namespace bifurc::cli {

namespace {
// The message as exactly one line: a message that spans lines is a bug of its own, but the
// contract with scripts (one line on stderr) holds even then.
std::string OneLine(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}
}  // namespace

void AfterResult(const std::string& dir, const std::function<void()>& steps) {
  try {
    steps();
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(std::filesystem::path(dir) / "result.json", ec);
    throw;
  }
}

int RunCommandLine(CLI::App* app, int argc, char** argv) {
  try {
    // CLI11 would report "A subcommand is required" for a misspelt command: name it instead.
    if (argc > 1 && argv[1][0] != '-' && app->get_require_subcommand_min() > 0) {
      std::string names;
      bool known = false;
      for (CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; })) {
        known |= sub->check_name(argv[1]);
        names += (names.empty() ? "" : ", ") + sub->get_name();
      }
      if (!known) throw InputError(Printable(argv[1], 60) + ": unknown command (commands: " + names + ")");
    }
    app->parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app->exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app->exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app->exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "bifurc: " << OneLine(e.what()) << " (see bifurc --help)\n";
    return 2;
  } catch (const bifurc::InputError& e) {
    std::cerr << "bifurc: " << OneLine(e.what()) << "\n";
    return 2;
  } catch (const std::logic_error& e) {
    std::cerr << "bifurc: " << OneLine(e.what()) << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "bifurc: error: " << OneLine(e.what()) << "\n";
    return 1;
  } catch (...) {
    std::cerr << "bifurc: internal error: an exception that is not a std::exception\n";
    return 3;
  }
  return 0;
}

CLI::Option* AddInputArgument(CLI::App* cmd, const std::string& name, std::string* path,
                              const std::string& help, bool required) {
  return cmd->add_option(name, *path, help)->required(required);
}

CLI::Option* AddSetOption(CLI::App* cmd, std::vector<std::string>* sets, const std::string& help) {
  // A vector option takes every following value by default, the positional argument included.
  return cmd->add_option("--set", *sets, help)->allow_extra_args(false);
}

CLI::Option* AddOutOption(CLI::App* cmd, std::string* out, const std::string& help) {
  return cmd->add_option("--out", *out, help)->required();
}

CLI::Option* AddJobsOption(CLI::App* cmd, int* jobs, const std::string& help) {
  return cmd->add_option("--jobs", *jobs, help)->check(CLI::Range(0, 1024));
}

void AddMatchOptions(CLI::App* cmd, double* match_mm, std::string* matching) {
  cmd->add_option("--match-mm", *match_mm, "a detection within this distance of a true carina matches it")
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            char* end = nullptr;
            const double d = std::strtod(v.c_str(), &end);
            if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(d) || !(d > 0))
              return "must be a positive number of millimetres (got " + v + ")";
            return "";
          },
          "MM > 0"));
  cmd->add_option("--matching", *matching, "hungarian | nearest_first: one-to-one matching rule")
      ->check(CLI::IsMember({"hungarian", "nearest_first"}));
}

CLI::Option* AddQuietFlag(CLI::App* cmd, bool* quiet, const std::string& help) {
  return cmd->add_flag("--quiet", *quiet, help);
}

}  // namespace bifurc::cli
