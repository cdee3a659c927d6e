#pragma once
/// @file
/// The whole BIFURC method after segmentation, as one call over value types:
/// masks -> erosion and detection -> lifting -> tracking -> denoising -> line fits and gap
/// interpolation -> merging -> bifurcations and insertion points. Each stage is timed.

#include <opencv2/core.hpp>
#include <vector>

#include "pipeline/method/bifurcation.h"
#include "pipeline/method/detection.h"
#include "pipeline/method/erosion_tree.h"
#include "pipeline/method/lifting.h"
#include "pipeline/method/merging.h"
#include "pipeline/method/pipeline_config.h"
#include "pipeline/core/recorded_sweep.h"
#include "pipeline/method/tracking.h"
#include "pipeline/method/vessel_typing.h"

namespace bifurc {

/// Wall-clock milliseconds of each stage.
struct StageTimings {
  double detection_ms = 0;  ///< erosion + MEC detection of every frame
  double lifting_ms = 0;
  double tracking_ms = 0;
  double denoising_ms = 0;
  double line_fit_ms = 0;   ///< gap interpolation (lines are fitted in merging)
  double merging_ms = 0;
  double bifurcation_ms = 0;  ///< including insertion points
  double total_ms = 0;
};

/// Everything the pipeline computed, for results and for the intermediates a researcher
/// inspects (detections.csv, tracks.csv, merges.csv, bifurcations.csv).
struct PipelineResult {
  std::vector<FrameDetections> detections;          ///< per frame
  std::vector<std::vector<LiftedPoint>> lifted;     ///< per frame
  int frames_pose_clamped = 0;
  std::vector<Track> raw_tracks;                    ///< straight from tracking
  TrackingStats tracking;
  std::vector<Track> tracks;                        ///< kept, denoised, gaps interpolated
                                                    ///< (with vessel typing: not typed vein)
  std::vector<TrackTyping> typing;                  ///< per denoised track, if vessel_typing != none
  std::vector<Track> vein_tracks;                   ///< tracks typed vein, left out of merging
  TypingScore typing_score;                         ///< typing against the evidence's truth
  MergeResult merging;
  BifurcationResult bifurcations;
  StageTimings timings;
};

/// Runs the pipeline on a sweep whose masks are already loaded (masks[i] for frames[i]).
/// Masks must match the sweep's image size (checked). Equal to RunPipelineOnDetections on
/// DetectAllFrames.
PipelineResult RunPipeline(const RecordedSweep& sweep, const std::vector<cv::Mat>& masks,
                           const PipelineConfig& config);

/// Erosion and detection of every frame: the only stage that reads the masks, and the only
/// one that depends on the erosion and detection keys (erosion_rule, erosion_stop,
/// max_erosion_iterations, delta_s_px, delta_n_px). A caller that varies only later keys can
/// run it once (bifurc sweep).
std::vector<FrameDetections> DetectAllFrames(const RecordedSweep& sweep,
                                             const std::vector<cv::Mat>& masks,
                                             const PipelineConfig& config);

/// The erosion tree of every frame (pipeline/method/erosion_tree.h): the part of DetectAllFrames that
/// does not depend on delta_s_px or delta_n_px (it reads erosion_rule, erosion_stop and
/// max_erosion_iterations). Masks must match the sweep's image size (checked).
std::vector<ErosionTree> BuildErosionTrees(const RecordedSweep& sweep,
                                           const std::vector<cv::Mat>& masks,
                                           const PipelineConfig& config);

/// DetectAllFrames over the frames' erosion trees: equal to DetectAllFrames on the masks they
/// were built from, for any delta_s_px and delta_n_px.
std::vector<FrameDetections> DetectAllFrames(const std::vector<ErosionTree>& trees,
                                             const PipelineConfig& config);

/// Every stage after detection. `detection_ms` is taken as the time already spent detecting.
PipelineResult RunPipelineOnDetections(const RecordedSweep& sweep,
                                       std::vector<FrameDetections> detections,
                                       const PipelineConfig& config, double detection_ms = 0);

/// The same with vessel typing evidence (vessel_typing.h): when `config.vessel_typing` is not
/// none, the denoised tracks are typed after gap interpolation and those typed vein are left out
/// of merging and bifurcations (the pair rule). With none it equals the overload above.
PipelineResult RunPipelineOnDetections(const RecordedSweep& sweep, std::vector<FrameDetections> detections,
                                       const PipelineConfig& config, const TypingEvidence& evidence,
                                       double detection_ms = 0);

}  // namespace bifurc
