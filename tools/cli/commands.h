#pragma once
/// @file
/// The `bifurc` subcommands. Each Add*Command registers one subcommand on the app; its callback
/// throws InputError for user mistakes (main prints the one line and exits 2).

#include <CLI/CLI.hpp>

namespace bifurc::cli {

void AddDetectCommand(CLI::App* app);  ///< bifurc detect SWEEP_DIR --out DIR
void AddTubesCommand(CLI::App* app);   ///< bifurc tubes --scene y --out DIR (analytic sweeps)
void AddKeysCommand(CLI::App* app);    ///< bifurc keys: the scenario key reference
void AddExportCommand(CLI::App* app);  ///< bifurc export SCENARIO --out DIR (B-mode sweep + masks)
void AddPhantomCommand(CLI::App* app); ///< bifurc phantom SCENARIO --out DIR (meshes, ground truth)
void AddScanCommand(CLI::App* app);    ///< bifurc scan SCENARIO --out DIR (MuJoCo UR3e sweep)
void AddRenderCommand(CLI::App* app);  ///< bifurc render SCENARIO --out DIR: runs bifurc-render (render_command.h)
void AddRunCommand(CLI::App* app);     ///< bifurc run SCENARIO --out DIR (whole chain, scored)
void AddCalibrateCommand(CLI::App* app);  ///< bifurc calibrate SCENARIO | --sweep DIR --wires F
void AddSuiteCommand(CLI::App* app);   ///< bifurc suite SUITE --out DIR (runs, aggregate, baseline)
void AddDatasetCommand(CLI::App* app); ///< bifurc dataset SCENARIO_OR_SUITE --out DIR (labelled frames)
void AddSweepCommand(CLI::App* app);   ///< bifurc sweep BASE --param K=SPEC --out DIR
void AddMergeCommand(CLI::App* app);   ///< bifurc merge SHARD_DIR... --out DIR
void AddReportCommand(CLI::App* app);  ///< bifurc report DIR (report.html of an output folder)
void AddCacheCommand(CLI::App* app);   ///< bifurc cache [--clear] (the on-disk anatomy cache)
void AddScoreCommand(CLI::App* app);   ///< bifurc score PREDICTIONS.json --truth F --out DIR

}  // namespace bifurc::cli
