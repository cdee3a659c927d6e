// Compiled into every test executable (cmake/BifurcHelpers.cmake): before any test runs, the
// on-disk anatomy cache (tools/runner/anatomy_cache.h) is pointed at the build tree's
// test-cache/ folder (BIFURC_TEST_CACHE_DIR), so that tests never read or write the user's
// cache and every test process, and the `bifurc` processes they start, share one. A test that
// checks the cache itself sets its own folder.
#include <cstdlib>

namespace {
const bool kTestCacheSet = [] {
  ::setenv("BIFURC_CACHE_DIR", BIFURC_TEST_CACHE_DIR, 1);
  ::unsetenv("BIFURC_CACHE");
  ::unsetenv("BIFURC_CACHE_MAX_MB");
  return true;
}();
}  // namespace
