# BIFURC recorded sweep (docs/recorded-sweep-format.md)
image_width_px: 256
image_height_px: 256
pixel_spacing_mm: [0.1484375, 0.1953125]
X_PI:
  translation_mm: [-18.92578125, 0, 0]
  rotation_wxyz: [1, 0, 0, 0]
pose_time_offset_s: 0
frames: frames.csv
