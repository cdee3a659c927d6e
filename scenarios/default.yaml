# Default scenario: a human right-leg femoral scene (frame L: docs/frames.md).
# Every phantom key and its default: docs/phantoms.md. The pipeline section is added by the
# pipeline issue.
seed: 1
phantom:
  preset: human
  insertion_range_mm: [20, 50]
