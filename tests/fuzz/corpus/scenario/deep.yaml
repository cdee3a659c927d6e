# A deep CFA (35 mm below the skin, as in obese patients): attenuation and the elevation
# beam widen and darken the lumen edges. Tests detection at depth.
seed: 1
phantom:
  preset: human
  artery:
    cfa_depth_mm: {mean: 35, sd: 0}
  tissue:
    fat_thickness_mm: {mean: 18, sd: 0}
pipeline:
  preset: pigs
