# Sanitizer and fuzzing builds (issue 12; README "Hardening").
#
#   BIFURC_SANITIZE=ON  every target with AddressSanitizer + UndefinedBehaviorSanitizer, any report
#                       fatal (-fno-sanitize-recover=all; halt_on_error in the test environment).
#                       tools/test.sh --asan configures build-asan/ with clang-14 and this option.
#   BIFURC_FUZZ=ON      the same, plus libFuzzer coverage instrumentation of the project's code
#                       (-fsanitize=fuzzer-no-link) and the fuzz targets of tests/fuzz linked with
#                       -fsanitize=fuzzer (clang only). tools/fuzz.sh configures build-fuzz/.
#
# Without either option, tests/fuzz still builds every fuzz target with a plain main() that runs
# its corpus once (the regression inputs are ctest cases in every build).
option(BIFURC_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(BIFURC_FUZZ "Build the libFuzzer targets (clang; implies the sanitizers)" OFF)

set(BIFURC_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
if(BIFURC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BIFURC_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14 CC=clang-14")
  endif()
  add_compile_options(${BIFURC_SANITIZER_FLAGS} -fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=address,undefined)
elseif(BIFURC_SANITIZE)
  add_compile_options(${BIFURC_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

# The environment every test runs in under the sanitizers (also the CLI the tests start, which
# inherits it): any report aborts the process and is also written to sanitizer-logs/, which
# tools/test.sh checks after ctest (so a report in a child process whose exit code a test does
# not look at still fails the run). Suppressions: tests/sanitizers/*.supp, each with its reason.
# BIFURC_REDUCED_TESTS=1: slow tests run a smaller size (tests/test_size.h), none is skipped.
set(BIFURC_TEST_ENVIRONMENT "")
if(BIFURC_SANITIZE OR BIFURC_FUZZ)
  set(_logs ${CMAKE_BINARY_DIR}/sanitizer-logs)
  set(_supp ${PROJECT_SOURCE_DIR}/tests/sanitizers)
  set(BIFURC_TEST_ENVIRONMENT
      "ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1:log_path=${_logs}/asan:log_exe_name=1:suppressions=${_supp}/asan.supp"
      "UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1:log_path=${_logs}/ubsan:log_exe_name=1:suppressions=${_supp}/ubsan.supp"
      "LSAN_OPTIONS=suppressions=${_supp}/lsan.supp:print_suppressions=0"
      "BIFURC_REDUCED_TESTS=1")
endif()
