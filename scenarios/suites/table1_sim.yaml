# The paper's Table I in simulation (issue 22, docs/results.md): six paper-like pigs
# (scenarios/pig_paper.yaml, seeds 3001..3006) and one phantom (seed 3001), none used in any fit
# or training, scored against the expert-label model (scoring.label_along_sweep_sd_mm 8, fitted
# with the paper_pigs profile). Two segmentations: the degraded paper profiles at the paper's
# IoUs (pigs 0.66, phantom 0.731), and the shipped learned U-Net ("the paper's pipeline in
# simulation"), both with the paper's bifurcation rule (pipeline.bifurcation_pairs any) and the erosion they were fitted with (pipeline.erosion_vanishing drop, pinned). tools/scripts/table1.py prints the table:
#   bifurc suite scenarios/suites/table1_sim.yaml --out out/study/table1 && tools/scripts/table1.py out/study/table1
name: table1_sim
description: six paper-like pigs and a phantom, degraded paper profiles and the learned U-Net
runs:
  - {scenario: ../pig_paper.yaml, seeds: 3001..3006, label: pig-degraded,
     set: {segmentation.backend: degraded, segmentation.degraded.profile: paper_pigs,
           segmentation.target_iou: 0.66, scoring.label_along_sweep_sd_mm: 8,
           pipeline.bifurcation_pairs: any, pipeline.erosion_vanishing: drop}}
  - {scenario: ../phantom.yaml, seeds: 3001, label: phantom-degraded,
     set: {segmentation.backend: degraded, segmentation.degraded.profile: paper_phantom,
           segmentation.target_iou: 0.731, scoring.label_along_sweep_sd_mm: 8,
           pipeline.bifurcation_pairs: any, pipeline.erosion_vanishing: drop}}
  - {scenario: ../pig_paper.yaml, seeds: 3001..3006, label: pig-learned,
     set: {segmentation.backend: learned, scoring.label_along_sweep_sd_mm: 8,
           pipeline.bifurcation_pairs: any, pipeline.erosion_vanishing: drop}}
  - {scenario: ../phantom.yaml, seeds: 3001, label: phantom-learned,
     set: {segmentation.backend: learned, scoring.label_along_sweep_sd_mm: 8,
           pipeline.bifurcation_pairs: any, pipeline.erosion_vanishing: drop}}
