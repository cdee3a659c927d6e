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
#include "pipeline/segmentation/segmentation.h"
#include "sim/ultrasound/bmode_simulator.h"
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

}  // namespace bifurc
