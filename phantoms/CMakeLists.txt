# bifurc::phantoms — procedural vessel trees as CGAL surfaces plus ground truth.
# CGAL is PRIVATE and confined to mesher.cc and phantom.cc; the public headers are Eigen-only.
find_package(CGAL REQUIRED)

add_library(bifurc_phantoms
  phantom_config.cc
  vessel_tree.cc
  triangle_mesh.cc
  femoral_scene.cc
  ground_truth.cc
  line_trace.cc
  mesher.cc
  phantom.cc
)
add_library(bifurc::phantoms ALIAS bifurc_phantoms)
bifurc_fuzz_coverage(phantom_config.cc)
# Unity build (CMakeLists.txt): the two CGAL sources compile on their own (one batch of both is
# ~100 s under the sanitizers, which everything downstream would wait for), the rest together.
set_target_properties(bifurc_phantoms PROPERTIES UNITY_BUILD_MODE GROUP)
set_source_files_properties(phantom_config.cc vessel_tree.cc triangle_mesh.cc femoral_scene.cc ground_truth.cc line_trace.cc
  PROPERTIES UNITY_GROUP plain)
target_include_directories(bifurc_phantoms PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_phantoms
  PUBLIC bifurc::core opencv_core
  PRIVATE CGAL::CGAL)
