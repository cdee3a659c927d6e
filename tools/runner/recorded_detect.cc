#include "pipeline/scoring/score_json.h"
#include "tools/runner/recorded_detect.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "pipeline/core/check.h"
#include "pipeline/core/image_io.h"
#include "pipeline/segmentation/segmentation.h"
#include "pipeline/core/yaml_archive.h"
#include "pipeline/core/file_io.h"
#include "pipeline/method/outside_method.h"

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
    if (s.rfind("segmentation.", 0) == 0 || s.rfind("method.", 0) == 0) continue;  // DetectSegmentationOf, DetectMethodOf
    if (s.rfind("pipeline.", 0) != 0)
      throw InputError("--set " + s + ": detect takes only pipeline.KEY=VALUE, segmentation.KEY=VALUE and "
                       "method.KEY=VALUE overrides");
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

std::optional<MethodConfig> DetectMethodOf(const std::vector<std::string>& sets) {
  YamlSource source{"<command line>", {}, {}};
  YAML::Node root(YAML::NodeType::Map);
  bool any = false;
  for (const auto& s : sets)
    if (s.rfind("method.", 0) == 0) {
      ApplyOverride(&root, s, &source);
      any = true;
    }
  if (!any) return std::nullopt;
  MethodConfig config;
  ReadConfig(root["method"], "method", &source, &config);
  if (config.backend == MethodBackendKind::kBifurc) return std::nullopt;
  const MethodBackend& m = MethodBackendOf(config.backend);
  if (m.check) m.check(config);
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
                                        const SegmentationConfig& config, const std::string& source,
                                        const ExternalSegmenter* external) {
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
  // What the backends from outside also get (pipeline/segmentation/segmentation_command.h).
  const std::string stem = std::filesystem::path(source).filename().string();
  input.name = stem.empty() || stem == "(arrays)" ? "sweep" : stem.substr(0, stem.find('.'));
  for (const SweepFrame& f : sweep.frames) input.frame_numbers.push_back(f.frame);
  input.sweep = &sweep;
  input.external = external;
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

SweepExtent ScoringExtentOf(const RecordedSweep& sweep) {
  SweepExtent e = RecordedExtent(sweep);
  const std::string true_poses = (std::filesystem::path(sweep.dir) / "true_poses.csv").string();
  if (CheckRegularFile(true_poses)) return e;
  const std::vector<SweepFrame> rows = ParseFramesCsv(ReadTextFile(true_poses), true_poses);
  if (rows.size() != sweep.frames.size())
    throw InputError(true_poses + ": " + std::to_string(rows.size()) + " rows for the sweep's " +
                     std::to_string(sweep.frames.size()) + " frames (true image-plane poses, one per frame)");
  e.X_WI.clear();
  for (const SweepFrame& f : rows) e.X_WI.push_back(f.X_WP);  // its pose columns are X_WI
  return e;
}

nlohmann::json ScorePredictions(const nlohmann::json& document, const SweepTruth& truth, const ScoreRequest& q) {
  using json = nlohmann::json;
  ScoringConfig scoring;
  scoring.match_tolerance_mm = q.match_mm;
  scoring.matching = q.matching == "nearest_first" ? Matching::kNearestFirst : Matching::kHungarian;
  json out{{"command", "score"}, {"predictions", q.predictions_name}, {"truth", q.truth_name}};
  Predictions p;
  Score score;
  if (q.sweep_dir.empty()) {
    p = PredictionsFromJson(document, q.predictions_name, nullptr);
    score = ScoreDetections(p.bifurcations, truth, nullptr, scoring);
    out["sweep"] = nullptr;
    out["coverage"] = "none: every true bifurcation counts as covered, the insertion range is not clipped to a sweep";
  } else {
    const RecordedSweep sweep = ReadSweep(q.sweep_dir);
    p = PredictionsFromJson(document, q.predictions_name, &sweep);
    const SweepExtent extent = ScoringExtentOf(sweep);
    score = ScoreDetections(p.bifurcations, truth, &extent, scoring);
    out["sweep"] = q.sweep_dir;
    out["coverage"] = CheckRegularFile((std::filesystem::path(sweep.dir) / "true_poses.csv").string())
                          ? "the sweep's recorded image planes (frames.csv and sweep.yaml)"
                          : "the sweep's true image planes (true_poses.csv)";
  }
  out["method"] = p.method;
  out["metrics"] = ScoreMetricsJson(score);
  const json s = ScoreJson(score, truth, scoring);
  json dets = json::array();
  for (size_t i = 0; i < p.bifurcations.size(); ++i) {
    json d = s["detections"][i];
    const Bifurcation& b = p.bifurcations[i];
    d["position_mm"] = {b.position_W.x() * 1e3, b.position_W.y() * 1e3, b.position_W.z() * 1e3};
    d["time_s"] = std::isfinite(b.time_s) ? json(b.time_s) : json(nullptr);
    if (b.confidence) d["confidence"] = *b.confidence;
    const Eigen::Vector3d q_W = b.insertion ? b.insertion->point.p_W : Eigen::Vector3d::Zero();
    d["insertion_point_mm"] = b.insertion ? json{q_W.x() * 1e3, q_W.y() * 1e3, q_W.z() * 1e3} : json(nullptr);
    dets.push_back(d);
  }
  out["detections"] = dets;
  out["score"] = s;
  return out;
}

}  // namespace bifurc
