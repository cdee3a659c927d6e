include(GoogleTest)

# The tests are four GoogleTest executables, one per source folder (tests/pipeline, tests/sim,
# tests/phantoms, tests/tools, each with its subfolders), compiled as unity builds: most of a
# test file's compile time is the templates it instantiates (GoogleTest, JSON, Eigen), which a
# batch of test files instantiates once. ctest still runs every test case as its own process
# (gtest_discover_tests), so a test sees nothing of the others.
#
# bifurc_test_executable(NAME): the executable this folder's bifurc_add_test calls (and its
# subfolders') add to.
function(bifurc_test_executable name)
  add_executable(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  # BIFURC_CLI: the `bifurc` the CLI tests run.
  target_compile_definitions(${name} PRIVATE BIFURC_CLI="$<TARGET_FILE:bifurc>")
  # The anatomy cache of the tests, in the build tree (tests/test_environment.cc).
  target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/test_environment.cc)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/test_environment.cc PROPERTIES
    COMPILE_DEFINITIONS BIFURC_TEST_CACHE_DIR="${CMAKE_BINARY_DIR}/test-cache" SKIP_UNITY_BUILD_INCLUSION ON)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 120
                       PROPERTIES ENVIRONMENT "${BIFURC_TEST_ENVIRONMENT}")
  # After the discovered tests: the slowest start first (tests/test_costs.cmake).
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${PROJECT_SOURCE_DIR}/tests/test_costs.cmake)
  set(BIFURC_TEST_TARGET ${name} PARENT_SCOPE)
endfunction()

# bifurc_add_test(NAME SOURCE LIBS...): SOURCE's tests, with the libraries they need, join the
# folder's test executable (NAME names the file's tests in the CMake files; it is no target).
function(bifurc_add_test name source)
  if(NOT BIFURC_TEST_TARGET)
    message(FATAL_ERROR "bifurc_add_test(${name}): no bifurc_test_executable() in this folder")
  endif()
  target_sources(${BIFURC_TEST_TARGET} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  target_link_libraries(${BIFURC_TEST_TARGET} PRIVATE ${ARGN})
endfunction()

# bifurc_soname_of(TARGET OUT_VAR): the SONAME of an imported library target (read with objdump),
# for the libraries the project dlopens by name on first use instead of linking them.
function(bifurc_soname_of target out_var)
  get_target_property(library ${target} LOCATION)
  execute_process(COMMAND ${CMAKE_OBJDUMP} -p "${library}" OUTPUT_VARIABLE dynamic)
  string(REGEX MATCH "SONAME +([^ \n]+)" match "${dynamic}")
  if(NOT CMAKE_MATCH_1)
    message(FATAL_ERROR "cannot read the SONAME of ${library} (objdump: ${CMAKE_OBJDUMP})")
  endif()
  set(${out_var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()
