# tools/cli/ — the `bifurc` command line: the app (cli_app.h), the option set-up every scenario
# command shares (cli_common.h), one file per command (cmd_*.cc), and the executables. Uses
# every other room of tools/; nothing uses it but its executables, the CLI fuzzer and tests.
# The CLI is a library so that the command-line fuzzer parses the real subcommand set; the
# executable is its main().
add_library(bifurc_cli STATIC
  cli_app.cc
  cli_common.cc
  cmd_detect.cc
  cmd_tubes.cc
  cmd_cache.cc
  cmd_keys.cc
  cmd_export.cc
  cmd_phantom.cc
  cmd_scan.cc
  cmd_run.cc
  cmd_calibrate.cc
  cmd_suite.cc
  cmd_dataset.cc
  cmd_sweep.cc
  cmd_merge.cc
  cmd_report.cc
  cmd_score.cc
  render_command.cc
)
add_library(bifurc::cli ALIAS bifurc_cli)
target_include_directories(bifurc_cli PUBLIC ${PROJECT_SOURCE_DIR})
bifurc_fuzz_coverage_target(bifurc_cli)
target_link_libraries(bifurc_cli PUBLIC CLI11::CLI11 PRIVATE bifurc::runner bifurc::studies bifurc::report
  bifurc::ultrasound_phantom bifurc::scenario bifurc::phantoms bifurc::pipeline bifurc::sim bifurc::formats
  nlohmann_json::nlohmann_json)
# The real command line lives in bifurc-full; `bifurc` (front_main.cc) is a small static
# program that prints --help, --version, COMMAND --help and `keys` from text bifurc-full's code
# printed at build time (static_text_gen.cc) and execs bifurc-full for everything else, so
# that those start without loading OpenCV, MuJoCo and CGAL. Users type `bifurc`.
add_executable(bifurc_full bifurc_main.cc)
set_target_properties(bifurc_full PROPERTIES OUTPUT_NAME bifurc-full)
target_link_libraries(bifurc_full PRIVATE bifurc::cli)

add_executable(bifurc_static_text_gen static_text_gen.cc)
target_link_libraries(bifurc_static_text_gen PRIVATE bifurc::cli bifurc::scenario bifurc::pipeline)
set_target_properties(bifurc_static_text_gen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/bifurc_static_text.inc
  COMMAND bifurc_static_text_gen ${CMAKE_CURRENT_BINARY_DIR}/bifurc_static_text.inc
  DEPENDS bifurc_static_text_gen
  COMMENT "Recording bifurc's help, version and key reference for the front")
add_executable(bifurc front_main.cc ${CMAKE_CURRENT_BINARY_DIR}/bifurc_static_text.inc)
target_include_directories(bifurc PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
if(NOT BIFURC_SANITIZE)
  # Static: no shared library to find and relocate at start-up (the sanitizers need dynamic).
  target_link_options(bifurc PRIVATE -static)
endif()
add_dependencies(bifurc bifurc_full)

# bifurc-render: the worker `bifurc render` execs (render_command.h), installed next to
# bifurc. The only executable linking OSMesa and OpenCV's videoio/imgcodecs, so that no other
# command loads them at start-up.
# It compiles the scan summary it needs rather than linking bifurc::runner and its libraries.
add_executable(bifurc-render render_main.cc render_command.cc cmd_render.cc cli_common.cc
  ${PROJECT_SOURCE_DIR}/tools/runner/scan_summary.cc)
target_link_libraries(bifurc-render PRIVATE bifurc::scenario bifurc::phantoms bifurc::sim
  bifurc::sim_render CLI11::CLI11 nlohmann_json::nlohmann_json opencv_videoio)
add_dependencies(bifurc_full bifurc-render)
