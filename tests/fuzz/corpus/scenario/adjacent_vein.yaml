# Artery and vein touching (wall to wall 0.3 mm), as the paper's pig images show: a
# segmentation that merges adjacent vessels (degraded at IoU 0.8, merging in most frames) joins
# them into one blob. Tests the method's named weakness: adjacent vessels.
seed: 1
phantom:
  preset: human
  vein:
    medial_offset_mm: {mean: 9.8, sd: 0}
    depth_offset_mm: {mean: 0, sd: 0}
  artery:
    cfa_diameter_mm: {mean: 6.5, sd: 0}
  geometry:
    min_vessel_gap_mm: 0.1
segmentation:
  backend: degraded
  target_iou: 0.8
  degraded:
    merge_probability: 0.9
    merge_gap_px: 9
pipeline:
  preset: pigs
