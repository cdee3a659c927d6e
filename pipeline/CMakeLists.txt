# bifurc::pipeline — the BIFURC detection method (paper section METHODS) and the shared
# foundations every other target uses: errors, strict YAML configs, poses, recorded sweeps.
add_library(bifurc_pipeline
  check.cc
  file_io.cc
  strict_json.cc
  yaml_archive.cc
  pose.cc
  recorded_sweep.cc
  pipeline_config.cc
  circle.cc
  erosion.cc
  detection.cc
  lifting.cc
  hungarian.cc
  dbscan.cc
  tracking.cc
  line_fit.cc
  merging.cc
  bifurcation.cc
  pipeline.cc
  result_io.cc
  truth.cc
  scoring.cc
  segmentation.cc
  segmentation_degraded.cc
  segmentation_classical.cc
)
add_library(bifurc::pipeline ALIAS bifurc_pipeline)
target_include_directories(bifurc_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
bifurc_fuzz_coverage(check.cc file_io.cc strict_json.cc yaml_archive.cc recorded_sweep.cc pipeline_config.cc truth.cc)
target_link_libraries(bifurc_pipeline
  PUBLIC Eigen3::Eigen yaml-cpp opencv_core nlohmann_json::nlohmann_json
  PRIVATE opencv_imgproc opencv_imgcodecs)
