/// @file
/// bifurc-full: the `bifurc` command line (tools/cli/cli_app.h), which the `bifurc` front
/// (tools/cli/front_main.cc) execs. Exit codes: 0 success, 2 bad input or usage (one line on stderr
/// naming the file, key and value), 3 internal error (a bug: please report), 1 anything else.

#include <malloc.h>

#include "tools/cli/cli_app.h"

int main(int argc, char** argv) {
  // Frames, masks and meshes are buffers of 0.1-10 MB, freed and allocated again frame after
  // frame: above glibc's default 128 KiB threshold each one is a fresh mmap whose pages fault
  // in again (a third of `bifurc detect`'s page faults). Kept in the heap instead.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  return bifurc::cli::RunMain(argc, argv);
}
