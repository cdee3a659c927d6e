# Backends compared on the held-out population of scenarios/suites/learned_eval.yaml (anatomies
# the shipped learned model never saw): oracle, classical, learned (the shipped model, trained
# on human anatomies only) and degraded at the paper's IoU per subject. docs/segmentation.md,
# "Evaluation". Stages are shared: each anatomy is simulated once for all its backends.
#   bifurc suite scenarios/suites/learned_backends.yaml --out out/backends
name: learned_backends
description: held-out human, pig and phantom anatomies x segmentation backends
runs:
  - {scenario: ../default.yaml, seeds: 1..5, label: human-oracle}
  - {scenario: ../default.yaml, seeds: 1..5, label: human-classical, set: {segmentation.backend: classical}}
  - {scenario: ../default.yaml, seeds: 1..5, label: human-learned, set: {segmentation.backend: learned}}
  - {scenario: ../default.yaml, seeds: 1..5, label: human-degraded,
     set: {segmentation.backend: degraded, segmentation.target_iou: 0.75}}
  - {scenario: ../pig.yaml, seeds: 1..5, label: pig-oracle}
  - {scenario: ../pig.yaml, seeds: 1..5, label: pig-classical, set: {segmentation.backend: classical}}
  - {scenario: ../pig.yaml, seeds: 1..5, label: pig-learned, set: {segmentation.backend: learned}}
  - {scenario: ../pig.yaml, seeds: 1..5, label: pig-degraded,
     set: {segmentation.backend: degraded, segmentation.target_iou: 0.66}}
  - {scenario: ../phantom.yaml, seeds: 1..5, label: phantom-oracle}
  - {scenario: ../phantom.yaml, seeds: 1..5, label: phantom-classical, set: {segmentation.backend: classical}}
  - {scenario: ../phantom.yaml, seeds: 1..5, label: phantom-learned, set: {segmentation.backend: learned}}
  - {scenario: ../phantom.yaml, seeds: 1..5, label: phantom-degraded,
     set: {segmentation.backend: degraded, segmentation.target_iou: 0.73}}
