# bifurc::studies — many runs of the runner: suites with baselines and tolerances (suite.h),
# parameter sweeps: their spec (sweep_spec.h), run, shards and merge (sweep.h), and training
# datasets; methods side by side in a suite (comparison.h: intervals and paired tests through
# Boost.Math's distributions, header-only). Uses bifurc::runner.
find_package(Boost 1.74 REQUIRED)
add_library(bifurc_studies
  suite.cc
  comparison.cc
  sweep_spec.cc
  sweep.cc
  dataset.cc
)
add_library(bifurc::studies ALIAS bifurc_studies)
target_include_directories(bifurc_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_studies PUBLIC bifurc::runner PRIVATE bifurc::formats Boost::headers opencv_imgproc Threads::Threads)
bifurc_fuzz_coverage_target(bifurc_studies)
