# The regression suite CI runs (tests/tools/studies/suite_test.cc): every phantom preset with every
# segmentation backend, plus the scoring edge cases (nothing to find, a clipped range) and
# robot poses. 14 runs on 7 anatomies; stages are shared between runs of one anatomy.
# Baseline: regression.baseline.json (bifurc suite ... --baseline F --update-baseline).
name: regression
description: presets x backends, uncovered target, clipped range, robot poses
runs:
  - {scenario: ../default.yaml, seeds: 1..2, label: human-oracle}
  - {scenario: ../default.yaml, seeds: 1, label: human-degraded,
     set: {segmentation.backend: degraded, segmentation.target_iou: 0.75}}
  - {scenario: ../default.yaml, seeds: 1, label: human-classical, set: {segmentation.backend: classical}}
  - {scenario: ../pig.yaml, seeds: 1..2, label: pig-oracle}
  - {scenario: ../pig.yaml, seeds: 1, label: pig-degraded,
     set: {segmentation.backend: degraded, segmentation.target_iou: 0.66}}
  - {scenario: ../pig.yaml, seeds: 1, label: pig-classical, set: {segmentation.backend: classical}}
  - {scenario: ../phantom.yaml, seeds: 1, label: phantom-oracle}
  - {scenario: ../phantom.yaml, seeds: 1, label: phantom-degraded,
     set: {segmentation.backend: degraded, segmentation.target_iou: 0.73}}
  - {scenario: ../phantom.yaml, seeds: 1, label: phantom-classical, set: {segmentation.backend: classical}}
  - {scenario: ../no_bifurcation.yaml, seeds: 1}
  - {scenario: ../short_cfa.yaml, seeds: 1}
  - {scenario: ../robot.yaml, seeds: 1}
tolerances:
  target_error_mean_mm: 0.5
  target_error_p90_mm: 1.0
  success_rate: 0.0
  false_positives_per_scan: 0.0
  insertion_hit_rate: 0.0
  mean_iou: 0.01
