#pragma once
/// @file
/// The `bifurc` subcommands. Each Add*Command registers one subcommand on the app; its callback
/// throws InputError for user mistakes (main prints the one line and exits 2).

#include <CLI/CLI.hpp>

namespace bifurc::cli {

void AddDetectCommand(CLI::App* app);  ///< bifurc detect SWEEP_DIR --out DIR
void AddTubesCommand(CLI::App* app);   ///< bifurc tubes --scene y --out DIR (analytic sweeps)
void AddKeysCommand(CLI::App* app);    ///< bifurc keys: the scenario key reference

}  // namespace bifurc::cli
