/// @file
/// The options of `bifurc render` and, for `bifurc`, the hand-over to bifurc-render
/// (tools/render_command.h).

#include "tools/render_command.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>

#include "pipeline/core/check.h"
#include "tools/cli_common.h"
#include "tools/commands.h"

namespace bifurc::cli {

CLI::App* AddRenderSubcommand(CLI::App* app, RenderOptionsCli* o) {
  CLI::App* cmd = app->add_subcommand(
      "render",
      "Simulate the scenario's scan and render it headless (OSMesa): PNG frames and scan.mp4\n"
      "from the `render` camera (640x480 default), then result.json with the render rate.");
  AddInputArgument(cmd, "scenario", &o->scenario, "scenario YAML file");
  AddSetOption(cmd, &o->sets, "override one key: section.KEY=VALUE (repeatable)");
  AddOutOption(cmd, &o->out);
  return cmd;
}

std::vector<std::string> RenderHelperArgs(const RenderOptionsCli& o) {
  std::vector<std::string> args = {"render", "--out", o.out};
  for (const std::string& s : o.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  // After "--" the scenario is positional even if it starts with '-'.
  args.push_back("--");
  args.push_back(o.scenario);
  return args;
}

std::string RenderHelperPath() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("bifurc render: cannot find the running executable (/proc/self/exe: " +
                           ec.message() + ")");
  return (self.parent_path() / "bifurc-render").string();
}

namespace {
// Replaces this process by bifurc-render; returns only by throwing.
[[noreturn]] void ExecRenderHelper(const RenderOptionsCli& o) {
  const std::string helper = RenderHelperPath();
  if (access(helper.c_str(), X_OK) != 0)
    throw InputError(helper + ": the render helper is missing or not executable (" +
                     std::strerror(errno) + "); it is built with bifurc (tools/CMakeLists.txt)");
  std::vector<std::string> args = RenderHelperArgs(o);
  args.insert(args.begin(), helper);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  execv(helper.c_str(), argv.data());
  throw InputError(helper + ": cannot run the render helper (" + std::strerror(errno) + ")");
}
}  // namespace

void AddRenderCommand(CLI::App* app) {
  auto o = std::make_shared<RenderOptionsCli>();
  CLI::App* cmd = AddRenderSubcommand(app, o.get());
  cmd->callback([o]() { ExecRenderHelper(*o); });
}

}  // namespace bifurc::cli
