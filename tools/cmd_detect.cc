/// @file
/// `bifurc detect SWEEP_DIR --out DIR`: runs the BIFURC pipeline on a recorded sweep.

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <nlohmann/json.hpp>

#include "pipeline/check.h"
#include "pipeline/formats/sequence_input.h"
#include "pipeline/image_io.h"
#include "pipeline/segmentation.h"

#include "pipeline/pipeline.h"
#include "pipeline/pose.h"
#include "pipeline/recorded_sweep.h"
#include "pipeline/result_io.h"
#include "pipeline/scoring.h"
#include "pipeline/truth.h"
#include "tools/cli_common.h"
#include "tools/commands.h"

namespace bifurc::cli {

namespace {
struct DetectOptions {
  std::string sweep_dir;
  std::string preset = "pigs";
  std::string config_file;
  std::vector<std::string> sets;
  std::string out;
  std::string truth;
  double match_mm = 20;
  std::string matching = "hungarian";
  bool quiet = false;
  formats::SequenceInputOptions sequence;
};

// The sweep's image planes as recorded (reported poses, assumed calibration): what it covered.
SweepExtent ExtentOf(const RecordedSweep& sweep) {
  SweepExtent e;
  const Eigen::Isometry3d X_PI = sweep.header.X_PI.ToPose();
  for (const SweepFrame& f : sweep.frames) e.X_WI.push_back(f.X_WP * X_PI);
  e.width_m = (sweep.header.image_width_px - 1) * sweep.header.pixel_spacing_mm[0] * 1e-3;
  e.depth_m = (sweep.header.image_height_px - 1) * sweep.header.pixel_spacing_mm[1] * 1e-3;
  return e;
}

// Defaults, then --preset, then the config file's `pipeline:` section (and its own preset
// key), then --set pipeline.KEY=VALUE.
PipelineConfig ResolveConfig(const DetectOptions& o) {
  YamlSource source{o.config_file.empty() ? "<command line>" : o.config_file, {}, {}};
  YAML::Node root = o.config_file.empty() ? YAML::Node(YAML::NodeType::Map)
                                          : ParseYamlFile(o.config_file);
  if (!o.config_file.empty() && (!root || root.IsNull()))
    throw InputError(o.config_file + ": empty file (expected a 'pipeline:' section)");
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw InputError(o.config_file + ": must be a mapping with a 'pipeline' key");
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (key != "pipeline")
      throw InputError(source.LocationOf(key, it->first) + ": " + key +
                       ": unknown key (a --config file holds only a 'pipeline' section)");
  }
  for (const auto& s : o.sets) {
    if (s.rfind("segmentation.", 0) == 0) continue;  // SegmentationOf
    if (s.rfind("pipeline.", 0) != 0)
      throw InputError("--set " + s + ": detect takes only pipeline.KEY=VALUE and segmentation.KEY=VALUE overrides");
    ApplyOverride(&root, s, &source);
  }
  return ReadPipelineConfig(root["pipeline"], "pipeline", o.preset, &source);
}

// The segmentation section when --set segmentation.KEY=VALUE is given: the sweep's images are
// then B-mode, segmented by that backend, instead of masks.
std::optional<SegmentationConfig> SegmentationOf(const DetectOptions& o) {
  YamlSource source{"<command line>", {}, {}};
  YAML::Node root(YAML::NodeType::Map);
  bool any = false;
  for (const auto& s : o.sets)
    if (s.rfind("segmentation.", 0) == 0) {
      ApplyOverride(&root, s, &source);
      any = true;
    }
  if (!any) return std::nullopt;
  SegmentationConfig config;
  ReadConfig(root["segmentation"], "segmentation", &source, &config);
  return config;
}

// The sweep's B-mode images (a folder's image column, as 8-bit grey).
std::vector<cv::Mat> LoadSweepImages(const RecordedSweep& sweep) {
  std::vector<cv::Mat> images;
  const std::string csv = (std::filesystem::path(sweep.dir) / sweep.header.frames).string();
  for (const SweepFrame& f : sweep.frames) {
    if (f.image.empty())
      throw InputError(csv + ": frame " + std::to_string(f.frame) + ": image: empty (a segmentation backend needs the B-mode images)");
    images.push_back(ReadPng((std::filesystem::path(sweep.dir) / f.image).string()));
  }
  return images;
}

void RunDetect(const DetectOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  // First, so that a failed run never leaves an older result.json that looks like its own.
  PrepareOutputDir(o.out);
  const PipelineConfig config = ResolveConfig(o);
  const std::optional<SegmentationConfig> segmentation = SegmentationOf(o);
  // A recorded-sweep folder, or one sequence file (PLUS .mha/.mhd, Slicer .seq.nrrd) of masks
  // or, with a segmentation backend, of B-mode images.
  const bool sequence = formats::IsSequenceFile(o.sweep_dir);
  formats::ImportedSweep imported;
  if (sequence) imported = formats::ReadSequenceSweep(o.sweep_dir, o.sequence);
  const RecordedSweep sweep = sequence ? imported.sweep : ReadSweep(o.sweep_dir);
  if (!imported.warning.empty()) std::cerr << "bifurc detect: warning: " << imported.warning << "\n";
  std::vector<cv::Mat> masks;
  if (segmentation) {
    SegmentationInput input;
    input.bmode = sequence ? imported.images : LoadSweepImages(sweep);
    for (const cv::Mat& m : input.bmode)
      if (m.type() != CV_8UC1)
        throw InputError(o.sweep_dir + ": segmentation.backend " + std::string(EnumName(segmentation->backend)) +
                         ": needs 8-bit one-channel B-mode images (a 16-bit sequence is a label sequence)");
    input.pixel_x_m = sweep.header.pixel_spacing_mm[0] * 1e-3;
    input.pixel_y_m = sweep.header.pixel_spacing_mm[1] * 1e-3;
    if (sweep.frames.size() > 1)
      input.frame_spacing_m = (sweep.frames.back().X_WP.translation() - sweep.frames.front().X_WP.translation()).norm() /
                              double(sweep.frames.size() - 1);
    masks = Segment(*segmentation, input).masks;
  } else {
    masks = sequence ? imported.images : LoadSweepMasks(sweep);
  }
  const SweepTruth truth = o.truth.empty() ? SweepTruth{} : ReadTruth(o.truth);
  RunInfo info;
  info.sweep_dir = o.sweep_dir;
  info.load_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const PipelineResult result = RunPipeline(sweep, masks, config);
  nlohmann::json score;
  if (!o.truth.empty()) {
    ScoringConfig scoring;
    scoring.match_tolerance_mm = o.match_mm;
    scoring.matching = o.matching == "nearest_first" ? Matching::kNearestFirst : Matching::kHungarian;
    const SweepExtent extent = ExtentOf(sweep);
    score = ScoreJson(ScoreDetections(result.bifurcations.bifurcations, truth, &extent, scoring), truth, scoring);
    info.score_json = score.dump();
  }
  WritePipelineOutputs(o.out, sweep, config, result, info);
  if (o.quiet) return;

  // Summary.
  const auto& bifs = result.bifurcations.bifurcations;
  std::cout << "bifurc detect: " << sweep.frames.size() << " frames, " << result.tracks.size()
            << " tracks, " << result.merging.merged.size() << " merged, " << bifs.size()
            << " bifurcation(s); pipeline " << result.timings.total_ms << " ms\n";
  for (size_t i = 0; i < bifs.size(); ++i) {
    const Eigen::Vector3d p = bifs[i].position_W * 1e3;
    std::cout << "  bifurcation " << i << " at (" << p.x() << ", " << p.y() << ", " << p.z()
              << ") mm, t = " << bifs[i].time_s << " s";
    if (bifs[i].insertion) {
      const Eigen::Vector3d q = bifs[i].insertion->point.p_W * 1e3;
      std::cout << "; insertion point (" << q.x() << ", " << q.y() << ", " << q.z() << ") mm, "
                << bifs[i].insertion->distance_to_bifurcation_mm << " mm cranial";
    } else {
      std::cout << "; no cranial track point for an insertion point";
    }
    std::cout << "\n";
    if (!o.truth.empty()) {
      const auto& d = score["detections"][i];
      if (d["truth"].is_null()) {
        std::cout << "    false positive: matched to no true carina within " << o.match_mm << " mm\n";
      } else {
        std::cout << "    vs " << d["truth"].get<std::string>() << ": "
                  << d["error_to_carina_mm"].get<double>() << " mm from the carina, "
                  << d["error_to_junction_mm"].get<double>() << " mm from the junction\n";
      }
    }
  }
  if (!o.truth.empty()) {
    const auto& m = score["metrics"];
    std::cout << "  false positives: " << m["false_positives"].get<int>() << ", missed:";
    std::string missed, uncovered;
    for (const auto& t : score["truth"]) {
      const std::string name = t["name"].get<std::string>();
      if (!t["covered"].get<bool>()) uncovered += " " + name;
      else if (t["detection"].is_null()) missed += " " + name;
    }
    std::cout << (missed.empty() ? " none" : missed);
    if (!uncovered.empty()) std::cout << "; not covered by the sweep:" << uncovered;
    std::cout << "\n";
    const auto& ins = score["insertion_point"];
    if (!ins.is_null() && ins["available"].get<bool>())
      std::cout << "  insertion point " << (ins["hit"].get<bool>() ? "inside" : "OUTSIDE")
                << " the true insertion range (" << ins["distance_to_range_mm"].get<double>()
                << " mm from it; " << ins["distance_to_centreline_mm"].get<double>()
                << " mm from its centreline, lumen radius " << ins["lumen_radius_mm"].get<double>()
                << " mm)\n";
    else if (!ins.is_null())
      std::cout << "  no true insertion range: the artery ends before its near end\n";
  }
  std::cout << "  report: " << (std::filesystem::path(o.out) / "result.json").string() << "\n";
}
}  // namespace

