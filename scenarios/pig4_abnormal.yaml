# The paper's "abnormal" pig 4, re-tuned by hand (delta_t 0.1 s, delta_bd 20 mm): a pig-like
# anatomy whose deep branch leaves at a shallow angle and whose vessels wind, so that the
# branches stay close over many frames. Tests the pig4 thresholds where the pigs ones struggle.
seed: 4
phantom:
  preset: pig
  artery:
    pfa_angle_deg: {mean: 14, sd: 0}
  geometry:
    tortuosity_mm: {mean: 2.0, sd: 0}
scan:                   # from 45 mm above the inguinal ligament, 160 mm: the pig's insertion range
  start_in_L_mm: [0, -45, 0]  # (20-50 mm above the carina, clipped where the sweep ends) is imaged on
  length_mm: 160          # every anatomy (tests/tools/runner/scenario_coverage_test.cc)
pipeline:
  preset: pig4
