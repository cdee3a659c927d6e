/// @file
/// `bifurc detect SWEEP_DIR --out DIR`: runs the BIFURC pipeline on a recorded sweep.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "pipeline/check.h"

#include "pipeline/pipeline.h"
#include "pipeline/pose.h"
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
  std::string truth;
  double match_mm = 20;
  bool quiet = false;
};

// A ground-truth bifurcation (carina and centreline junction), in the sweep's frame W.
struct TruthBifurcation {
  std::string name;
  Eigen::Vector3d carina_m, junction_m;
};

// The ground truth a run is scored against: bifurcations and, when the phantom provides it, the
// insertion range as centreline samples of the parent artery with their lumen radius.
struct Truth {
  std::vector<TruthBifurcation> bifurcations;
  std::vector<std::pair<Eigen::Vector3d, double>> insertion_samples;  // point (m, W), radius (m)
  std::array<double, 2> insertion_range_mm{0, 0};
};

Truth ReadTruth(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(path + ": invalid JSON: " + e.what());
  }
  if (!j.contains("bifurcations") || !j["bifurcations"].is_array())
    throw InputError(path + ": bifurcations: missing (expected a list of {carina_mm, junction_mm})");
  // Truth written in the phantom frame L carries X_WL (bifurc export --robot); without it the
  // truth is taken to be in W already (straight exports, where W = L, and bifurc tubes).
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
  if (j.contains("X_WL")) {
    try {
      const auto& t = j["X_WL"]["translation_mm"];
      const auto& r = j["X_WL"]["rotation_wxyz"];
      X_WL = MakePose(Eigen::Vector3d(t.at(0).get<double>(), t.at(1).get<double>(), t.at(2).get<double>()) * 1e-3,
                      Eigen::Quaterniond(r.at(0).get<double>(), r.at(1).get<double>(),
                                         r.at(2).get<double>(), r.at(3).get<double>()));
    } catch (const std::exception&) {
      throw InputError(path + ": X_WL: must be {translation_mm: [x, y, z], rotation_wxyz: [w, x, y, z]}");
    }
  }
  Truth truth;
  std::vector<TruthBifurcation>& out = truth.bifurcations;
  for (size_t i = 0; i < j["bifurcations"].size(); ++i) {
    const auto& b = j["bifurcations"][i];
    auto point = [&](const char* key) {
      const std::string where = path + ": bifurcations[" + std::to_string(i) + "]." + key;
      if (!b.contains(key) || !b[key].is_array() || b[key].size() != 3)
        throw InputError(where + ": must be a list of 3 numbers (mm)");
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) {
        if (!b[key][k].is_number()) throw InputError(where + ": must be a list of 3 numbers (mm)");
        p[k] = b[key][k].get<double>() * 1e-3;
      }
      return p;
    };
    out.push_back({b.value("name", "bifurcation " + std::to_string(i)), X_WL * point("carina_mm"),
                   X_WL * point("junction_mm")});
  }
  if (j.contains("insertion")) {
    try {
      const auto& ins = j["insertion"];
      truth.insertion_range_mm = {ins.at("range_mm").at(0).get<double>(), ins.at("range_mm").at(1).get<double>()};
      for (const auto& smp : ins.at("samples")) {
        const auto& p = smp.at("point_mm");
        truth.insertion_samples.emplace_back(
            X_WL * (Eigen::Vector3d(p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()) * 1e-3),
            smp.at("radius_mm").get<double>() * 1e-3);
      }
    } catch (const std::exception&) {
      throw InputError(path + ": insertion: must be {range_mm: [near, far], samples: [{point_mm, radius_mm}]}");
    }
  }
  return truth;
}

