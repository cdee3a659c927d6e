#include "tools/cli_app.h"

#include <algorithm>
#include <iostream>
#include <string>

#include "pipeline/check.h"
#include "tools/commands.h"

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

std::unique_ptr<CLI::App> MakeApp(bool parse_only) {
  auto app = std::make_unique<CLI::App>(
      "bifurc: reference simulation and test harness for BIFURC, the femoral-bifurcation and\n"
      "needle-insertion-site method of robot-held ultrasound sweeps.\n"
      "Run `bifurc COMMAND --help` for each command's options.");
  app->require_subcommand(1);
  app->set_version_flag("--version", "bifurc 0.1.0");
  AddDetectCommand(app.get());
  AddTubesCommand(app.get());
  AddKeysCommand(app.get());
  AddExportCommand(app.get());
  AddPhantomCommand(app.get());
  AddScanCommand(app.get());
  AddRenderCommand(app.get());
  AddRunCommand(app.get());
  AddSuiteCommand(app.get());
  // The top-level app's parse-complete callback runs after every check and before the
  // subcommands' callbacks (CLI11 App::run_callback).
  if (parse_only) app->parse_complete_callback([] { throw ParsedOnly{}; });
  return app;
}

int RunMain(int argc, const char* const* argv) {
  try {
    const std::unique_ptr<CLI::App> app = MakeApp();
    // CLI11 would report "A subcommand is required" for a misspelt command: name it instead.
    if (argc > 1 && argv[1][0] != '-') {
      std::string names;
      bool known = false;
      for (CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; })) {
        known |= sub->check_name(argv[1]);
        names += (names.empty() ? "" : ", ") + sub->get_name();
      }
      if (!known)
        throw InputError(Printable(argv[1], 60) + ": unknown command (commands: " + names + ")");
    }
    try {
      app->parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app->exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app->exit(e);
    } catch (const CLI::CallForVersion& e) {
      return app->exit(e);
    }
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

}  // namespace bifurc::cli
