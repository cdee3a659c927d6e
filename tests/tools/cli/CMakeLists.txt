# tests for tools/cli/: the bifurc CLI as a user runs it (build/bin/bifurc)
bifurc_add_test(cli_test cli_test.cc bifurc::pipeline bifurc::sim)
# The options the scenario commands share, parsed by the real app (cli_common.h).
bifurc_add_test(cli_common_test cli_common_test.cc bifurc::cli)
bifurc_add_test(preset_matrix_test preset_matrix_test.cc bifurc::phantoms)
# bifurc calibrate (docs/calibration.md)
bifurc_add_test(cli_calibrate_test cli_calibrate_test.cc bifurc::pipeline bifurc::formats bifurc::sim opencv_imgcodecs nlohmann_json::nlohmann_json)
bifurc_add_test(learned_test learned_test.cc bifurc::runner)
bifurc_add_test(bad_inputs_test bad_inputs_test.cc yaml-cpp opencv_imgcodecs)
# Methods and segmentations from outside through the CLI (docs/your-method.md).
bifurc_add_test(outside_cli_test outside_cli_test.cc nlohmann_json::nlohmann_json)
# The field's file formats: PLUS, 3D Slicer, nnU-Net, MONAI (docs/file-formats.md); runs
# formats_reader.py (Debian's python3-vtk9) as the independent reader.
bifurc_add_test(formats_cli_test formats_cli_test.cc bifurc::formats bifurc::sim nlohmann_json::nlohmann_json)
# Whole-process behaviour, in the plain build only: under the sanitizers the dozen short runs
# would cost a minute of CI for no memory-safety coverage the other tests lack.
if(NOT BIFURC_SANITIZE)
# Same bytes across processes and job counts, atomic results when killed.
bifurc_add_test(determinism_test determinism_test.cc bifurc::pipeline nlohmann_json::nlohmann_json)
# The static front's recorded answers equal what bifurc-full prints.
bifurc_add_test(front_test front_test.cc)
# A one-node Slurm cluster on loopback runs tools/scripts/slurm/submit.sh (needs root and slurm-wlm).
add_test(NAME SlurmShardedSweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:bifurc>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(SlurmShardedSweep PROPERTIES TIMEOUT 900 COST 24 ENVIRONMENT "${BIFURC_TEST_CACHE_ENVIRONMENT}")  # COST: tests/test_costs.cmake
# Vessel typing end to end: run types the vein out, detect on the saved sweep agrees (the
# typing code itself runs under the sanitizers in tests/pipeline/method/vessel_typing_test.cc).
bifurc_add_test(vessel_typing_cli_test vessel_typing_cli_test.cc nlohmann_json::nlohmann_json)
# --out on a small tmpfs that fills up: one line naming the file, exit 2, no result.json
# (a user + mount namespace, skipped where the kernel forbids them).
add_test(NAME FullDisk COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_disk_test.sh $<TARGET_FILE:bifurc>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(FullDisk PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 ENVIRONMENT "${BIFURC_TEST_CACHE_ENVIRONMENT}")
# Progress lines on a terminal (a pty), none with --quiet or a pipe.
add_test(NAME ProgressLines COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/progress_test.py $<TARGET_FILE:bifurc>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(ProgressLines PROPERTIES TIMEOUT 120 ENVIRONMENT "${BIFURC_TEST_CACHE_ENVIRONMENT}")
endif()
