# The tests' anatomy cache (tools/runner/anatomy_cache.h), in the build tree, never the user's:
# the GoogleTest executables set it themselves (tests/test_environment.cc); tests that run a
# script or `bifurc` directly get it in their ENVIRONMENT.
set(BIFURC_TEST_CACHE_ENVIRONMENT "BIFURC_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache")
add_subdirectory(pipeline)
add_subdirectory(sim)
add_subdirectory(phantoms)
add_subdirectory(tools)
add_subdirectory(fuzz)