void AddDetectCommand(CLI::App* app) {
  auto o = std::make_shared<DetectOptions>();
  CLI::App* cmd = app->add_subcommand(
      "detect",
      "Run BIFURC on a recorded sweep (docs/recorded-sweep-format.md): erosion, detection,\n"
      "lifting, tracking, merging, bifurcations and the insertion point. Writes result.json\n"
      "(written last: a folder without it is not a result), config.resolved.yaml,\n"
      "detections.csv, tracks.csv, merges.csv and bifurcations.csv into --out.");
  cmd->add_option("sweep_dir", o->sweep_dir,
                  "recorded sweep folder (sweep.yaml, frames.csv), or a sequence file of masks (or B-mode with\n"
                  "--set segmentation.backend=...): PLUS .mha/.mhd, 3D Slicer .seq.nrrd (docs/file-formats.md)")
      ->required();
  cmd->add_option("--probe-to-world", o->sequence.probe_to_world,
                  "sequence file: transform NAME giving the probe pose, NAMETransform (default ProbeToReference;\n"
                  "e.g. ProbeToTracker)");
  cmd->add_option("--image-to-probe", o->sequence.image_to_probe,
                  "PLUS file: transform NAME of the image-to-probe calibration (default ImageToProbe)");
  cmd->add_option("--calibration", o->sequence.calibration_file,
                  "PLUS file: calibration.yaml (X_PI, pose_time_offset_s) instead of the file's image-to-probe\n"
                  "transform; the pixel spacing is then the file's ElementSpacing (mm)");
  cmd->add_option("--preset", o->preset, "pipeline preset: pigs | phantom | pig4 (paper table)")
      ->check(CLI::IsMember({"pigs", "phantom", "pig4"}));
  cmd->add_option("--config", o->config_file,
                  "YAML file with a 'pipeline:' section (keys: bifurc keys pipeline)");
  cmd->add_option("--set", o->sets,
                  "override one key: pipeline.KEY=VALUE (repeatable); segmentation.KEY=VALUE segments the\n"
                  "sweep's B-mode images with that backend (classical | learned) instead of reading masks");
  cmd->add_option("--out", o->out, "output folder (created)")->required();
  cmd->add_option("--truth", o->truth,
                  "ground_truth.json to score against (bifurcations[].carina_mm, junction_mm; in W, or\n"
                  "in L with an X_WL pose as bifurc export --robot writes): adds 'score' to result.json");
  cmd->add_option("--match-mm", o->match_mm,
                  "a detection within this distance of a true carina matches it")
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            char* end = nullptr;
            const double d = std::strtod(v.c_str(), &end);
            if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(d) || !(d > 0))
              return "must be a positive number of millimetres (got " + v + ")";
            return "";
          },
          "MM > 0"));
  cmd->add_option("--matching", o->matching, "hungarian | nearest_first: one-to-one matching rule")
      ->check(CLI::IsMember({"hungarian", "nearest_first"}));
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");
  // Every pipeline key, with its default (pigs preset) and meaning, for --set and --config;
  // built when --help asks for it, not for every command line (each default is emitted as YAML).
  cmd->footer([]() {
    std::string footer = "\nPipeline keys (--set pipeline.KEY=VALUE; defaults are the pigs preset):\n";
    for (const KeyDoc& k : KeyDocWriter::List(PipelineConfig{}, "pipeline")) {
      footer += "  " + k.key + " = " + k.default_value + "  " + k.doc;
      if (!k.allowed.empty()) footer += " [" + k.allowed + "]";
      footer += "\n";
    }
    footer.pop_back();  // CLI11 adds the newline after a footer function's text
    return footer;
  });
  cmd->callback([o]() { RunDetect(*o); });
}

}  // namespace bifurc::cli
