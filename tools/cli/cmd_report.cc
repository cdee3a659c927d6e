/// @file
/// `bifurc report DIR`: writes DIR/report.html for an existing output folder of bifurc run,
/// suite or sweep (and the pages of the runs a suite or sweep folder holds), from the folder's
/// files alone (tools/report/report.h).

#include <iostream>

#include "tools/cli/cli_common.h"
#include "tools/cli/commands.h"
#include "tools/report/report.h"

namespace bifurc::cli {

void AddReportCommand(CLI::App* app) {
  auto dir = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* cmd = app->add_subcommand(
      "report",
      "Write report.html, the page a browser opens, for an existing output folder of bifurc run,\n"
      "suite or sweep (bifurc writes it at the end of those commands; this redraws it, e.g. after\n"
      "an upgrade): the verdict and metrics, the frame viewer and the 3D tracks of a run; the\n"
      "sortable runs of a suite against its baseline; the plots and best configurations of a\n"
      "sweep. The pages of the runs a suite or sweep folder holds are written too. Self-contained:\n"
      "it opens from the file system, with no server and no network.");
  cmd->add_option("dir", *dir, "output folder of bifurc run, suite or sweep (holding its result.json)")->required();
  AddQuietFlag(cmd, quiet.get());
  cmd->callback([dir, quiet]() {
    const std::string page = bifurc::report::WriteReportPage(*dir);
    if (!*quiet) std::cout << page << "\n";
  });
}

}  // namespace bifurc::cli
