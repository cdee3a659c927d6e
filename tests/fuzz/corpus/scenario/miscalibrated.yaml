# A probe-to-image calibration off by 3 degrees and 1 mm (true X_PI = assumed X_PI * error):
# every lifted point is displaced, more at depth. Tests how much a bad calibration costs.
seed: 1
phantom:
  preset: human
scan:
  poses: robot
  faults:
    calibration_rotation_deg: [3, 0, 0]
    calibration_translation_mm: [0, 1, 0]
pipeline:
  preset: pigs
