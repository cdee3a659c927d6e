/// @file
/// `bifurc score PREDICTIONS.json --truth ground_truth.json --out DIR [--sweep SWEEP_DIR]`:
/// scoring alone, for predictions made anywhere (docs/your-method.md): the same matching,
/// metrics and insertion rule as a run's (tools/runner/recorded_detect.h, ScorePredictions).

#include <filesystem>
#include <iostream>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "pipeline/core/strict_json.h"
#include "pipeline/scoring/truth.h"
#include "tools/cli/cli_common.h"
#include "tools/cli/commands.h"
#include "tools/runner/recorded_detect.h"

namespace bifurc::cli {

namespace {
namespace fs = std::filesystem;
using json = nlohmann::json;

struct ScoreOptions {
  std::string predictions;
  std::string truth;
  std::string sweep;
  std::string out;
  double match_mm = 20;
  std::string matching = "hungarian";
  bool quiet = false;
};

std::string Num(const json& v, int digits = 1) {
  if (v.is_null()) return "-";
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(digits);
  os << v.get<double>();
  return os.str();
}

// What a person reads first: the target, false positives, the insertion point, success.
std::string ScoreSummary(const json& r) {
  const json& m = r["metrics"];
  std::ostringstream os;
  os << "bifurc score " << r["predictions"].get<std::string>() << " against " << r["truth"].get<std::string>()
     << (r["method"].get<std::string>().empty() ? "" : " (" + r["method"].get<std::string>() + ")") << "\n"
     << "  coverage: " << r["coverage"].get<std::string>() << "\n"
     << "  target: "
     << (!m["target_covered"].get<bool>() ? "not covered by the sweep"
         : m["target_found"].get<bool>()  ? "found, " + Num(m["target_bifurcation_error_mm"]) + " mm from the carina"
                                          : "MISSED")
     << "\n  detections: " << r["detections"].size() << " (" << m["true_positives"].get<int>() << " true, "
     << m["false_positives"].get<int>() << " false positive" << (m["false_positives"].get<int>() == 1 ? "" : "s") << ")\n"
     << "  insertion point: "
     << (m["insertion_range_empty"].get<bool>() ? std::string("the insertion range is empty")
         : m["insertion_distance_to_range_mm"].is_null() ? std::string("none")
         : m["insertion_hit"].get<bool>() ? std::string("inside the range")
                                          : "OUTSIDE the range, " + Num(m["insertion_distance_to_range_mm"]) + " mm from it")
     << "\n  success (target found, no false positive): " << (m["success"].get<bool>() ? "yes" : "NO") << "\n";
  return os.str();
}

void Execute(const ScoreOptions& o) {
  PrepareOutputDir(o.out);  // first: a failed score never leaves an older result.json
  const json predictions = ParseJsonStrict(ReadTextFile(o.predictions), o.predictions);
  const SweepTruth truth = ReadTruth(o.truth);
  ScoreRequest q;
  q.predictions_name = o.predictions;
  q.truth_name = o.truth;
  q.sweep_dir = o.sweep;
  q.match_mm = o.match_mm;
  q.matching = o.matching;
  const json result = ScorePredictions(predictions, truth, q);
  const std::string summary = ScoreSummary(result);
  const fs::path out(o.out);
  WriteFileAtomic((out / "summary.txt").string(), summary);
  WriteFileAtomic((out / "result.json").string(), result.dump(2) + "\n");  // last
  if (!o.quiet) std::cout << summary << "  report: " << (out / "result.json").string() << "\n";
}
}  // namespace

void AddScoreCommand(CLI::App* app) {
  auto o = std::make_shared<ScoreOptions>();
  CLI::App* cmd = app->add_subcommand(
      "score",
      "Score predictions made anywhere (predictions.json: bifurcations and the insertion point in the\n"
      "sweep's frame W, docs/your-method.md) against a ground truth, with a run's matching, metrics and\n"
      "insertion rule. Writes result.json (metrics, score, detections; last) and summary.txt into --out.");
  AddInputArgument(cmd, "predictions", &o->predictions, "predictions.json");
  cmd->add_option("--truth", o->truth, "ground_truth.json (bifurc run, export, or an expert-labelled file)")->required();
  cmd->add_option("--sweep", o->sweep,
                  "the recorded sweep folder the predictions were made on: coverage and the scanned insertion\n"
                  "range from its image planes (its true_poses.csv when it has one), and the predictions checked\n"
                  "against its scene and frames; without it every true bifurcation counts as covered");
  AddOutOption(cmd, &o->out, "output folder (created)");
  AddMatchOptions(cmd, &o->match_mm, &o->matching);
  AddQuietFlag(cmd, &o->quiet);
  cmd->callback([o]() { Execute(*o); });
}

}  // namespace bifurc::cli
