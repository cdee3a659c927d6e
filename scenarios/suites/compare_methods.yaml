# Methods side by side (issue 42, docs/your-method.md): BIFURC and the split baseline of
# tools/examples/split_baseline.py (a method from outside, run as a command on each recorded
# sweep) on the same ten paper-like pigs (seeds 2001..2010 of scenarios/suites/paper_pigs_eval.yaml,
# none used in any fit), both on the degraded segmentation with the paper_pigs profile at the
# paper's IoU. The arms differ by method only, so each anatomy is simulated and segmented once
# (the stage cache) and the summary, result.json's `comparison` and the page table the two with
# paired differences on the ten anatomies:
#   bifurc suite scenarios/suites/compare_methods.yaml --out out/compare_methods
name: compare_methods
description: BIFURC vs the split baseline (a command) on paper-like pigs 2001..2010
runs:
  - {scenario: ../pig_paper.yaml, seeds: 2001..2010, label: bifurc,
     set: {segmentation.backend: degraded, segmentation.degraded.profile: paper_pigs,
           segmentation.target_iou: 0.66, pipeline.bifurcation_pairs: any}}
  - {scenario: ../pig_paper.yaml, seeds: 2001..2010, label: split_baseline,
     set: {segmentation.backend: degraded, segmentation.degraded.profile: paper_pigs,
           segmentation.target_iou: 0.66, pipeline.bifurcation_pairs: any,
           method.backend: command, method.command: [tools/examples/split_baseline.py, $IN, $OUT]}}
