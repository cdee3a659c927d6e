# tests for tools/: the scenario loader and the bifurc CLI as a user runs it
bifurc_test_executable(tools_tests)
# The CLI tests run build/bin/bifurc.
add_dependencies(tools_tests bifurc)
bifurc_add_test(cli_test cli_test.cc bifurc::pipeline bifurc::sim)
# The options the scenario commands share, parsed by the real app (tools/cli_common.h).
bifurc_add_test(cli_common_test cli_common_test.cc bifurc::cli)
bifurc_add_test(scenario_test scenario_test.cc bifurc::scenario)
# every numeric key of the registry just past / just inside each bound (issue 23)
bifurc_add_test(key_bounds_test key_bounds_test.cc bifurc::scenario)
bifurc_add_test(preset_matrix_test preset_matrix_test.cc bifurc::phantoms)
bifurc_add_test(runner_test runner_test.cc bifurc::runner)
bifurc_add_test(suite_test suite_test.cc bifurc::runner)
# bifurc calibrate (docs/calibration.md)
bifurc_add_test(cli_calibrate_test cli_calibrate_test.cc bifurc::pipeline bifurc::formats bifurc::sim opencv_imgcodecs nlohmann_json::nlohmann_json)
bifurc_add_test(sweep_spec_test sweep_spec_test.cc bifurc::runner)
bifurc_add_test(sweep_test sweep_test.cc bifurc::pipeline)
# A one-node Slurm cluster on loopback runs tools/slurm/submit.sh (needs root and slurm-wlm).
add_test(NAME SlurmShardedSweep COMMAND bash ${CMAKE_SOURCE_DIR}/tests/tools/slurm_test.sh $<TARGET_FILE:bifurc>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(SlurmShardedSweep PROPERTIES TIMEOUT 900 COST 24)  # COST: tests/test_costs.cmake
bifurc_add_test(learned_test learned_test.cc bifurc::runner)
bifurc_add_test(bad_inputs_test bad_inputs_test.cc yaml-cpp opencv_imgcodecs)
bifurc_add_test(determinism_test determinism_test.cc bifurc::pipeline nlohmann_json::nlohmann_json)
bifurc_add_test(front_test front_test.cc)
# tools/report/: report.html (issue 28)
add_subdirectory(report)
# The field's file formats: PLUS, 3D Slicer, nnU-Net, MONAI (docs/file-formats.md); runs
# tests/tools/formats_reader.py (Debian's python3-vtk9) as the independent reader.
bifurc_add_test(formats_cli_test formats_cli_test.cc bifurc::formats bifurc::sim nlohmann_json::nlohmann_json)
# The Python module `bifurc` (tools/python/, docs/python.md): pytest under ctest.
add_subdirectory(python)
# Whole-process behaviour (issue 23), in the plain build only: under the sanitizers the dozen
# short runs would cost a minute of CI for no memory-safety coverage the other tests lack.
if(NOT BIFURC_SANITIZE)
# --out on a small tmpfs that fills up: one line naming the file, exit 2, no result.json
# (a user + mount namespace, skipped where the kernel forbids them).
add_test(NAME FullDisk COMMAND bash ${CMAKE_SOURCE_DIR}/tests/tools/full_disk_test.sh $<TARGET_FILE:bifurc>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(FullDisk PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
# Progress lines on a terminal (a pty), none with --quiet or a pipe.
add_test(NAME ProgressLines COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/tools/progress_test.py $<TARGET_FILE:bifurc>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(ProgressLines PROPERTIES TIMEOUT 120)
endif()
