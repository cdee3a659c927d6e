#pragma once
/// @file
/// The runner's stage outputs, as plain values (runner.h computes them, scan_file.h stores the
/// pose and frame stages on disk, the report writes them). Each carries the key of exactly the
/// configuration that produced it and the seconds it took.

#include <Eigen/Geometry>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "phantoms/femoral_scene.h"
#include "phantoms/ground_truth.h"
#include "phantoms/phantom.h"
#include "pipeline/core/recorded_sweep.h"
#include "pipeline/method/detection.h"
#include "pipeline/method/erosion_tree.h"
#include "pipeline/needle/needle_plan.h"
#include "pipeline/scoring/needle_outcome.h"
#include "pipeline/method/outside_method.h"
#include "pipeline/segmentation/segmentation.h"
#include "sim/ultrasound/bmode_simulator.h"
#include "sim/ultrasound/frame_deformation.h"
#include "sim/ultrasound/phantom_scene.h"
#include "tools/runner/stage_keys.h"

namespace bifurc {

/// Stage 1: the drawn anatomy, its meshed phantom, the acoustic scene over it, the truth in L.
struct AnatomyStage {
  uint64_t key = 0;
  DrawnScene drawn;
  std::unique_ptr<const Phantom> phantom;
  std::unique_ptr<const PhantomAcousticScene> acoustic;  ///< refers to *phantom
  GroundTruth truth_L;
  std::vector<int> artery_ids;  ///< label ids of arterial vessels
  bool loaded = false;          ///< read from the on-disk anatomy cache (anatomy_cache.h)
  double seconds = 0;
};

/// Stage 2: the probe poses of the sweep.
struct PoseStage {
  uint64_t key = 0;
  RecordedSweep sweep;                    ///< header and kept frames (reported X_WP); no files
  std::vector<Eigen::Isometry3d> X_LI;    ///< true image plane in L, per kept frame
  std::vector<Eigen::Isometry3d> X_WI;    ///< true image plane in W, per kept frame
  std::vector<double> contact_force_n;    ///< robot: MuJoCo probe-skin force per kept frame (else empty)
  std::vector<SweepFrame> leg_rows;       ///< robot: true leg pose X_WL per kept frame
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();  ///< leg pose at the first frame
  nlohmann::json scan_stats;              ///< robot: frame counts, tracking, contact (else null)
  double seconds = 0;
};

/// Stage 3: the simulated images and their exact labels.
struct FrameStage {
  uint64_t key = 0;
  std::vector<cv::Mat> bmode;     ///< CV_8UC1 per kept frame, on the segmentation grid
  std::vector<cv::Mat> labels;    ///< CV_16UC1 vessel ids per kept frame
  std::vector<cv::Mat> envelope;  ///< CV_32FC1 native envelopes (only if requested)
  std::vector<cv::Mat> native;    ///< CV_8UC1 native-grid B-mode (only if requested)
  /// CV_32FC1 colour Doppler velocity (m/s along the beam, + toward the probe, NaN: no colour)
  /// per kept frame when ultrasound.doppler.enabled (sim/ultrasound/doppler.h); else empty.
  std::vector<cv::Mat> doppler;
  BModeTimings timings;           ///< summed over the rendering threads
  // What later stages need of the anatomy, so that a scan loaded from a disk cache
  // (RunOptions::disk_cache_dir) needs no phantom.
  GroundTruth truth_L;            ///< the anatomy's ground truth (frame L)
  std::vector<int> artery_ids;    ///< label ids of arterial vessels
  nlohmann::json label_info;      ///< PhantomLabelsJson: what each label id is
  /// The realism's look-alike ellipsoids in L (lymph nodes, their hila, the femoral nerve) the
  /// frames were rendered with; empty without realism. The diagnosis names what a spurious
  /// detection lies on (tools/runner/run_diagnosis.h).
  std::vector<LookalikeEllipsoid> lookalikes;
  double seconds = 0;
};

/// Stage 4: the backend's vessel masks and their quality against the exact masks.
struct SegmentationStage {
  uint64_t key = 0;
  SegmentationOutput output;
  SegmentationQuality quality;
  double seconds = 0;
};

/// Stage 5a: the erosion tree of every frame (pipeline/method/erosion_tree.h): what erosion computes
/// before delta_s_px is known. Keyed by the segmentation and the erosion rule, stop and cap, so
/// rows that differ only in delta_s_px / delta_n_px share it.
struct ErosionStage {
  uint64_t key = 0;
  std::vector<ErosionTree> trees;  ///< per kept frame
  double seconds = 0;
};

/// Stage 5: erosion and detection of every frame (the only pipeline stage that reads masks),
/// a walk over the frames' erosion trees.
struct DetectionStage {
  uint64_t key = 0;
  std::vector<FrameDetections> detections;
  double seconds = 0;
};

/// Stage 7: the needle (docs/needle.md): the plan the robot makes from BIFURC's site in the
/// frame it believes, the needle as executed in the true frame, its crossings with the anatomy
/// (true, W at the insertion), the truth the outcome is judged against, and the site images.
/// The outcome itself (pipeline/scoring/needle_outcome.h) is scored from these with the run's
/// scoring keys.
struct NeedleStage {
  uint64_t key = 0;
  NeedlePlan plan;  ///< believed; not sent: no bifurcation, no insertion point, no artery
  Eigen::Vector3d entry_W = Eigen::Vector3d::Zero();  ///< true skin entry (sent plans)
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitZ();
  double advance_m = 0;        ///< executed advance from the skin entry (depth error applied)
  double depth_error_m = 0;    ///< the drawn depth-control error
  std::vector<NeedleCrossing> crossings;  ///< along the true line, beyond the tip (back walls)
  NeedleTruth truth;           ///< its cranial limit set when scored (scoring.insertion_clip)
  double ligament_arc_m = 0;   ///< cranial of the carina to the inguinal ligament along the parent (inf: none)
  double parent_end_arc_m = 0; ///< cranial of the carina to the parent's cranial end
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();   ///< true leg pose at the insertion
  Eigen::Isometry3d X_WI_site_true = Eigen::Isometry3d::Identity();  ///< where the site image truly was
  cv::Mat site_bmode, site_labels, site_mask;  ///< site image 2 (the insertion pose) and its segmentation
  InsertionReachResult robot;  ///< the UR3e at the insertion pose (robot sweeps; needle_outcome.h)
  /// The flange's pose error at the insertion, X_WF_reached * X_WF_commanded^-1 (identity
  /// without a robot): it carries the guide's believed line to the executed one.
  Eigen::Isometry3d X_reach_error = Eigen::Isometry3d::Identity();
  /// Images at the insertion pose while the needle advances (RunOptions::keep_needle_frames):
  /// B-mode, exact labels (the needle's label kNeedleLabel) and the true tip per frame.
  std::vector<cv::Mat> frames_bmode, frames_labels;
  std::vector<Eigen::Vector3d> frames_tip_W;
  std::vector<double> frames_advance_m;
  double seconds = 0;
};

/// Stage 6: a method from outside (method.backend command or python; outside_method.h): its
/// predictions on the recorded sweep of the run's poses, B-mode frames and segmentation. Not
/// computed for BIFURC, which runs through the detection stage and the pipeline.
struct MethodStage {
  uint64_t key = 0;
  Predictions predictions;
  std::string function;  ///< python: the function's name
  double seconds = 0;
};

/// The output type of each cached stage (StageCache::Get).
template <Stage S>
struct StageOutput;
template <>
struct StageOutput<Stage::kAnatomy> { using type = AnatomyStage; };
template <>
struct StageOutput<Stage::kPoses> { using type = PoseStage; };
template <>
struct StageOutput<Stage::kFrames> { using type = FrameStage; };
template <>
struct StageOutput<Stage::kSegmentation> { using type = SegmentationStage; };
template <>
struct StageOutput<Stage::kErosion> { using type = ErosionStage; };
template <>
struct StageOutput<Stage::kDetection> { using type = DetectionStage; };
template <>
struct StageOutput<Stage::kMethod> { using type = MethodStage; };
template <>
struct StageOutput<Stage::kNeedle> { using type = NeedleStage; };

}  // namespace bifurc
