# Pig-like anatomy (the paper's animal subjects) with the paper's pigs thresholds: smaller
# vessels packed closer, the vein beside the artery, the deep branch arising high.
seed: 1
phantom:
  preset: pig
pipeline:
  preset: pigs          # paper Table "hyper-parameters": delta_n 3, delta_s 6, delta_bd 10
