#pragma once
/// @file
/// `bifurc render`, split in two so that only this command pays for OSMesa and OpenCV's
/// videoio and imgcodecs (about 250 shared libraries and 0.2 s of start-up, loaded before
/// main() by whatever binary links them):
///  - `bifurc` registers the subcommand with the options below (so `bifurc render --help` and
///    option errors behave like every other command), then replaces itself (execv) with the
///    helper executable `bifurc-render` installed next to it, passing the parsed options;
///  - `bifurc-render` (tools/cli/render_main.cc, tools/cli/cmd_render.cc) parses the same options and
///    does the work. It is internal: users run `bifurc render`.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace bifurc::cli {

/// The options of `bifurc render`.
struct RenderOptionsCli {
  std::string scenario;
  std::vector<std::string> sets;
  std::string out;
};

/// Adds the `render` subcommand and its options (bound to *o) to `app`; no callback.
CLI::App* AddRenderSubcommand(CLI::App* app, RenderOptionsCli* o);

/// The helper's arguments after argv[0] that reproduce `o` exactly:
/// render --out OUT [--set KV]... -- SCENARIO.
std::vector<std::string> RenderHelperArgs(const RenderOptionsCli& o);

/// The helper executable: `bifurc-render` in the folder of the running executable.
std::string RenderHelperPath();

/// Renders (bifurc-render only: tools/cli/cmd_render.cc).
void RunRender(const RenderOptionsCli& o);

}  // namespace bifurc::cli
