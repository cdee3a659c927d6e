# CAE Blue Phantom-like gel phantom (the paper's phantom subject) with the paper's phantom
# thresholds: large, clean, well-separated elliptical lumens of blood-mimicking fluid in a
# tissue-mimicking gel. Tests the method where segmentation is easy.
seed: 1
phantom:
  preset: phantom
pipeline:
  preset: phantom       # paper Table "hyper-parameters": delta_n 8, delta_s 23, delta_bd 40
ultrasound:
  tgc_db_per_cm: 5      # the gel attenuates 2 x 0.5 dB/cm/MHz x 5 MHz = 5 dB/cm (docs/ultrasound.md)
