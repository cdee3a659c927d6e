# The leg moves during the sweep (2 mm up and down over 4 s, as breathing and muscle tone
# move a limb); the robot does not know. Tests tracking and merging under subject motion.
seed: 1
phantom:
  preset: human
scan:
  poses: robot
  faults:
    subject_motion: periodic
    motion_direction_in_L: [0, 0, 1]
    amplitude_mm: 2
    period_s: 4
pipeline:
  preset: pigs
