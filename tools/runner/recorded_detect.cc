#include "pipeline/scoring/score_json.h"
#include "tools/runner/recorded_detect.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "pipeline/core/check.h"
#include "pipeline/core/image_io.h"
#include "pipeline/segmentation/segmentation.h"
#include "pipeline/core/yaml_archive.h"

namespace bifurc {

PipelineConfig ResolveDetectConfig(const std::string& preset, const std::string& config_file,
                                   const std::vector<std::string>& sets) {
  YamlSource source{config_file.empty() ? "<command line>" : config_file, {}, {}};
  YAML::Node root = config_file.empty() ? YAML::Node(YAML::NodeType::Map) : ParseYamlFile(config_file);
  if (!config_file.empty() && (!root || root.IsNull()))
    throw InputError(config_file + ": empty file (expected a 'pipeline:' section)");
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw InputError(config_file + ": must be a mapping with a 'pipeline' key");
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (key != "pipeline")
      throw InputError(source.LocationOf(key, it->first) + ": " + key +
                       ": unknown key (a --config file holds only a 'pipeline' section)");
  }
  for (const auto& s : sets) {
    if (s.rfind("segmentation.", 0) == 0) continue;  // DetectSegmentationOf
    if (s.rfind("pipeline.", 0) != 0)
      throw InputError("--set " + s + ": detect takes only pipeline.KEY=VALUE and segmentation.KEY=VALUE overrides");
    ApplyOverride(&root, s, &source);
  }
  return ReadPipelineConfig(root["pipeline"], "pipeline", preset, &source);
}

void CheckRecordedTyping(const RecordedSweep& sweep, const PipelineConfig& config, const std::string& source) {
  const VesselTypingMode mode = config.vessel_typing;
  const std::string typing = std::string("pipeline.vessel_typing: ") + EnumName(mode);
  if (mode == VesselTypingMode::kOracle)
    throw InputError(typing + " types tracks by the exact labels, which a recorded sweep (" + source +
                     ") does not have; use doppler, compression or both, or none");
  const bool doppler = mode == VesselTypingMode::kDoppler || mode == VesselTypingMode::kBoth;
  const bool compression = mode == VesselTypingMode::kCompression || mode == VesselTypingMode::kBoth;
  bool any_doppler = false, any_force = false;
  for (const SweepFrame& f : sweep.frames) {
    any_doppler = any_doppler || !f.doppler.empty();
    any_force = any_force || std::isfinite(f.force_n);
  }
  if (doppler && !any_doppler)
    throw InputError(typing + " reads colour Doppler frames, which " + source +
                     " has none of (no doppler column in frames.csv); record them (bifurc run --save doppler with "
                     "ultrasound.doppler.enabled: true) or set pipeline.vessel_typing: none");
  if (compression && !any_force)
    throw InputError(typing + " reads the probe force of each frame, which " + source +
                     " has none of (no force_n column in frames.csv); record it or set pipeline.vessel_typing: none");
}

PipelineResult DetectRecordedSweep(const RecordedSweep& sweep, const std::vector<cv::Mat>& masks,
                                   const PipelineConfig& config, const std::string& source) {
  const VesselTypingMode mode = config.vessel_typing;
  if (mode == VesselTypingMode::kNone) return RunPipeline(sweep, masks, config);
  CheckRecordedTyping(sweep, config, source);
  // Vessel typing from the sweep's Doppler and force_n columns.
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<FrameDetections> detections = DetectAllFrames(sweep, masks, config);
  const double detection_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  TypingEvidence evidence;
  evidence.beam_along_sweep = BeamAlongSweep(sweep);
  for (size_t k = 0; k < sweep.frames.size(); ++k) {
    // Each column is read only by the rule that uses it (compression never opens the TIFFs).
    if (mode != VesselTypingMode::kCompression) {
      const std::string& file = sweep.frames[k].doppler;
      cv::Mat velocity;
      if (!file.empty()) velocity = ReadFloatTiff(SweepFramePath(sweep, sweep.frames[k], "doppler", file));
      evidence.flow.push_back(SampleDetectionFlow(velocity, detections[k]));
    }
    if (mode != VesselTypingMode::kDoppler) {
      evidence.area_px.push_back(SampleDetectionArea(masks[k], detections[k]));
      evidence.force_n.push_back(sweep.frames[k].force_n);
    }
  }
  return RunPipelineOnDetections(sweep, std::move(detections), config, evidence, detection_ms);
}

std::optional<SegmentationConfig> DetectSegmentationOf(const std::vector<std::string>& sets) {
  YamlSource source{"<command line>", {}, {}};
  YAML::Node root(YAML::NodeType::Map);
  bool any = false;
  for (const auto& s : sets)
    if (s.rfind("segmentation.", 0) == 0) {
      ApplyOverride(&root, s, &source);
      any = true;
    }
  if (!any) return std::nullopt;
  SegmentationConfig config;
  ReadConfig(root["segmentation"], "segmentation", &source, &config);
  return config;
}

std::vector<cv::Mat> LoadSweepImages(const RecordedSweep& sweep) {
  std::vector<cv::Mat> images;
  const std::string csv = (std::filesystem::path(sweep.dir) / sweep.header.frames).string();
  for (const SweepFrame& f : sweep.frames) {
    if (f.image.empty())
      throw InputError(csv + ": frame " + std::to_string(f.frame) + ": image: empty (a segmentation backend needs the B-mode images)");
    images.push_back(ReadPng(SweepFramePath(sweep, f, "image", f.image)));
  }
  return images;
}

std::vector<cv::Mat> SegmentSweepImages(const RecordedSweep& sweep, std::vector<cv::Mat> bmode,
                                        const SegmentationConfig& config, const std::string& source) {
  SegmentationInput input;
  input.bmode = std::move(bmode);
  for (const cv::Mat& m : input.bmode)
    if (m.type() != CV_8UC1)
      throw InputError(source + ": segmentation.backend " + std::string(EnumName(config.backend)) +
                       ": needs 8-bit one-channel B-mode images (a 16-bit sequence is a label sequence)");
  input.pixel_x_m = sweep.header.pixel_spacing_mm[0] * 1e-3;
  input.pixel_y_m = sweep.header.pixel_spacing_mm[1] * 1e-3;
  if (sweep.frames.size() > 1)
    input.frame_spacing_m = (sweep.frames.back().X_WP.translation() - sweep.frames.front().X_WP.translation()).norm() /
                            double(sweep.frames.size() - 1);
  return Segment(config, input).masks;
}

SweepExtent RecordedExtent(const RecordedSweep& sweep) {
  SweepExtent e;
  const Eigen::Isometry3d X_PI = sweep.header.X_PI.ToPose();
  for (const SweepFrame& f : sweep.frames) e.X_WI.push_back(f.X_WP * X_PI);
  e.width_m = (sweep.header.image_width_px - 1) * sweep.header.pixel_spacing_mm[0] * 1e-3;
  e.depth_m = (sweep.header.image_height_px - 1) * sweep.header.pixel_spacing_mm[1] * 1e-3;
  return e;
}

nlohmann::json ScoreRecordedSweep(const RecordedSweep& sweep, const std::vector<Bifurcation>& bifurcations,
                                  const SweepTruth& truth, double match_mm, const std::string& matching) {
  ScoringConfig scoring;
  scoring.match_tolerance_mm = match_mm;
  scoring.matching = matching == "nearest_first" ? Matching::kNearestFirst : Matching::kHungarian;
  const SweepExtent extent = RecordedExtent(sweep);
  return ScoreJson(ScoreDetections(bifurcations, truth, &extent, scoring), truth, scoring);
}

}  // namespace bifurc
