// Methods from outside through the bifurc CLI (docs/your-method.md): nnU-Net's file names round
// trip with `bifurc dataset --layout nnunet`, `bifurc score` scores a run's predictions as the
// run did, a suite of two methods writes its comparison, and `bifurc detect` runs a method on a
// recorded sweep.
#include <gtest/gtest.h>

#include "pipeline/scoring/metrics.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/tools/cli/cli_run.h"

namespace bifurc {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

json LoadJson(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// Metrics without those of the segmentation, the needle and the diagnosis (bifurc score has
// predictions only: no masks, no anatomy to send a needle through, no stages to attribute).
json WithoutSegmentation(json m) {
  m.erase("mean_iou");
  m.erase("mean_dice");
  for (const RunMetric& x : RunMetricList()) {
    const std::string& n = x.name;
    if (x.applies || n.rfind("fp_", 0) == 0 || n.rfind("error_", 0) == 0 || n == "failure_cause" ||
        n == "target_lost_at")
      m.erase(n);
  }
  return m;
}

// a == b, numbers within `tol` (a predictions.json holds millimetre text: read back, a position
// differs from the run's metres in its last bits), everything else exactly.
void ExpectSameJson(const json& a, const json& b, double tol, const std::string& path = "") {
  if (a.is_number_float() || b.is_number_float()) {
    ASSERT_TRUE(a.is_number() && b.is_number()) << path << ": " << a << " vs " << b;
    EXPECT_NEAR(a.get<double>(), b.get<double>(), tol) << path;
  } else if (a.is_object()) {
    ASSERT_TRUE(b.is_object()) << path;
    ASSERT_EQ(a.size(), b.size()) << path << ": " << a << " vs " << b;
    for (auto it = a.begin(); it != a.end(); ++it) {
      ASSERT_TRUE(b.contains(it.key())) << path << "." << it.key();
      ExpectSameJson(it.value(), b[it.key()], tol, path + "." + it.key());
    }
  } else if (a.is_array()) {
    ASSERT_TRUE(b.is_array() && a.size() == b.size()) << path;
    for (size_t i = 0; i < a.size(); ++i) ExpectSameJson(a[i], b[i], tol, path + "[" + std::to_string(i) + "]");
  } else {
    EXPECT_EQ(a, b) << path;
  }
}

const std::string kShort = " --set scan.length_mm=30 --set probe.image_width_px=128 --set probe.image_height_px=128";

class OutsideCli : public CliTempDir {};

TEST_F(OutsideCli, TheNnunetLayoutsNamesRoundTripWithTheDatasetLayout) {
  // The test split of one anatomy as nnU-Net's raw data, with its exact labels.
  const CliRun d = Cli("dataset scenarios/default.yaml --seeds 3 --split test --layout nnunet" + kShort + " --out " +
                       P("data") + " --quiet");
  ASSERT_EQ(d.code, 0) << d.err;
  const std::string ts = P("data") + "/nnunet/Dataset501_BifurcVessels";
  // A "network" that predicts what the data set's labels say for each case it is given, after
  // checking that its input image is byte for byte the data set's image of that case: the harness
  // names and writes the frames as the data set does, and reads nnU-Net's 0/1 labels back.
  std::ofstream(P("predict.sh")) << "for f in \"$1\"/*_0000.png; do\n"
                                    "  n=$(basename \"$f\" _0000.png)\n"
                                    "  cmp -s \"$f\" " << ts << "/imagesTs/\"$n\"_0000.png || exit 9\n"
                                    "  cp " << ts << "/labelsTs/\"$n\".png \"$2/$n.png\" || exit 8\n"
                                    "done\n";
  const CliRun r = Cli("run scenarios/default.yaml --set seed=3" + kShort +
                       " --set segmentation.backend=command --set segmentation.command_layout=nnunet"
                       " --set 'segmentation.command=[/bin/sh, " + P("predict.sh") + ", $IN, $OUT]' --no-figures --quiet --out " +
                       P("run"));
  ASSERT_EQ(r.code, 0) << r.err;
  const json result = LoadJson(P("run") + "/result.json");
  EXPECT_EQ(result["segmentation"]["backend"], "command");
  EXPECT_EQ(result["segmentation"]["command_layout"], "nnunet");
  // The labels are the exact masks: every frame's IoU is 1.
  EXPECT_EQ(result["metrics"]["mean_iou"], 1.0);
  std::ifstream csv(P("run") + "/segmentation.csv");
  std::string line;
  std::getline(csv, line);
  int frames = 0;
  while (std::getline(csv, line)) {
    ++frames;
    EXPECT_EQ(line.substr(line.find(',', line.find(',') + 1) + 1, 3), "1,1") << line;
  }
  EXPECT_GT(frames, 10);
}

TEST_F(OutsideCli, ScoreGivesARunsMetricsFromItsPredictionsAndSweep) {
  const CliRun r = Cli("run scenarios/default.yaml --set scan.length_mm=60 --save images,segmentation --no-figures --quiet --out " +
                       P("run"));
  ASSERT_EQ(r.code, 0) << r.err;
  const CliRun s = Cli("score " + P("run") + "/predictions.json --truth " + P("run") + "/ground_truth.json --sweep " +
                       P("run") + "/sweep --out " + P("score"));
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_NE(s.out.find("coverage: the sweep's true image planes (true_poses.csv)"), std::string::npos) << s.out;
  const json run = LoadJson(P("run") + "/result.json");
  const json score = LoadJson(P("score") + "/result.json");
  ExpectSameJson(WithoutSegmentation(score["metrics"]), WithoutSegmentation(run["metrics"]), 1e-9, "metrics");
  EXPECT_EQ(score["score"]["truth"], run["score"]["truth"]);
  // Without the sweep: every truth counts as covered; the target's outcome is the same here.
  const CliRun n = Cli("score " + P("run") + "/predictions.json --truth " + P("run") + "/ground_truth.json --out " +
                       P("score2") + " --quiet");
  ASSERT_EQ(n.code, 0) << n.err;
  EXPECT_EQ(LoadJson(P("score2") + "/result.json")["metrics"]["target_found"], run["metrics"]["target_found"]);
}

TEST_F(OutsideCli, ASuiteOfTwoMethodsWritesTheirComparison) {
  std::ofstream(P("compare.yaml")) << "name: compare\nruns:\n"
                                      "  - {scenario: " << fs::current_path().string() << "/scenarios/default.yaml, seeds: 1..2, label: bifurc,\n"
                                      "     set: {scan.length_mm: 60}}\n"
                                      "  - {scenario: " << fs::current_path().string() << "/scenarios/default.yaml, seeds: 1..2, label: baseline,\n"
                                      "     set: {scan.length_mm: 60, method.backend: command,\n"
                                      "           method.command: [tools/examples/split_baseline.py, $IN, $OUT]}}\n";
  const CliRun r = Cli("suite " + P("compare.yaml") + " --out " + P("suite"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("methods side by side (2 arms, 2 anatomies"), std::string::npos) << r.out;
  const json c = LoadJson(P("suite") + "/comparison.json");
  EXPECT_EQ(c["arms"].size(), 2u);
  EXPECT_EQ(LoadJson(P("suite") + "/result.json")["comparison"], c);
  // Each run's page and the suite's page exist; the baseline's run has its method in result.json.
  const json run = LoadJson(P("suite") + "/runs/baseline/seed1/result.json");
  EXPECT_EQ(run["method"]["backend"], "command");
  EXPECT_EQ(run["method"]["name"], "split baseline (tools/examples/split_baseline.py)");
  EXPECT_TRUE(fs::exists(P("suite") + "/report.html"));
}

TEST_F(OutsideCli, DetectRunsAMethodOnARecordedSweepAndScoresIt) {
  const CliRun r = Cli("run scenarios/default.yaml --set scan.length_mm=60 --set method.backend=command"
                       " --set 'method.command=[tools/examples/split_baseline.py, $IN, $OUT]'"
                       " --save images,segmentation --no-figures --quiet --out " + P("run"));
  ASSERT_EQ(r.code, 0) << r.err;
  const CliRun d = Cli("detect " + P("run") + "/sweep --set method.backend=command"
                       " --set 'method.command=[tools/examples/split_baseline.py, $IN, $OUT]' --truth " +
                       P("run") + "/sweep/ground_truth.json --out " + P("detect") + " --quiet");
  ASSERT_EQ(d.code, 0) << d.err;
  // The same predictions from the recorded sweep as in the run.
  EXPECT_EQ(LoadJson(P("detect") + "/predictions.json"), LoadJson(P("run") + "/predictions.json"));
  EXPECT_EQ(LoadJson(P("detect") + "/result.json")["score"]["metrics"]["target_found"],
            LoadJson(P("run") + "/result.json")["metrics"]["target_found"]);
}

}  // namespace
}  // namespace bifurc
