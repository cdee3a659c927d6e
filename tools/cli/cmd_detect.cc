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

#include "pipeline/core/check.h"
#include "pipeline/formats/sequence_input.h"
#include "pipeline/core/image_io.h"
#include "pipeline/segmentation/segmentation.h"

#include "pipeline/method/pipeline.h"
#include "pipeline/core/pose.h"
#include "pipeline/core/recorded_sweep.h"
#include "pipeline/method/result_io.h"
#include "pipeline/scoring/scoring.h"
#include "pipeline/scoring/truth.h"
#include "tools/cli/cli_common.h"
#include "tools/cli/commands.h"
#include "tools/runner/recorded_detect.h"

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

void RunDetect(const DetectOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  // First, so that a failed run never leaves an older result.json that looks like its own.
  PrepareOutputDir(o.out);
  const PipelineConfig config = ResolveDetectConfig(o.preset, o.config_file, o.sets);
  const std::optional<SegmentationConfig> segmentation = DetectSegmentationOf(o.sets);
  // A recorded-sweep folder, or one sequence file (PLUS .mha/.mhd, Slicer .seq.nrrd) of masks
  // or, with a segmentation backend, of B-mode images.
  const bool sequence = formats::IsSequenceFile(o.sweep_dir);
  formats::ImportedSweep imported;
  if (sequence) imported = formats::ReadSequenceSweep(o.sweep_dir, o.sequence);
  const RecordedSweep sweep = sequence ? imported.sweep : ReadSweep(o.sweep_dir);
  if (!imported.warning.empty()) std::cerr << "bifurc detect: warning: " << imported.warning << "\n";
  // Typing evidence the sweep lacks fails before its frames are read.
  if (config.vessel_typing != VesselTypingMode::kNone) CheckRecordedTyping(sweep, config, o.sweep_dir);
  std::vector<cv::Mat> masks;
  if (segmentation) {
    masks = SegmentSweepImages(sweep, sequence ? imported.images : LoadSweepImages(sweep), *segmentation, o.sweep_dir);
  } else {
    masks = sequence ? imported.images : LoadSweepMasks(sweep);
  }
  const SweepTruth truth = o.truth.empty() ? SweepTruth{} : ReadTruth(o.truth);
  RunInfo info;
  info.sweep_dir = o.sweep_dir;
  info.load_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const PipelineResult result = DetectRecordedSweep(sweep, masks, config, o.sweep_dir);
  nlohmann::json score;
  if (!o.truth.empty()) {
    score = ScoreRecordedSweep(sweep, result.bifurcations.bifurcations, truth, o.match_mm, o.matching);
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
  AddInputArgument(cmd, "sweep_dir", &o->sweep_dir,
                   "recorded sweep folder (sweep.yaml, frames.csv), or a sequence file of masks (or B-mode with\n"
                   "--set segmentation.backend=...): PLUS .mha/.mhd, 3D Slicer .seq.nrrd (docs/file-formats.md)");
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
  AddSetOption(cmd, &o->sets,
               "override one key: pipeline.KEY=VALUE (repeatable); segmentation.KEY=VALUE segments the\n"
               "sweep's B-mode images with that backend (classical | learned) instead of reading masks");
  AddOutOption(cmd, &o->out, "output folder (created)");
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
  AddQuietFlag(cmd, &o->quiet);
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
