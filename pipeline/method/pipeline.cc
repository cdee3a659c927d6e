#include "pipeline/method/pipeline.h"

#include <chrono>

#include "pipeline/core/check.h"

namespace bifurc {

namespace {
class Stopwatch {
 public:
  double LapMs() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};
}  // namespace

std::vector<FrameDetections> DetectAllFrames(const RecordedSweep& sweep,
                                             const std::vector<cv::Mat>& masks,
                                             const PipelineConfig& config) {
  BIFURC_CHECK(masks.size() == sweep.frames.size());
  // Erosion and detection per frame (paper: Erosion, Vessel Detection).
  std::vector<FrameDetections> detections;
  detections.reserve(masks.size());
  for (const cv::Mat& m : masks) {
    BIFURC_CHECK(m.cols == sweep.header.image_width_px && m.rows == sweep.header.image_height_px);
    detections.push_back(DetectVessels(m, config));
  }
  return detections;
}

std::vector<ErosionTree> BuildErosionTrees(const RecordedSweep& sweep,
                                           const std::vector<cv::Mat>& masks,
                                           const PipelineConfig& config) {
  BIFURC_CHECK(masks.size() == sweep.frames.size());
  std::vector<ErosionTree> trees;
  trees.reserve(masks.size());
  for (const cv::Mat& m : masks) {
    BIFURC_CHECK(m.cols == sweep.header.image_width_px && m.rows == sweep.header.image_height_px);
    trees.push_back(ErosionTree::Build(m, config));
  }
  return trees;
}

std::vector<FrameDetections> DetectAllFrames(const std::vector<ErosionTree>& trees,
                                             const PipelineConfig& config) {
  std::vector<FrameDetections> detections;
  detections.reserve(trees.size());
  for (const ErosionTree& t : trees) detections.push_back(DetectVessels(t, config));
  return detections;
}

PipelineResult RunPipeline(const RecordedSweep& sweep, const std::vector<cv::Mat>& masks,
                           const PipelineConfig& config) {
  Stopwatch watch;
  std::vector<FrameDetections> detections = DetectAllFrames(sweep, masks, config);
  return RunPipelineOnDetections(sweep, std::move(detections), config, watch.LapMs());
}

PipelineResult RunPipelineOnDetections(const RecordedSweep& sweep,
                                       std::vector<FrameDetections> detections,
                                       const PipelineConfig& config, double detection_ms) {
  return RunPipelineOnDetections(sweep, std::move(detections), config, TypingEvidence{}, detection_ms);
}

PipelineResult RunPipelineOnDetections(const RecordedSweep& sweep, std::vector<FrameDetections> detections,
                                       const PipelineConfig& config, const TypingEvidence& evidence,
                                       double detection_ms) {
  BIFURC_CHECK(detections.size() == sweep.frames.size());
  PipelineResult r;
  Stopwatch watch;
  r.detections = std::move(detections);
  r.timings.detection_ms = detection_ms;
  // Lifting to W through the robot pose and calibration.
  r.lifted = LiftDetections(sweep, r.detections, &r.frames_pose_clamped);
  r.timings.lifting_ms = watch.LapMs();

  // Tracking, then discarding and DBSCAN denoising.
  r.raw_tracks = TrackVessels(r.lifted, config, &r.tracking);
  r.timings.tracking_ms = watch.LapMs();
  r.tracks = DenoiseTracks(r.raw_tracks, config, &r.tracking);
  r.timings.denoising_ms = watch.LapMs();

  // Gap interpolation (lines are fitted on measured points inside merging).
  std::vector<double> frame_times;
  frame_times.reserve(sweep.frames.size());
  for (const auto& f : sweep.frames) frame_times.push_back(f.time_s);
  for (Track& t : r.tracks) InterpolateGaps(&t, frame_times);
  // Vessel typing: typed veins leave before merging, so only arterial (and
  // untyped) tracks can pair.
  if (config.vessel_typing != VesselTypingMode::kNone) {
    std::vector<int> split_from;
    r.tracks = SplitMixedTracks(r.tracks, evidence, config, &split_from);
    r.typing = TypeTracks(r.tracks, evidence, config);
    for (size_t i = 0; i < r.typing.size(); ++i) r.typing[i].split_from = split_from[i];
    r.typing_score = ScoreTyping(r.typing);
    for (size_t i = 0; i < r.tracks.size(); ++i)
      if (r.typing[i].type == VesselType::kVein) r.vein_tracks.push_back(r.tracks[i]);
    r.tracks = NonVenousTracks(r.tracks, r.typing);
  }
  r.timings.line_fit_ms = watch.LapMs();

  r.merging = MergeTracks(r.tracks, config);
  r.timings.merging_ms = watch.LapMs();

  r.bifurcations = FindBifurcations(r.merging.merged, config);
  r.timings.bifurcation_ms = watch.LapMs();

  const StageTimings& t = r.timings;
  r.timings.total_ms = t.detection_ms + t.lifting_ms + t.tracking_ms + t.denoising_ms +
                       t.line_fit_ms + t.merging_ms + t.bifurcation_ms;
  return r;
}

}  // namespace bifurc
