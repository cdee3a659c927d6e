# The MuJoCo UR3e holds the probe (docs/robot.md): real contact, servo tracking error and DH
# forward kinematics of the measured joints give the recorded poses; no faults. Tests the
# chain with robot poses in the robot base frame W instead of the ideal straight sweep.
seed: 1
phantom:
  preset: human
scan:
  poses: robot
pipeline:
  preset: pigs
