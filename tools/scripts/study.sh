#!/usr/bin/env bash
# The study behind docs/results.md (issue 22), step by step. Every step is resumable: a sweep
# picks up its finished rows (rows.journal), a suite or table is skipped when its result.json
# exists. Rerun the script after an interruption; remove a step's folder to redo it.
#
#   tools/scripts/study.sh [STEP...]      steps: fit labels table1 eval populations bdt iou pairs lag needle needle_faults
#                                 vanishing tables (default: all, in this order)
#
# Seeds (docs/results.md, "Seeds"): fits 1001-1250 (pigs) and 1001-1016 (phantom); the learned
# model's training 11-34 and its held-out test 1-5; the Table I analog 3001-3006 (pigs) and
# 3001 (phantom); every population 2001-2050. No seed is used in two of these roles.
# Needs a build (tools/setup.sh). About 2 to 3 hours on 2 cores, most of it the fits.
set -euo pipefail
cd "$(dirname "$0")/../.."
b=${BIFURC:-build/bin/bifurc}  # BIFURC=FILE: another binary (a copy, while build/ is rebuilt)
O=out/study
C="--cache out/cache"
mkdir -p "$O"
steps=("$@")
[ ${#steps[@]} -eq 0 ] && steps=(fit labels table1 eval populations bdt iou pairs lag needle needle_faults vanishing tables)

# The paper's Table I as targets of the fits (7 subjects: sd/sqrt(7) for means, the binomial and
# Poisson standard errors for the rates, sd/sqrt(2(n-1)) for the sd).
PAPER_MATCH="--match success_rate=0.857/0.13 --match false_positives_per_scan=0.143/0.14 \
  --match target_error_mean_mm=7.66/1.86 --match target_error_sd_mm=4.91/1.42 --match mean_iou=0.659/0.023"
# (--set order is part of a sweep's identity: keep these as the fits were run.)
DEG66="--set segmentation.backend=degraded --set segmentation.target_iou=0.66 --set segmentation.degraded.scaling=boundary"
DEG731="--set segmentation.backend=degraded --set segmentation.target_iou=0.731 --set segmentation.degraded.scaling=boundary"
PIG_PROFILE="--set segmentation.degraded.profile=paper_pigs --set segmentation.target_iou=0.66"
PHANTOM_PROFILE="--set segmentation.degraded.profile=paper_phantom --set segmentation.target_iou=0.731"
# The paper's bifurcation rule (every close pair of different tracks), pinned: the harness's
# default became branch_start after this study (section "Branch starts"); the pairs step sweeps it.
RULE="--set pipeline.bifurcation_pairs=any"

suite() {  # suite FILE OUT: run unless done
  [ -f "$2/result.json" ] || "$b" suite "$1" --out "$2" --quiet || [ -f "$2/result.json" ]
}

fit() {
  # Round 1: 160 mixes (every rate free, late splits up to 12 mm) on pigs 1001-1024.
  "$b" sweep scenarios/pig_paper.yaml $RULE --param seed=1001..1024 $DEG66 \
    --param 'segmentation.degraded.boundary_noise_px=uniform(0.5,4)' \
    --param 'segmentation.degraded.boundary_noise_scale_px=uniform(3,15)' \
    --param 'segmentation.degraded.bias_px=uniform(-2,0.5)' \
    --param 'segmentation.degraded.temporal_correlation=uniform(0.5,0.95)' \
    --param 'segmentation.degraded.merge_probability=uniform(0,0.3)' \
    --param 'segmentation.degraded.spurious_rate=loguniform(0.001,0.3)' \
    --param 'segmentation.degraded.spurious_lifetime_frames=randint(3,20)' \
    --param 'segmentation.degraded.miss_vessel_probability=uniform(0,0.1)' \
    --param 'segmentation.degraded.miss_frame_probability=uniform(0,0.05)' \
    --param 'segmentation.degraded.split_lag_mm=uniform(0,12)' \
    --param 'segmentation.degraded.split_lag_sd_mm=uniform(0,8)' \
    --random 160 --random-seed 22 $PAPER_MATCH $C --no-figures --quiet --out "$O/fit1-pig"
  # Round 2: rates that may be zero, shorter late splits, and the expert-label model, on 1001-1020.
  "$b" sweep scenarios/pig_paper.yaml $RULE --param seed=1001..1020 $DEG66 \
    --param 'segmentation.degraded.boundary_noise_px=uniform(0.5,4)' \
    --param 'segmentation.degraded.boundary_noise_scale_px=uniform(6,16)' \
    --param 'segmentation.degraded.bias_px=uniform(-2,0.5)' \
    --param 'segmentation.degraded.temporal_correlation=uniform(0.5,0.95)' \
    --param 'segmentation.degraded.merge_probability=choice(0,0.02,0.05,0.1)' \
    --param 'segmentation.degraded.spurious_rate=loguniform(0.0005,0.03)' \
    --param 'segmentation.degraded.spurious_lifetime_frames=randint(3,15)' \
    --param 'segmentation.degraded.miss_vessel_probability=choice(0,0.01,0.03)' \
    --param 'segmentation.degraded.miss_frame_probability=choice(0,0.005,0.01,0.02)' \
    --param 'segmentation.degraded.split_lag_mm=choice(0,1,2,3,4,6)' \
    --param 'segmentation.degraded.split_lag_sd_mm=uniform(0,4)' \
    --param 'scoring.label_along_sweep_sd_mm=uniform(0,8)' \
    --param 'scoring.label_in_plane_sd_mm=uniform(0,3)' \
    --random 160 --random-seed 23 $PAPER_MATCH $C --no-figures --quiet --out "$O/fit2-pig"
  # The six best of round 2 on fresh calibration pigs 1021-1050 (the best there is paper_pigs).
  if [ ! -f "$O/fit2-top/result.json" ]; then
    tools/scripts/study_top.py "$O/fit2-pig/aggregate.csv" 6 scenarios/pig_paper.yaml 1021..1050 > "$O/fit2_top.yaml"
    "$b" suite "$O/fit2_top.yaml" --out "$O/fit2-top" --quiet || true
  fi
  # The phantom row: 48 mixes on phantoms 1001-1016 (one subject: weak constraints).
  "$b" sweep scenarios/phantom.yaml $RULE --param seed=1001..1016 $DEG731 \
    --set segmentation.degraded.merge_probability=0 --set segmentation.degraded.miss_frame_probability=0 \
    --param 'segmentation.degraded.boundary_noise_px=uniform(0.5,4)' \
    --param 'segmentation.degraded.boundary_noise_scale_px=uniform(6,16)' \
    --param 'segmentation.degraded.bias_px=uniform(-2,0.5)' \
    --param 'segmentation.degraded.temporal_correlation=uniform(0.5,0.95)' \
    --param 'segmentation.degraded.spurious_rate=loguniform(0.0005,0.03)' \
    --param 'segmentation.degraded.spurious_lifetime_frames=randint(3,15)' \
    --param 'segmentation.degraded.miss_vessel_probability=choice(0,0.01,0.03)' \
    --param 'segmentation.degraded.split_lag_mm=choice(0,1,2,4)' \
    --param 'scoring.label_along_sweep_sd_mm=uniform(0,8)' \
    --param 'scoring.label_in_plane_sd_mm=uniform(0,3)' \
    --random 48 --random-seed 24 --match success_rate=1/0.35 --match false_positives_per_scan=0/0.5 \
    --match target_error_mean_mm=5.92/4.91 --match mean_iou=0.731/0.02 $C --no-figures --quiet --out "$O/fit3-phantom"
  # The expert-label model on paper_pigs: along-sweep x in-plane sd on all 50 calibration pigs.
  "$b" sweep scenarios/pig_paper.yaml $RULE --param seed=1001..1050 --set segmentation.backend=degraded \
    --set segmentation.degraded.profile=paper_pigs --set segmentation.target_iou=0.66 \
    --param scoring.label_along_sweep_sd_mm=0:12:1 --param scoring.label_in_plane_sd_mm=0,1,2 \
    --match target_error_mean_mm=7.66/1.86 --match target_error_sd_mm=4.91/1.42 $C --no-figures --quiet \
    --out "$O/fit4-labels"
}

labels() {
  # The expert-label model refitted on 250 calibration pigs (1001-1250): fit4's 50 anatomies give
  # about 40 found targets, too few for the sd (its best value, 7.4 mm, gave 7.70 mm there and
  # 5.22 mm on the evaluation pigs 2001-2050: the mean of |label offset| over 40 draws varies by
  # about +-1.5 mm). Along-sweep sd only (fit4: in-plane sd 0 fits best).
  "$b" sweep scenarios/pig_paper.yaml $RULE --param seed=1001..1250 --set segmentation.backend=degraded \
    --set segmentation.degraded.profile=paper_pigs --set segmentation.target_iou=0.66 \
    --param scoring.label_along_sweep_sd_mm=4:14:1 \
    --match target_error_mean_mm=7.66/1.86 --match target_error_sd_mm=4.91/1.42 $C --no-figures --quiet \
    --out "$O/fit5-labels"
}

table1() {
  suite scenarios/suites/table1_sim.yaml "$O/table1"
  tools/scripts/table1.py "$O/table1" > "$O/table1.md"
}

eval_() {
  # The Done line of issue 22: paper-like pigs 2001-2050, paper_pigs at 0.66, the expert labels.
  suite scenarios/suites/paper_pigs_eval.yaml "$O/paper_pigs_eval"
}

populations() {
  # Every backend on 50 anatomies of each preset (exact truth: what the simulator measures).
  local B="--param segmentation.backend=oracle,classical,learned,degraded"
  "$b" sweep scenarios/pig_paper.yaml $RULE --param seed=2001..2050 $B $PIG_PROFILE $C --no-figures --quiet --out "$O/pop-pig_paper"
  "$b" sweep scenarios/pig.yaml $RULE --param seed=2001..2050 $B $PIG_PROFILE $C --no-figures --quiet --out "$O/pop-pig"
  "$b" sweep scenarios/phantom.yaml $RULE --param seed=2001..2050 $B $PHANTOM_PROFILE $C --no-figures --quiet --out "$O/pop-phantom"
  "$b" sweep scenarios/default.yaml $RULE --param seed=2001..2050 $B $PIG_PROFILE $C --no-figures --quiet --out "$O/pop-human"
}

bdt() {
  # delta_bd x delta_t with the degraded paper profiles, leave-one-out over the anatomies.
  local G="--param pipeline.delta_bd_mm=5:40:5 --param pipeline.delta_t_s=0.01,0.04,0.07,0.1,0.15"
  "$b" sweep scenarios/pig_paper.yaml $RULE --param seed=2001..2050 $G --set segmentation.backend=degraded $PIG_PROFILE \
    --cv leave-one-out $C --quiet --out "$O/bdt-pig_paper"
  "$b" sweep scenarios/pig.yaml $RULE --param seed=2001..2050 $G --set segmentation.backend=degraded $PIG_PROFILE \
    --cv leave-one-out $C --quiet --out "$O/bdt-pig"
  "$b" sweep scenarios/phantom.yaml $RULE --param seed=2001..2050 $G --set segmentation.backend=degraded $PHANTOM_PROFILE \
    --cv leave-one-out $C --quiet --out "$O/bdt-phantom"
  "$b" sweep scenarios/default.yaml $RULE --param seed=2001..2050 $G --set segmentation.backend=degraded $PIG_PROFILE \
    --cv leave-one-out $C --quiet --out "$O/bdt-human"
}

iou() {
  # The profile's boundary strength set to other IoUs (its event rates unchanged).
  "$b" sweep scenarios/pig_paper.yaml $RULE --param seed=2001..2050 --param segmentation.target_iou=0.5,0.6,0.7,0.8,0.9 \
    --set segmentation.backend=degraded --set segmentation.degraded.profile=paper_pigs $C --quiet --out "$O/iou-pig_paper"
  "$b" sweep scenarios/phantom.yaml $RULE --param seed=2001..2050 --param segmentation.target_iou=0.5,0.6,0.7,0.8,0.9 \
    --set segmentation.backend=degraded --set segmentation.degraded.profile=paper_phantom $C --quiet --out "$O/iou-phantom"
}

pairs() {
  # pipeline.bifurcation_pairs: any (the paper's rule) vs branch_start, on held-out anatomies.
  local P="--param pipeline.bifurcation_pairs=any,branch_start --param segmentation.backend=oracle,learned,degraded"
  "$b" sweep scenarios/pig_paper.yaml --param seed=2001..2050 $P $PIG_PROFILE $C --no-figures --quiet --out "$O/bp-pig_paper"
  "$b" sweep scenarios/pig.yaml --param seed=2001..2050 $P $PIG_PROFILE $C --no-figures --quiet --out "$O/bp-pig"
  "$b" sweep scenarios/phantom.yaml --param seed=2001..2050 $P $PHANTOM_PROFILE $C --no-figures --quiet --out "$O/bp-phantom"
  "$b" sweep scenarios/default.yaml --param seed=2001..2050 $P $PIG_PROFILE $C --no-figures --quiet --out "$O/bp-human"
}

vanishing() {
  # pipeline.erosion_vanishing: drop vs keep_last (issue 43), paired on held-out anatomies (the
  # keep_last recommendation came from the typing study's seeds 13-62), every preset x backend,
  # untyped (the current default rule, branch_start) and Doppler-typed (15 deg tilt). The
  # diagnosis columns of results.csv give the cause tables. VANISHING_SEEDS (default 2001..2020);
  # VANISHING_TYPING=none or doppler runs one half (both halves may run at once).
  local S="--param seed=${VANISHING_SEEDS:-2001..2020}"
  local V="--param pipeline.erosion_vanishing=drop,keep_last --param segmentation.backend=oracle,classical,learned,degraded"
  local D="--set scan.tilt_deg=15 --set ultrasound.doppler.enabled=true --set pipeline.vessel_typing=doppler"
  for t in ${VANISHING_TYPING:-none doppler}; do
    local T=""; [ "$t" = doppler ] && T="$D"
    "$b" sweep scenarios/pig_paper.yaml $T $S $V $PIG_PROFILE $C --no-figures --quiet --out "$O/ev-$t-pig_paper"
    "$b" sweep scenarios/default.yaml $T $S $V $PIG_PROFILE $C --no-figures --quiet --out "$O/ev-$t-human"
    "$b" sweep scenarios/pig.yaml $T $S $V $PIG_PROFILE $C --no-figures --quiet --out "$O/ev-$t-pig"
    "$b" sweep scenarios/phantom.yaml $T $S $V $PHANTOM_PROFILE $C --no-figures --quiet --out "$O/ev-$t-phantom"
  done
}

lag() {
  # Late splits as the other explanation of the paper's error: the profile with splits late by
  # 0-8 mm, exact truth, calibration pigs 1001-1050.
  "$b" sweep scenarios/pig_paper.yaml $RULE --param seed=1001..1050 --set segmentation.backend=degraded $PIG_PROFILE \
    --param segmentation.degraded.split_lag_mm=0,2,4,6,8 --set segmentation.degraded.split_lag_sd_mm=2 \
    $C --quiet --out "$O/lag-pig_paper"
}

needle() {
  # The needle (issue 41, docs/needle.md): the 50 paper-like pigs of the evaluation settings
  # (paper_pigs_eval.yaml's keys, 2001-2050), every preset with every backend, and the guide's
  # angle and target depth, on held-out anatomies 2001-2030.
  local EVAL="--set segmentation.backend=degraded $PIG_PROFILE --set scoring.label_along_sweep_sd_mm=8 \
    --set scoring.label_in_plane_sd_mm=0 $RULE"
  "$b" sweep scenarios/pig_paper.yaml --param seed=2001..2050 $EVAL $C --no-figures --quiet --out "$O/needle-eval"
  local B="--param segmentation.backend=oracle,classical,learned,degraded"
  "$b" sweep scenarios/pig_paper.yaml --param seed=2001..2030 $B $PIG_PROFILE $C --no-figures --quiet --out "$O/needle-pig_paper"
  "$b" sweep scenarios/pig.yaml --param seed=2001..2030 $B $PIG_PROFILE $C --no-figures --quiet --out "$O/needle-pig"
  "$b" sweep scenarios/phantom.yaml --param seed=2001..2030 $B $PHANTOM_PROFILE $C --no-figures --quiet --out "$O/needle-phantom"
  "$b" sweep scenarios/default.yaml --param seed=2001..2030 $B $PIG_PROFILE $C --no-figures --quiet --out "$O/needle-human"
  "$b" sweep scenarios/pig_paper.yaml --param seed=2001..2030 --param needle.guide_angle_deg=30,45,60 \
    --param needle.target=centre,anterior_wall $C --no-figures --quiet --out "$O/needle-guide"
  "$b" sweep scenarios/default.yaml --param seed=2001..2030 --param needle.guide_angle_deg=30,45,60 \
    --param needle.target=centre,anterior_wall $C --no-figures --quiet --out "$O/needle-guide-human"
  # The site rule (needle.site_vessel, needle.choose): chosen on 2001-2030, confirmed on 4001-4030.
  local R="--param needle.site_vessel=nearest,lateral --param needle.choose=most_pairs,lateral $B"
  for seeds in 2001..2030 4001..4030; do
    local tag=${seeds%%.*}
    "$b" sweep scenarios/default.yaml --param seed=$seeds $R $PIG_PROFILE $C --no-figures --quiet --out "$O/needle-rule$tag-human"
    "$b" sweep scenarios/pig_paper.yaml --param seed=$seeds $R $PIG_PROFILE $C --no-figures --quiet --out "$O/needle-rule$tag-pig_paper"
    "$b" sweep scenarios/pig.yaml --param seed=$seeds $R $PIG_PROFILE $C --no-figures --quiet --out "$O/needle-rule$tag-pig"
    "$b" sweep scenarios/phantom.yaml --param seed=$seeds $R $PHANTOM_PROFILE $C --no-figures --quiet --out "$O/needle-rule$tag-phantom"
  done
}

needle_faults() {
  # What reaches the needle on the robot (issue 41): the paper-like pigs scanned by the MuJoCo
  # UR3e (scan.poses robot), exact masks so that only the fault varies, held-out anatomies
  # 2001-2030: the calibration's rotation about the image normal z_I (in plane: moves the target
  # laterally by depth x angle) and about the lateral axis x_I (tilts the plane along the leg),
  # 0-5 deg; the pose delay 0-100 ms; the leg's shift between the sweep and the insertion,
  # laterally (x_L, + lateral) -8 to 8 mm and along the leg (y_L, + caudal) -20 to 20 mm.
  local F="scenarios/pig_paper.yaml --set scan.poses=robot --param seed=2001..2030 $C --no-figures --quiet"
  for a in 0 1 2 3 4 5; do
    "$b" sweep $F --set "scan.faults.calibration_rotation_deg=[0,0,$a]" --out "$O/nf-rotz-$a"
    [ "$a" = 0 ] || "$b" sweep $F --set "scan.faults.calibration_rotation_deg=[$a,0,0]" --out "$O/nf-rotx-$a"
  done
  "$b" sweep $F --param scan.faults.pose_delay_ms=0,25,50,75,100 --out "$O/nf-delay"
  for d in -8 -4 1 2 3 4 6 8; do "$b" sweep $F --set "needle.leg_shift_mm=[$d,0,0]" --out "$O/nf-shiftx-$d"; done
  for d in -20 -10 5 10 20; do "$b" sweep $F --set "needle.leg_shift_mm=[0,$d,0]" --out "$O/nf-shifty-$d"; done
  # What the 3 deg in-plane rotation's misses depend on: the tenting assumption and a deeper aim.
  "$b" sweep $F --set "scan.faults.calibration_rotation_deg=[0,0,3]" --param needle.overshoot_mm=0,1,2 \
    --param needle.artery_tenting_mm=0,1 --out "$O/nf-rotz-3-depth"
}

needle_tables() {
  # The needle's tables (steps needle and needle_faults) into $O/needle*.md.
  tools/scripts/results_tables.py --needle --one "$O"/needle-eval "$O"/needle-pig_paper "$O"/needle-pig \
    "$O"/needle-phantom "$O"/needle-human > "$O/needle.md"
  tools/scripts/results_tables.py --needle --one "$O"/needle-guide "$O"/needle-guide-human > "$O/needle_guide.md"
  for tag in 2001 4001; do
    tools/scripts/results_tables.py --paired "needle.site_vessel=nearest,lateral;needle.choose=most_pairs,lateral" \
      --metric=cannulation_success "$O"/needle-rule$tag-{human,pig_paper,pig,phantom} > "$O/needle_rule$tag.md"
  done
  local nf=()
  for d in "$O"/nf-rotz-{0,1,2,3,4,5} "$O"/nf-rotx-{1,2,3,4,5} "$O"/nf-delay "$O"/nf-shiftx-{-8,-4,1,2,3,4,6,8} "$O"/nf-shifty-{-20,-10,5,10,20} "$O"/nf-rotz-3-depth; do
    [ -f "$d/aggregate.csv" ] && nf+=("$d")
  done
  [ ${#nf[@]} -gt 0 ] && tools/scripts/results_tables.py --needle --one "${nf[@]}" > "$O/needle_faults.md"
}

tables() {
  tools/scripts/results_tables.py --bootstrap "$O"/pop-pig_paper "$O"/pop-pig "$O"/pop-phantom "$O"/pop-human > "$O/populations.md"
  tools/scripts/results_tables.py "$O"/bdt-pig_paper "$O"/bdt-pig "$O"/bdt-phantom "$O"/bdt-human > "$O/bdt.md"
  local PAPER_T="pipeline.delta_bd_mm=10,pipeline.delta_t_s=0.01"
  tools/scripts/results_tables.py --brief "$O/bdt-pig_paper@$PAPER_T" "$O/bdt-pig@$PAPER_T" \
    "$O/bdt-phantom@pipeline.delta_bd_mm=40,pipeline.delta_t_s=0.01" "$O/bdt-human@$PAPER_T" > "$O/bdt_brief.md"
  tools/scripts/results_tables.py --bootstrap "$O"/iou-pig_paper "$O"/iou-phantom > "$O/iou.md"
  tools/scripts/results_tables.py --bootstrap "$O"/bp-pig_paper "$O"/bp-pig "$O"/bp-phantom "$O"/bp-human > "$O/pairs.md"
  tools/scripts/results_tables.py --paired pipeline.bifurcation_pairs=any,branch_start \
    "$O"/bp-pig_paper "$O"/bp-pig "$O"/bp-phantom "$O"/bp-human > "$O/pairs_paired.md"
  tools/scripts/table1.py --versus-paper "$O/paper_pigs_eval" > "$O/eval.md"
  tools/scripts/study_top.py --score "$O/fit2-top" > "$O/fit2_top.md"
  tools/scripts/study_ruleout.py "$O"/fit1-pig "$O"/fit2-pig > "$O/ruleout.md"
  tools/scripts/results_tables.py --bootstrap "$O"/lag-pig_paper > "$O/lag.md"
  tools/scripts/results_tables.py "$O"/fit5-labels > "$O/labels.md"
  needle_tables
  for p in pig_paper pig phantom human; do
    [ -f "$O/bdt-$p/sweep_heatmap.png" ] && cp "$O/bdt-$p/sweep_heatmap.png" "docs/figures/results_bdt_$p.png"
  done
  for p in pig_paper phantom; do
    [ -f "$O/iou-$p/sweep_lines.png" ] && cp "$O/iou-$p/sweep_lines.png" "docs/figures/results_iou_$p.png"
  done
  # erosion_vanishing (the finished sweeps): cause tables and the paired comparison.
  for t in none doppler; do
    local ev=()
    for p in pig_paper human pig phantom; do [ -f "$O/ev-$t-$p/results.csv" ] && ev+=("$O/ev-$t-$p"); done
    [ ${#ev[@]} -eq 0 ] && continue
    tools/scripts/results_tables.py --causes "${ev[@]}" > "$O/ev_causes_$t.md"
    tools/scripts/results_tables.py --paired pipeline.erosion_vanishing=drop,keep_last "${ev[@]}" > "$O/ev_paired_$t.md"
  done
  tools/scripts/study_fill.py docs/results.md "$O"
  echo "study: tables in $O/*.md and docs/results.md, figures in docs/figures/"
}

for s in "${steps[@]}"; do
  echo "study: $s ($(date +%H:%M:%S))"
  case "$s" in
    fit) fit ;;
    table1) table1 ;;
    eval) eval_ ;;
    populations) populations ;;
    bdt) bdt ;;
    iou) iou ;;
    pairs) pairs ;;
    lag) lag ;;
    labels) labels ;;
    needle) needle ;;
    needle_faults) needle_faults ;;
    needle_tables) needle_tables ;;
    vanishing) vanishing ;;
    tables) tables ;;
    *) echo "study: unknown step $s (fit labels table1 eval populations bdt iou pairs lag needle needle_faults needle_tables vanishing tables)"; exit 2 ;;
  esac
done
