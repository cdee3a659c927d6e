# The paper's Table I in simulation, phantom row: 30 phantom-like anatomies, the degraded
# segmentation at the paper's phantom IoU (0.731), the phantom thresholds (docs/results.md).
name: table1_phantom
runs:
  - {scenario: ../phantom.yaml, seeds: 1..30, label: phantom,
     set: {segmentation.backend: degraded, segmentation.target_iou: 0.731}}
