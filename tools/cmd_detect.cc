/// @file
/// `bifurc detect SWEEP_DIR --out DIR`: runs the BIFURC pipeline on a recorded sweep.

#include <chrono>
#include <filesystem>
#include <iostream>

#include "pipeline/pipeline.h"
#include "pipeline/recorded_sweep.h"
#include "pipeline/result_io.h"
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
  bool quiet = false;
};

// Defaults, then --preset, then the config file's `pipeline:` section (and its own preset
// key), then --set pipeline.KEY=VALUE.
PipelineConfig ResolveConfig(const DetectOptions& o) {
  YamlSource source{o.config_file.empty() ? "<command line>" : o.config_file, {}, {}};
  YAML::Node root = o.config_file.empty() ? YAML::Node(YAML::NodeType::Map)
                                          : ParseYamlFile(o.config_file);
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw InputError(o.config_file + ": must be a mapping with a 'pipeline' key");
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (key != "pipeline")
      throw InputError(source.LocationOf(key, it->first) + ": " + key +
                       ": unknown key (a --config file holds only a 'pipeline' section)");
  }
  for (const auto& s : o.sets) {
    if (s.rfind("pipeline.", 0) != 0)
      throw InputError("--set " + s + ": detect takes only pipeline.KEY=VALUE overrides");
    ApplyOverride(&root, s, &source);
  }
  return ReadPipelineConfig(root["pipeline"], "pipeline", o.preset, &source);
}

void RunDetect(const DetectOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  // First, so that a failed run never leaves an older result.json that looks like its own.
  PrepareOutputDir(o.out);
  const PipelineConfig config = ResolveConfig(o);
  const RecordedSweep sweep = ReadSweep(o.sweep_dir);
  const std::vector<cv::Mat> masks = LoadSweepMasks(sweep);
  RunInfo info;
  info.sweep_dir = o.sweep_dir;
  info.load_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const PipelineResult result = RunPipeline(sweep, masks, config);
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
  cmd->add_option("sweep_dir", o->sweep_dir, "recorded sweep folder (sweep.yaml, frames.csv)")
      ->required();
  cmd->add_option("--preset", o->preset, "pipeline preset: pigs | phantom | pig4 (paper table)")
      ->check(CLI::IsMember({"pigs", "phantom", "pig4"}));
  cmd->add_option("--config", o->config_file,
                  "YAML file with a 'pipeline:' section (keys: bifurc keys pipeline)");
  cmd->add_option("--set", o->sets, "override one key: pipeline.KEY=VALUE (repeatable)");
  cmd->add_option("--out", o->out, "output folder (created)")->required();
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");
  cmd->callback([o]() { RunDetect(*o); });
}

}  // namespace bifurc::cli
