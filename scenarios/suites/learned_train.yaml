# Training data of the shipped learned model (pipeline/models/vessels_unet_human.onnx):
# human-like anatomies of seeds 11..40, disjoint from every seed the regression suite and the
# evaluation (learned_eval.yaml) use. Made with
#   bifurc dataset scenarios/suites/learned_train.yaml --every 3 --out out/data/train
# (auto split by anatomy: 80 % train, 20 % val). docs/segmentation.md, "Model card".
name: learned_train
description: human anatomies, seeds 11..40, for training the shipped U-Net
runs:
  - {scenario: ../default.yaml, seeds: 11..40, label: human}
