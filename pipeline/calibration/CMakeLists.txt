# Wire-phantom calibration of X_PI and the pose/image time offset (docs/calibration.md): part of
# bifurc::pipeline (it must serve real recorded sweeps, so nothing here depends on sim/).
# Eigen's unsupported LevenbergMarquardt and NumericalDiff are header-only.
target_sources(bifurc_pipeline PRIVATE
  wires_file.cc
  wire_echoes.cc
  pose_spline.cc
  wire_calibration.cc
  calibration_file.cc
)
