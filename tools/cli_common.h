#pragma once
/// @file
/// Helpers shared by the subcommands: the command-line entry with its exit codes, and
/// (pipeline/file_io.h) output folders that never look complete when a run failed and atomic
/// file writes.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "pipeline/file_io.h"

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

}  // namespace bifurc::cli
