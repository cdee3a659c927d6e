# bifurc::calibration — wire-phantom calibration of X_PI and the pose/image time offset
# (docs/calibration.md): the wires file, echo detection, the pose spline, the solver and the
# calibration file. Uses bifurc::core and bifurc::method (lifting, Hungarian matching); nothing
# here depends on sim/, since it must serve real recorded sweeps.
# Eigen's unsupported LevenbergMarquardt and NumericalDiff are header-only.
add_library(bifurc_calibration
  image_plane.cc
  n_wire.cc
  wires_file.cc
  wire_echoes.cc
  pose_spline.cc
  wire_calibration.cc
  calibration_file.cc
  calibration_validation.cc
)
add_library(bifurc::calibration ALIAS bifurc_calibration)
target_include_directories(bifurc_calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_calibration PUBLIC bifurc::core bifurc::method PRIVATE opencv_imgproc)
