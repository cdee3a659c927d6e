#pragma once
/// @file
/// The `bifurc` command line as a library: the app with every subcommand. Exit codes
/// (tools/cli/cli_common.h RunCommandLine): 0 success, 2 bad input or usage (one line on stderr
/// naming the file, key and value), 3 internal error (a bug: please report), 1 anything else
/// (e.g. a suite that regressed against its baseline).

#include <CLI/CLI.hpp>
#include <memory>

namespace bifurc::cli {

/// Thrown by a parse-only app (MakeApp(true)) when the command line parsed: after every check
/// (subcommands, options, validators, required options, extra arguments), before any work.
struct ParsedOnly {};

/// The app with every subcommand registered. With `parse_only`, parsing checks the command line
/// and throws ParsedOnly instead of running the subcommand — the entry point of the
/// command-line fuzzer. (The subcommands' callbacks stay: they own the options' storage.)
std::unique_ptr<CLI::App> MakeApp(bool parse_only = false);

/// `bifurc`'s main(): MakeApp(), then RunCommandLine.
int RunMain(int argc, char** argv);

}  // namespace bifurc::cli
