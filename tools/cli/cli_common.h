#pragma once
/// @file
/// Helpers shared by the subcommands: the command-line entry with its exit codes, the options
/// every scenario command shares (input file, --set, --out, --jobs, --quiet) with one set of
/// CLI11 settings, and (pipeline/core/file_io.h) output folders that never look complete when a run
/// failed and atomic file writes.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/core/file_io.h"

namespace bifurc::cli {

using bifurc::PrepareOutputDir;
using bifurc::WriteFileAtomic;

/// Parses argv with `app` and runs the chosen subcommand's callback. Returns the exit code:
/// 0 success, 2 bad input or usage (one line on stderr naming the file, key and value), 3
/// internal error (a bug), 1 anything else.
int RunCommandLine(CLI::App* app, int argc, char** argv);

/// Runs `steps`, what a command does after it wrote DIR/result.json (its page drawn from the
/// folder's files, saved runs); if one throws (a full disk), DIR/result.json is removed before
/// the error goes on, so that a failed command never leaves a folder that looks complete.
void AfterResult(const std::string& dir, const std::function<void()>& steps);

/// @name The options scenario commands share
/// Every command adds these through the functions below, so that each option has the same
/// CLI11 settings in every command. Each binds the option to the given storage (which must
/// outlive parsing), adds it to `cmd` and returns it; `help` is the command's own help text.
/// @{

/// The command's input file: the positional argument `name` (required unless `required` is
/// false, e.g. when another option can stand for it).
CLI::Option* AddInputArgument(CLI::App* cmd, const std::string& name, std::string* path,
                              const std::string& help, bool required = true);

/// `--set KEY=VALUE`, repeatable, exactly one value per `--set`: a positional argument after
/// it stays positional (`bifurc run --set seed=2 scenario.yaml --out DIR`).
CLI::Option* AddSetOption(CLI::App* cmd, std::vector<std::string>* sets, const std::string& help);

/// `--out DIR`, required.
CLI::Option* AddOutOption(CLI::App* cmd, std::string* out, const std::string& help = "output folder");

/// `--jobs N`: threads in [0, 1024]; 0 means all cores.
CLI::Option* AddJobsOption(CLI::App* cmd, int* jobs, const std::string& help);

/// `--match-mm MM` (a positive number of millimetres) and `--matching hungarian|nearest_first`:
/// how detections are matched to true carinas when a command scores (detect --truth, score).
void AddMatchOptions(CLI::App* cmd, double* match_mm, std::string* matching);

/// `--quiet`, a flag.
CLI::Option* AddQuietFlag(CLI::App* cmd, bool* quiet, const std::string& help = "print nothing on success");

/// @}

}  // namespace bifurc::cli
