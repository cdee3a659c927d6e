seed: 3
pipeline:
  preset: phantom
  delta_s_px: 8
scan:
  length_mm: 40
#--set
segmentation.backend=degraded
segmentation.target_iou=0.7
probe.depth_mm=40
pipeline.erosion_rule=box_threshold
