# every key, quoted and flow forms
image_width_px: 640
image_height_px: 480
pixel_spacing_mm: [0.0625, 0.0625]
X_PI: {translation_mm: [-20, 0.5, 0], rotation_wxyz: [0.7071067811865476, 0, 0, 0.7071067811865475]}
pose_time_offset_s: -0.012
frames: "rows.csv"