// Whether an insertion point lies in the true insertion range: within the lumen radius of the
// nearest segment of the parent's centreline samples between the range's ends.
nlohmann::json ScoreInsertion(const Eigen::Vector3d& p_W, const Truth& truth) {
  nlohmann::json s;
  const auto& smp = truth.insertion_samples;
  if (smp.size() < 2) return nullptr;
  double best = std::numeric_limits<double>::infinity(), radius = 0;
  for (size_t k = 0; k + 1 < smp.size(); ++k) {
    const Eigen::Vector3d a = smp[k].first, ab = smp[k + 1].first - a;
    const double t = std::clamp((p_W - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double d = (p_W - (a + t * ab)).norm();
    if (d < best) best = d, radius = (1 - t) * smp[k].second + t * smp[k + 1].second;
  }
  s["range_mm"] = truth.insertion_range_mm;
  s["distance_to_range_centreline_mm"] = best * 1e3;
  s["lumen_radius_mm"] = radius * 1e3;
  s["in_range"] = best <= radius;
  return s;
}

// Compares detections with the truth: each detection's nearest truth carina; a detection
// farther than match_mm from every carina is a false positive; a truth no detection matched is
// missed.
nlohmann::json Score(const std::vector<Bifurcation>& found, const Truth& all_truth, double match_mm) {
  const std::vector<TruthBifurcation>& truth = all_truth.bifurcations;
  nlohmann::json s;
  s["match_mm"] = match_mm;
  nlohmann::json dets = nlohmann::json::array();
  std::vector<bool> matched(truth.size(), false);
  int false_positives = 0;
  for (size_t i = 0; i < found.size(); ++i) {
    nlohmann::json d;
    d["index"] = i;
    int best = -1;
    double best_mm = 0;
    for (size_t t = 0; t < truth.size(); ++t) {
      const double e = (found[i].position_W - truth[t].carina_m).norm() * 1e3;
      if (best < 0 || e < best_mm) best = static_cast<int>(t), best_mm = e;
    }
    if (best >= 0 && best_mm <= match_mm) {
      matched[best] = true;
      d["truth"] = truth[best].name;
      d["error_to_carina_mm"] = best_mm;
      d["error_to_junction_mm"] = (found[i].position_W - truth[best].junction_m).norm() * 1e3;
    } else {
      d["truth"] = nullptr;
      ++false_positives;
    }
    dets.push_back(d);
  }
  nlohmann::json missed = nlohmann::json::array();
  for (size_t t = 0; t < truth.size(); ++t)
    if (!matched[t]) missed.push_back(truth[t].name);
  s["detections"] = dets;
  s["false_positives"] = false_positives;
  s["missed"] = missed;
  // The reported insertion point (the earliest bifurcation's) against the true range.
  s["insertion_point"] = !found.empty() && found[0].insertion
                             ? ScoreInsertion(found[0].insertion->point.p_W, all_truth)
                             : nlohmann::json(nullptr);
  return s;
}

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
  const Truth truth = o.truth.empty() ? Truth{} : ReadTruth(o.truth);
  RunInfo info;
  info.sweep_dir = o.sweep_dir;
  info.load_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const PipelineResult result = RunPipeline(sweep, masks, config);
  nlohmann::json score;
  if (!o.truth.empty()) {
    score = Score(result.bifurcations.bifurcations, truth, o.match_mm);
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
        std::cout << "    false positive: no true carina within " << o.match_mm << " mm\n";
      } else {
        std::cout << "    vs " << d["truth"].get<std::string>() << ": "
                  << d["error_to_carina_mm"].get<double>() << " mm from the carina, "
                  << d["error_to_junction_mm"].get<double>() << " mm from the junction\n";
      }
    }
  }
  if (!o.truth.empty()) {
    std::cout << "  false positives: " << score["false_positives"].get<int>() << ", missed:";
    if (score["missed"].empty()) std::cout << " none";
    for (const auto& m : score["missed"]) std::cout << " " << m.get<std::string>();
    std::cout << "\n";
    const auto& ins = score["insertion_point"];
    if (!ins.is_null())
      std::cout << "  insertion point " << (ins["in_range"].get<bool>() ? "inside" : "OUTSIDE")
                << " the true insertion range (" << ins["distance_to_range_centreline_mm"].get<double>()
                << " mm from its centreline, lumen radius " << ins["lumen_radius_mm"].get<double>()
                << " mm)\n";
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
  cmd->add_option("--truth", o->truth,
                  "ground_truth.json to score against (bifurcations[].carina_mm, junction_mm; in W, or\n"
                  "in L with an X_WL pose as bifurc export --robot writes): adds 'score' to result.json");
  cmd->add_option("--match-mm", o->match_mm,
                  "a detection within this distance of a true carina matches it")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");
  // Every pipeline key, with its default (pigs preset) and meaning, for --set and --config.
  std::string footer = "\nPipeline keys (--set pipeline.KEY=VALUE; defaults are the pigs preset):\n";
  for (const KeyDoc& k : KeyDocWriter::List(PipelineConfig{}, "pipeline")) {
    footer += "  " + k.key + " = " + k.default_value + "  " + k.doc;
    if (!k.allowed.empty()) footer += " [" + k.allowed + "]";
    footer += "\n";
  }
  cmd->footer(footer);
  cmd->callback([o]() { RunDetect(*o); });
}

}  // namespace bifurc::cli
