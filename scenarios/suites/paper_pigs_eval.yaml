# The paper's Table I, pig row, in simulation (issue 22): 50 paper-like pig anatomies (seeds
# 2001..2050, none used in any fit: the paper_pigs profile and the label model were fitted on 1001..1250), the
# degraded segmentation with the paper_pigs profile at the paper's IoU, the pigs thresholds, the
# paper's bifurcation rule (pipeline.bifurcation_pairs any, under which the profile was fitted,
# and pipeline.erosion_vanishing drop, pinned)
# and the expert-label model fitted with it (the paper scored against clinicians' labels). Compare
# its aggregate with the paper's 85.7 % success, one false positive in seven subjects and
# 7.66 +- 4.91 mm (docs/results.md):
#   bifurc suite scenarios/suites/paper_pigs_eval.yaml --out out/paper_pigs_eval
name: paper_pigs_eval
description: paper-like pigs 2001..2050, paper_pigs profile at IoU 0.66, expert-label model
runs:
  - {scenario: ../pig_paper.yaml, seeds: 2001..2050, label: pig_paper,
     set: {segmentation.backend: degraded, segmentation.degraded.profile: paper_pigs,
           segmentation.target_iou: 0.66, scoring.label_along_sweep_sd_mm: 8,
           scoring.label_in_plane_sd_mm: 0, pipeline.bifurcation_pairs: any, pipeline.erosion_vanishing: drop}}
