# bifurc::studies — many runs of the runner: suites with baselines and tolerances (suite.h),
# parameter sweeps: their spec (sweep_spec.h), run, shards and merge (sweep.h), and training
# datasets. Uses bifurc::runner.
add_library(bifurc_studies
  suite.cc
  sweep_spec.cc
  sweep.cc
  dataset.cc
)
add_library(bifurc::studies ALIAS bifurc_studies)
target_include_directories(bifurc_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_studies PUBLIC bifurc::runner PRIVATE bifurc::formats opencv_imgproc Threads::Threads)
bifurc_fuzz_coverage_target(bifurc_studies)
