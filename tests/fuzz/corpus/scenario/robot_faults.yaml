scan:
  poses: robot
  faults:
    pose_delay_ms: 10
#--set
seed=18446744073709551615
scan.faults.pose_delay_ms=0
