# bifurc::segmentation — vessel masks from B-mode frames: the backends oracle (the exact labels),
# degraded (the labels with measured-looking errors), classical (thresholds and shape filters)
# and learned (a U-Net run by OpenCV DNN through a plugin), with their configuration
# (segmentation_config.h), the backend table (backends.h) and the shipped model (models/).
# Uses bifurc::core only.
add_library(bifurc_segmentation
  backends.cc
  segmentation.cc
  segmentation_degraded.cc
  segmentation_classical.cc
  learned_model.cc
)
add_library(bifurc::segmentation ALIAS bifurc_segmentation)
target_include_directories(bifurc_segmentation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_segmentation PUBLIC bifurc::core PRIVATE opencv_imgproc ${CMAKE_DL_LIBS})
# Where the learned backend finds its plugin and the shipped model (also looked up beside the
# executable: learned_model.cc).
target_compile_definitions(bifurc_segmentation PRIVATE
  BIFURC_LEARNED_PLUGIN_PATH="$<TARGET_FILE:bifurc_learned>"
  BIFURC_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")

# libbifurc_learned.so — the only target linking opencv_dnn: the learned backend dlopens it
# when a scan uses the network, so no command pays for loading OpenCV DNN at start-up
# (learned_plugin.h, docs/segmentation.md). Built beside the executables.
add_library(bifurc_learned MODULE learned_plugin.cc)
target_include_directories(bifurc_learned PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_learned PRIVATE opencv_core opencv_dnn)
set_target_properties(bifurc_learned PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  CXX_VISIBILITY_PRESET hidden)
add_dependencies(bifurc_segmentation bifurc_learned)
