# The simulated wire-phantom calibration (docs/calibration.md): the tank and its wires for the
# B-mode synthesizer, and the UR3e's calibration trajectory (MuJoCo, private as in sim/robot).
include(${PROJECT_SOURCE_DIR}/sim/robot/mujoco_target.cmake)
target_sources(bifurc_sim PRIVATE
  calibration_config.cc
  wire_phantom.cc
  face_path.cc
  calibration_scan.cc
  wire_calibration_sim.cc
  freehand_calibration.cc
)
