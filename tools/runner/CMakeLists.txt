# tools/runner/ — one scenario, end to end.
# bifurc::scenario: the scenario file aggregating every module's config section (scenario.h),
# on its own so that the key reference and the scenario fuzzers link nothing else.
add_library(bifurc_scenario scenario.cc)
add_library(bifurc::scenario ALIAS bifurc_scenario)
target_include_directories(bifurc_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_scenario PUBLIC bifurc::pipeline bifurc::sim bifurc::phantoms)
bifurc_fuzz_coverage_target(bifurc_scenario)

# bifurc::runner: anatomy -> poses -> frames -> segmentation -> BIFURC -> score as calls over
# values (runner.h, its stages in stages.h, what each stage reads and its key in stage_keys.h,
# the stages as functions in stage_make.h),
# the stage cache and its scan files (scan_file.h),
# the on-disk anatomy cache (anatomy_cache.h), the anatomy truth of a run (anatomy_truth.h), the scan's calibration and summary
# (scan_calibration.h, scan_summary.h), detection on recorded sweeps (recorded_detect.h), the
# diagnosis of a run (run_diagnosis.h),
# image files (image_files.h), progress lines (progress.h) and text helpers (text_helpers.h).
# Uses pipeline/, phantoms/, sim/ and bifurc::scenario.
add_library(bifurc_runner
  anatomy_cache.cc
  anatomy_truth.cc
  runner.cc
  stage_keys.cc
  stage_make.cc
  needle_stage.cc
  needle_frames.cc
  image_files.cc
  scan_summary.cc
  scan_file.cc
  scan_calibration.cc
  recorded_detect.cc
  run_diagnosis.cc
  progress.cc
)
add_library(bifurc::runner ALIAS bifurc_runner)
target_include_directories(bifurc_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_runner PUBLIC bifurc::scenario bifurc::ultrasound_phantom bifurc::phantoms
  bifurc::pipeline bifurc::sim bifurc::formats PRIVATE opencv_imgproc Threads::Threads ${CMAKE_DL_LIBS})
bifurc_fuzz_coverage_target(bifurc_runner)
