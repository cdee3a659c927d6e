# The sweep ends above the bifurcation (25 mm of a 45 mm CFA): there is nothing to find. A
# correct run reports no bifurcation, no false positive, and the target as not covered.
seed: 1
phantom:
  preset: human
  artery:
    cfa_length_mm: {mean: 45, sd: 0}
scan:
  length_mm: 25
pipeline:
  preset: pigs
