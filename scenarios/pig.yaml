# Pig-like anatomy (the paper's animal subjects) with the paper's pigs thresholds: smaller
# vessels packed closer, the vein beside the artery, the deep branch arising high.
seed: 1
phantom:
  preset: pig
scan:                   # from 45 mm above the inguinal ligament, 160 mm: the pig's insertion range
  start_in_L_mm: [0, -45, 0]  # (20-50 mm above the carina, clipped where the sweep ends) is imaged on
  length_mm: 160          # every anatomy (tests/tools/runner/scenario_coverage_test.cc)
pipeline:
  preset: pigs          # paper Table "hyper-parameters": delta_n 3, delta_s 6, delta_bd 10
