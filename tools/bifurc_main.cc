/// @file
/// The `bifurc` command line (tools/cli_app.h). Exit codes: 0 success, 2 bad input or usage (one
/// line on stderr naming the file, key and value), 3 internal error (a bug: please report), 1
/// anything else.

#include "tools/cli_app.h"

int main(int argc, char** argv) { return bifurc::cli::RunMain(argc, argv); }
