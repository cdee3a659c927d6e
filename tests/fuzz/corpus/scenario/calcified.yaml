# A calcified plaque on the CFA wall 15 mm above the bifurcation: a bright echo with an
# acoustic shadow below it that darkens part of the lumen and the tissue behind it. Tests
# segmentation and tracking through a shadow (use with the classical backend).
seed: 1
phantom:
  preset: human
  plaque:
    enabled: true
    diameter_mm: {mean: 3, sd: 0}
    position_mm: {mean: -15, sd: 0}
segmentation:
  backend: classical
pipeline:
  preset: pigs
