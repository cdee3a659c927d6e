# bifurc::scenario — the scenario file aggregating every module's config section.
add_library(bifurc_scenario scenario.cc)
add_library(bifurc::scenario ALIAS bifurc_scenario)
target_include_directories(bifurc_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_scenario PUBLIC bifurc::pipeline bifurc::sim bifurc::phantoms)

# bifurc::runner — the scenario runner library: anatomy -> poses -> frames -> segmentation ->
# BIFURC -> score, as calls over values (tools/runner.h); the commands are thin over it.
add_library(bifurc_runner anatomy_truth.cc runner.cc run_report.cc run_figures.cc image_files.cc scan_common.cc suite.cc)
add_library(bifurc::runner ALIAS bifurc_runner)
target_link_libraries(bifurc_runner PUBLIC bifurc::scenario bifurc::ultrasound_phantom bifurc::phantoms
  bifurc::pipeline bifurc::sim PRIVATE opencv_imgproc opencv_imgcodecs Threads::Threads)

# The `bifurc` CLI: one file per subcommand, as a library (tools/cli_app.h) so that the
# command-line fuzzer parses the real subcommand set; the executable is its main().
add_library(bifurc_cli STATIC
  cli_app.cc
  cmd_detect.cc
  cmd_tubes.cc
  cmd_keys.cc
  cmd_export.cc
  cmd_phantom.cc
  cmd_scan.cc
  cmd_render.cc
  cmd_run.cc
  cmd_suite.cc
)
add_library(bifurc::cli ALIAS bifurc_cli)
target_include_directories(bifurc_cli PUBLIC ${PROJECT_SOURCE_DIR})
bifurc_fuzz_coverage(scenario.cc suite.cc runner.cc cli_app.cc cmd_detect.cc cmd_tubes.cc cmd_keys.cc
  cmd_export.cc cmd_phantom.cc cmd_scan.cc cmd_render.cc cmd_run.cc cmd_suite.cc)
target_link_libraries(bifurc_cli PUBLIC CLI11::CLI11 PRIVATE bifurc::runner bifurc::ultrasound_phantom
  bifurc::scenario bifurc::phantoms bifurc::pipeline bifurc::sim nlohmann_json::nlohmann_json
  bifurc::sim_render opencv_videoio opencv_imgcodecs)
add_executable(bifurc bifurc_main.cc)
target_link_libraries(bifurc PRIVATE bifurc::cli)
