/// @file
/// `bifurc-render`: the process `bifurc render` hands over to (tools/cli/render_command.h). The
/// only executable linking OSMesa and OpenCV's videoio; same options, messages and exit codes
/// as `bifurc render`.

#include <memory>

#include "tools/cli/cli_common.h"
#include "tools/cli/render_command.h"

int main(int argc, char** argv) {
  CLI::App app{"bifurc-render: the worker behind `bifurc render` (run that instead)."};
  app.require_subcommand(1);
  auto o = std::make_shared<bifurc::cli::RenderOptionsCli>();
  CLI::App* cmd = bifurc::cli::AddRenderSubcommand(&app, o.get());
  cmd->callback([o]() { bifurc::cli::RunRender(*o); });
  return bifurc::cli::RunCommandLine(&app, argc, argv);
}
