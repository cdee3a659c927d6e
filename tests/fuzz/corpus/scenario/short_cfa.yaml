# A short CFA (26 mm from the inguinal ligament to the bifurcation): the insertion range, 20 to
# 50 mm cranial of the carina, is clipped at the ligament to about 20-31 mm. Tests that scoring
# clips the range and that the insertion point still lands in what is left.
seed: 1
phantom:
  preset: human
  artery:
    cfa_length_mm: {mean: 26, sd: 0}
pipeline:
  preset: pigs
