# Every fault at a magnitude a real setup has (sources in docs/scenarios.md): a residual
# wire-phantom calibration error, a residual clock offset with jitter, encoder noise, a little
# subject motion and rare dropped frames. Tests the method as it would run on a real robot.
seed: 1
phantom:
  preset: human
scan:
  poses: robot
  faults:
    calibration_translation_mm: [0.5, 0.5, 0.5]   # wire-phantom calibration RMS ~0.5-1 mm
    calibration_rotation_deg: [0.5, 0.5, 0.5]     # and ~0.5 deg residual rotation
    pose_delay_ms: 5                              # residual after temporal calibration
    pose_jitter_ms: 2                             # ROS timestamp jitter
    encoder_noise_deg: 0.005                      # UR joint encoder quantisation/noise
    subject_motion: periodic
    motion_direction_in_L: [0, 0, 1]
    amplitude_mm: 0.5                             # a lying, relaxed subject
    period_s: 4
    drop_probability: 0.01                        # frames lost in transport
pipeline:
  preset: pigs
