# bifurc::scoring — an anatomy's truth as a file (truth.h: ground_truth.json) and the scores of a
# detection against it (scoring.h: target and carina errors, false positives, insertion-range
# hits, matching; docs/scoring.md). Uses bifurc::core and bifurc::method.
add_library(bifurc_scoring
  truth.cc
  scoring.cc
)
add_library(bifurc::scoring ALIAS bifurc_scoring)
target_include_directories(bifurc_scoring PUBLIC ${PROJECT_SOURCE_DIR})
bifurc_fuzz_coverage(truth.cc)
target_link_libraries(bifurc_scoring PUBLIC bifurc::core bifurc::method)
