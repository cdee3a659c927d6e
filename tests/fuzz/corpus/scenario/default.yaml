# Default scenario: a human right-leg femoral scene (frame L: docs/frames.md), a straight
# sweep at 0.05 m/s and the oracle segmentation. Tests the whole chain in its easiest setting.
# Every key, its type, default and range: docs/scenario-keys.md (or `bifurc keys`).
seed: 1
phantom:
  preset: human
  insertion_range_mm: [20, 50]
pipeline:
  preset: pigs          # paper Table "hyper-parameters"; readings in docs/pipeline.md
