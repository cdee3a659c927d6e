# A freehand tracked N-wire calibration as PLUS's fCal records one (docs/calibration.md, "A
# simulated freehand recording"): `bifurc calibrate scenarios/calibration_freehand.yaml --out DIR`
# writes DIR/plus/calibration.igs.mha, validation.igs.mha (ProbeToTracker, ReferenceToTracker,
# MFA, ElementSpacing 1 1 1, no ImageToProbe) and PlusDeviceSet_bifurc_freehand.xml, then
# calibrates from them without a prior, as `--sweep ... --wires ...xml --validation ...` does.
# Injected: the true pixel spacing 1 % wider and 1 % shorter than the nominal one the device set
# states, 0.3 deg of skew, a 40 ms pose delay, tracking noise of a good optical tracker (0.02 mm,
# 0.01 deg per marker and axis), 2 % of frames with the reference marker occluded.
seed: 1
scan:
  frame_rate_hz: 30
  faults:
    pose_delay_ms: 40
calibration:
  acquisition: freehand
  phantom:
    # An fCal-like phantom: three stacked N-wires 30 mm wide, 10 mm apart, wires 40 mm long,
    # the diagonals 5 mm inside the side wires, alternating.
    wire_length_mm: 40
    n_wires:
      - {centre_x_mm: 0, depth_mm: 15, width_mm: 30, diagonal: falling, diagonal_inset_mm: 5}
      - {centre_x_mm: 0, depth_mm: 25, width_mm: 30, diagonal: rising, diagonal_inset_mm: 5}
      - {centre_x_mm: 0, depth_mm: 35, width_mm: 30, diagonal: falling, diagonal_inset_mm: 5}
    parallel_wires: []
  trajectory:
    start_in_T_mm: [0, -10, -3]
  freehand:
    pixel_spacing_error_percent: [1, -1]
    skew_deg: 0.3
    tracking_noise_mm: 0.02
    tracking_noise_deg: 0.01
    invalid_tracking_fraction: 0.02
    tremor_mm: 0.1
    tremor_deg: 0.1
  estimator:
    solver:
      pose_noise_mm: 0.05   # the two markers' noise where it lifts the echoes (docs/calibration.md)
