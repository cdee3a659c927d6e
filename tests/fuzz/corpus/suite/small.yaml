name: small
description: two scenarios, seeds as a range and a list, overrides as a map and a list
runs:
  - scenario: ../default.yaml
    seeds: 1..3
    label: human
    set: {segmentation.backend: degraded, segmentation.target_iou: 0.75}
  - scenario: ../pig.yaml
    seeds: [4, 7]
    set: [pipeline.delta_s_px=8, scan.length_mm=30]
tolerances:
  target_error_mean_mm: 0.5
  mean_iou: 0.02
