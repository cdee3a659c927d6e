/// @file
/// `bifurc cache [--clear]`: where the on-disk anatomy cache is (tools/runner/anatomy_cache.h),
/// what it holds and its size limit; `--clear` removes its entries and temporary files.

#include <cstdio>
#include <iostream>
#include <string>

#include "tools/cli/commands.h"
#include "tools/runner/anatomy_cache.h"

namespace bifurc::cli {

namespace {
std::string Megabytes(uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f MB", static_cast<double>(bytes) / (1 << 20));
  return buf;
}
}  // namespace

void AddCacheCommand(CLI::App* app) {
  auto clear = std::make_shared<bool>(false);
  CLI::App* cmd = app->add_subcommand(
      "cache",
      "Show the on-disk anatomy cache (meshed phantoms and their ground truth, shared by every\n"
      "command): its folder, entries and size limit. BIFURC_CACHE_DIR moves it, BIFURC_CACHE=off\n"
      "turns it off, BIFURC_CACHE_MAX_MB bounds it (default 1024).");
  cmd->add_flag("--clear", *clear, "remove every entry (and temporary files of killed writers)");
  cmd->callback([clear]() {
    const AnatomyCacheSettings c = AnatomyCacheSettings::FromEnvironment();
    if (c.dir.empty()) {
      std::cout << "anatomy cache: off (BIFURC_CACHE=off, or no HOME to put it in)\n";
      return;
    }
    if (*clear) {
      const AnatomyCacheUsage r = ClearAnatomyCache(c.dir);
      std::cout << "anatomy cache: removed " << r.entries << " entries" << (r.temporary ? " and " +
                   std::to_string(r.temporary) + " temporary files" : std::string()) << " ("
                << Megabytes(r.bytes) << ") from " << c.dir << "\n";
      return;
    }
    const AnatomyCacheUsage u = AnatomyCacheUsageOf(c.dir);
    std::cout << "anatomy cache: " << c.dir << "\n"
              << "  entries: " << u.entries << " (" << Megabytes(u.bytes) << ", limit "
              << Megabytes(c.max_bytes) << ")\n";
    if (u.temporary) std::cout << "  temporary files: " << u.temporary << " (writers running or killed)\n";
  });
}

}  // namespace bifurc::cli
