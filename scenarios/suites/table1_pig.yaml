# The paper's Table I in simulation, pig row: 30 pig-like anatomies, the degraded segmentation
# at the paper's mean pig IoU (0.66), the pigs thresholds (docs/results.md).
name: table1_pig
runs:
  - {scenario: ../pig.yaml, seeds: 1..30, label: pig,
     set: {segmentation.backend: degraded, segmentation.target_iou: 0.66}}
