# Sanitizer and fuzzing builds (README, top, tests/fuzz/README.md).
#
#   BIFURC_SANITIZE=ON  every target with AddressSanitizer + UndefinedBehaviorSanitizer, any report
#                       fatal (-fno-sanitize-recover=all; halt_on_error in the test environment).
#                       tools/test.sh --asan configures build-asan/ with clang-14 and this option.
#   BIFURC_FUZZ         (default ON with BIFURC_SANITIZE and clang) the fuzz targets of tests/fuzz
#                       become libFuzzer binaries (-fsanitize=fuzzer), and the sources that parse
#                       input (bifurc_fuzz_coverage below) get libFuzzer's coverage instrumentation
#                       (-fsanitize=fuzzer-no-link). The rest of the code is left without it, so
#                       the same folder also runs the whole ctest under the sanitizers at their
#                       usual speed: one sanitizer build serves both (a third full build of the
#                       project would not fit CI's 30 minutes on 2 cores).
#
# Without BIFURC_FUZZ, tests/fuzz still builds every fuzz target with a plain main() that runs
# its corpus once (the regression inputs are ctest cases in every build).
option(BIFURC_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
set(_bifurc_fuzz_default OFF)
if(BIFURC_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(_bifurc_fuzz_default ON)
endif()
option(BIFURC_FUZZ "libFuzzer targets and parser coverage (clang, with BIFURC_SANITIZE)" ${_bifurc_fuzz_default})
if(BIFURC_FUZZ AND NOT (BIFURC_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang"))
  message(FATAL_ERROR "BIFURC_FUZZ needs BIFURC_SANITIZE=ON and clang: CC=clang-14 CXX=clang++-14")
endif()

if(BIFURC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # Line tables are all a sanitizer report needs (file:line in every frame); full debug info
  # of the CGAL-heavy sources would add minutes to CI's build (after RelWithDebInfo's -g, so
  # this wins).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-gline-tables-only)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

# bifurc_fuzz_coverage_target(T): libFuzzer coverage for every source of target T (no effect
# without BIFURC_FUZZ). For targets whose code is all input handling (the CLI, the runner's
# scenario, suite and spec readers with their callers): a source with its own compile options
# leaves the unity build (CMakeLists.txt), which costs more build time than the coverage of the
# rest of such a target costs at run time.
function(bifurc_fuzz_coverage_target target)
  if(BIFURC_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# bifurc_fuzz_coverage([TARGET T] FILE...): libFuzzer coverage for these sources (the parsers
# and config readers the fuzz targets reach), of target T when it is defined in another
# directory. No effect without BIFURC_FUZZ.
function(bifurc_fuzz_coverage)
  cmake_parse_arguments(ARG "" "TARGET" "" ${ARGN})
  if(BIFURC_FUZZ)
    if(ARG_TARGET)
      set_property(SOURCE ${ARG_UNPARSED_ARGUMENTS} TARGET_DIRECTORY ${ARG_TARGET} APPEND PROPERTY
                   COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
    else()
      set_property(SOURCE ${ARG_UNPARSED_ARGUMENTS} APPEND PROPERTY COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
    endif()
  endif()
endfunction()

# The environment every test runs in under the sanitizers (also the CLI the tests start, which
# inherits it): any report aborts the process and is also written to sanitizer-logs/, which
# tools/test.sh checks after ctest (so a report in a child process whose exit code a test does
# not look at still fails the run; `log_path` is a flag the three sanitizers share). Suppressions
# are compiled into the object they concern, with their reason (grep __lsan_default_suppressions;
# the only one: Mesa's own per-context leak, sim/robot/scan_renderer.cc), so they hold however a
# program is started.
#
# ONE variable on purpose: gtest_discover_tests (CMake 3.25) flattens a list given to
# PROPERTIES ENVIRONMENT, so only its first entry reached the tests (the others became bogus
# property names, which is why an earlier LSAN_OPTIONS suppression never took effect).
# UBSan's own print_stacktrace comes from tools/test.sh's environment; the reduced test sizes
# come from BIFURC_SANITIZE_BUILD (tests/test_size.h), not from the environment.
set(BIFURC_TEST_ENVIRONMENT "")
if(BIFURC_SANITIZE)
  add_compile_definitions(BIFURC_SANITIZE_BUILD=1)
  set(_logs ${CMAKE_BINARY_DIR}/sanitizer-logs)
  set(BIFURC_TEST_ENVIRONMENT
      "ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:log_path=${_logs}/asan:log_exe_name=1:print_suppressions=0")
endif()
