# bifurc::scoring — an anatomy's truth as a file (truth.h: ground_truth.json), the scores of a
# detection against it (scoring.h: target and carina errors, false positives, insertion-range
# hits, matching; docs/scoring.md), the metric registry every metric is declared in (metrics.h:
# per run and aggregated; docs/metrics.md) and a score as JSON (score_json.h). Uses bifurc::core,
# bifurc::method and bifurc::segmentation (a run's segmentation quality).
add_library(bifurc_scoring
  truth.cc
  scoring.cc
  needle_outcome.cc
  metrics.cc
  score_json.cc
)
add_library(bifurc::scoring ALIAS bifurc_scoring)
target_include_directories(bifurc_scoring PUBLIC ${PROJECT_SOURCE_DIR})
bifurc_fuzz_coverage(truth.cc)
target_link_libraries(bifurc_scoring PUBLIC bifurc::core bifurc::method bifurc::segmentation)
