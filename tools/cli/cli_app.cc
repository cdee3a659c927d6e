#include "tools/cli/cli_app.h"

#include "tools/cli/cli_common.h"
#include "tools/cli/commands.h"

namespace bifurc::cli {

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
  AddCalibrateCommand(app.get());
  AddSuiteCommand(app.get());
  AddDatasetCommand(app.get());
  AddSweepCommand(app.get());
  AddMergeCommand(app.get());
  AddReportCommand(app.get());
  AddCacheCommand(app.get());
  AddScoreCommand(app.get());
  // The top-level app's parse-complete callback runs after every check and before the
  // subcommands' callbacks (CLI11 App::run_callback).
  if (parse_only) app->parse_complete_callback([] { throw ParsedOnly{}; });
  return app;
}

int RunMain(int argc, char** argv) {
  const std::unique_ptr<CLI::App> app = MakeApp();
  return RunCommandLine(app.get(), argc, argv);
}

}  // namespace bifurc::cli
