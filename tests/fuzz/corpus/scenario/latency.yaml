# Poses sampled 50 ms (+- 5 ms jitter) after their images, uncompensated (sweep.yaml says 0): at
# 50 mm/s every point is lifted 2.5 mm along the sweep. Tests the pose/image clock offset.
seed: 1
phantom:
  preset: human
scan:
  poses: robot
  faults:
    pose_delay_ms: 50
    pose_jitter_ms: 5
pipeline:
  preset: pigs
