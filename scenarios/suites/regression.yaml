# The regression suite CI runs (tests/tools/studies/suite_test.cc): every phantom preset with every
# segmentation backend, the paper-like pig (scenarios/pig_paper.yaml) with the paper_pigs
# profile, plus the scoring edge cases (nothing to find, a clipped range) and robot poses.
# 22 runs on 8 anatomies; stages are shared between runs of one anatomy.
# The learned runs use the shipped model (pipeline/segmentation/models/, trained on seeds 11..34): a
# change to the image model that leaves the model behind shows as their IoU and metrics
# falling against the baseline (then retrain: docs/segmentation.md, "Model card").
# Baseline: regression.baseline.json (bifurc suite ... --baseline F --update-baseline).
name: regression
description: presets x backends, uncovered target, clipped range, robot poses
runs:
  - {scenario: ../default.yaml, seeds: 1..2, label: human-oracle}
  - {scenario: ../default.yaml, seeds: 1, label: human-degraded,
     set: {segmentation.backend: degraded, segmentation.target_iou: 0.75}}
  - {scenario: ../default.yaml, seeds: 1, label: human-classical, set: {segmentation.backend: classical}}
  - {scenario: ../default.yaml, seeds: 1, label: human-learned, set: {segmentation.backend: learned}}
  - {scenario: ../pig.yaml, seeds: 1..2, label: pig-oracle}
  - {scenario: ../pig.yaml, seeds: 1, label: pig-degraded,
     set: {segmentation.backend: degraded, segmentation.target_iou: 0.66}}
  - {scenario: ../pig.yaml, seeds: 1, label: pig-classical, set: {segmentation.backend: classical}}
  - {scenario: ../pig.yaml, seeds: 1, label: pig-learned, set: {segmentation.backend: learned}}
  # Issue 25: colour Doppler with a 15 deg heel-toe tilt, vessel typing from it (exact masks).
  - {scenario: ../pig.yaml, seeds: 1, label: pig-doppler,
     set: {scan.tilt_deg: 15, ultrasound.doppler.enabled: true, pipeline.vessel_typing: doppler}}
  # The same with thin sections kept by the erosion (docs/results.md, "Segments that erode away").
  - {scenario: ../pig.yaml, seeds: 2, label: pig-doppler-keep-last,
     set: {scan.tilt_deg: 15, ultrasound.doppler.enabled: true, pipeline.vessel_typing: doppler,
           pipeline.erosion_vanishing: keep_last}}
  - {scenario: ../pig_paper.yaml, seeds: 1, label: pig_paper-oracle}
  - {scenario: ../pig_paper.yaml, seeds: 1, label: pig_paper-degraded,
     set: {segmentation.backend: degraded, segmentation.degraded.profile: paper_pigs,
           segmentation.target_iou: 0.66}}
  - {scenario: ../pig_paper.yaml, seeds: 1, label: pig_paper-learned, set: {segmentation.backend: learned}}
  - {scenario: ../phantom.yaml, seeds: 1, label: phantom-oracle}
  - {scenario: ../phantom.yaml, seeds: 1, label: phantom-degraded,
     set: {segmentation.backend: degraded, segmentation.target_iou: 0.73}}
  - {scenario: ../phantom.yaml, seeds: 1, label: phantom-classical, set: {segmentation.backend: classical}}
  - {scenario: ../phantom.yaml, seeds: 1, label: phantom-learned, set: {segmentation.backend: learned}}
  - {scenario: ../no_bifurcation.yaml, seeds: 1}
  - {scenario: ../short_cfa.yaml, seeds: 1}
  - {scenario: ../robot.yaml, seeds: 1}
tolerances:
  target_error_mean_mm: 0.5
  target_error_p90_mm: 1.0
  success_rate: 0.0
  false_positives_per_scan: 0.0
  insertion_hit_rate: 0.0
  mean_iou: 0.01
  unknown_cause_share: 0.0   # every failing run has a cause the diagnosis names (docs/diagnosis.md)
