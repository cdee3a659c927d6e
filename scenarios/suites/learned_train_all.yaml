# Training data of the shipped all-preset U-Net (pipeline/segmentation/models/vessels_unet_all.onnx, issue 22):
# realistic frames (the synthesizer with every realism effect) of human, pig, paper-like pig and
# phantom anatomies, seeds 11..34 of each. None of these seeds is evaluated anywhere: the study
# (docs/results.md) and the regression suite use seeds 1..10 and 1001 on. Made with
#   bifurc dataset scenarios/suites/learned_train_all.yaml --every 4 --out out/data/train_all
name: learned_train_all
description: human, pig, paper-like pig and phantom anatomies, seeds 11..34, for the all-preset U-Net
runs:
  - {scenario: ../default.yaml, seeds: 11..34, label: human}
  - {scenario: ../pig.yaml, seeds: 11..34, label: pig}
  - {scenario: ../pig_paper.yaml, seeds: 11..34, label: pig_paper}
  - {scenario: ../phantom.yaml, seeds: 11..34, label: phantom}
