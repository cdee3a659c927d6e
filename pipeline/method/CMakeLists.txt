# bifurc::method — BIFURC itself (the paper's METHODS): its configuration (pipeline_config.h),
# erosion and the erosion tree, circle detection, lifting to 3D, Hungarian tracking and DBSCAN,
# line fits, merging, bifurcations and the insertion point (pipeline.h runs them in order), and
# the result files of a detection (result_io.h); and methods from outside, a program on a recorded
# sweep folder or a Python function, whose predictions.json become the same bifurcations
# (method_config.h, outside_method.h). Uses bifurc::core only.
add_library(bifurc_method
  pipeline_config.cc
  circle.cc
  erosion.cc
  erosion_tree.cc
  detection.cc
  lifting.cc
  hungarian.cc
  dbscan.cc
  tracking.cc
  line_fit.cc
  merging.cc
  bifurcation.cc
  vessel_typing.cc
  pipeline.cc
  result_io.cc
  outside_method.cc
)
add_library(bifurc::method ALIAS bifurc_method)
target_include_directories(bifurc_method PUBLIC ${PROJECT_SOURCE_DIR})
bifurc_fuzz_coverage(pipeline_config.cc)
target_link_libraries(bifurc_method PUBLIC bifurc::core PRIVATE opencv_imgproc Threads::Threads)
