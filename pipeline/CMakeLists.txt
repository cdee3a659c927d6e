# pipeline/ — the BIFURC method and what it stands on, one library per room:
#   core/          bifurc::core          errors and checks, strict YAML/JSON, poses, image files,
#                                        recorded sweeps, small shared helpers (uses nothing of ours)
#   segmentation/  bifurc::segmentation  masks from B-mode: oracle, degraded, classical, learned (core)
#   method/        bifurc::method        erosion ... insertion point, the paper's METHODS (core)
#   scoring/       bifurc::scoring       anatomy truth files and scores against them (core, method)
#   calibration/   bifurc::calibration   the wire-phantom calibration estimator (core)
#   formats/       bifurc::formats       PLUS, 3D Slicer, nnU-Net, MONAI files (core)
#   needle/        bifurc::needle        the needle plan from BIFURC's insertion site (core, method)
# Nothing under pipeline/ uses phantoms/, sim/ or tools/: it must serve real recorded sweeps.
# bifurc::pipeline links all of them, for programs that use the whole method side.
add_subdirectory(core)
add_subdirectory(segmentation)
add_subdirectory(method)
add_subdirectory(scoring)
add_subdirectory(calibration)
add_subdirectory(formats)
add_subdirectory(needle)

add_library(bifurc_pipeline INTERFACE)
add_library(bifurc::pipeline ALIAS bifurc_pipeline)
target_link_libraries(bifurc_pipeline INTERFACE bifurc::core bifurc::segmentation bifurc::method
  bifurc::scoring bifurc::calibration bifurc::needle)
