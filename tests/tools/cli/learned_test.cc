// The learned backend end to end: the shipped model (pipeline/segmentation/models/) segments simulated human,
// paper-like pig and phantom scans it was not trained on (training seeds 11..34,
// scenarios/suites/learned_train_all.yaml) with IoU >= 0.8 against the exact masks; and the training loop as a user runs it, on a tiny
// data set: bifurc dataset -> tools/scripts/train_segmentation.py (one epoch) -> an ONNX file the C++
// backend loads and `bifurc run` uses.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <nlohmann/json.hpp>

#include "pipeline/segmentation/learned_model.h"
#include "tests/test_size.h"
#include "tests/tools/cli/cli_run.h"
#include "tools/runner/runner.h"
#include "tools/runner/scenario.h"

namespace bifurc {
namespace {
namespace fs = std::filesystem;

TEST(LearnedBackend, ShippedModelReachesIou08OnUnseenScansOfEveryPreset) {
  ASSERT_TRUE(fs::exists(ShippedModelPath())) << ShippedModelPath();
  for (const char* file : {"scenarios/default.yaml", "scenarios/pig_paper.yaml", "scenarios/phantom.yaml"}) {
    // Under the sanitizers (tests/test_size.h) the scans' first 60 mm.
    std::vector<std::string> set = {"seed=3", "segmentation.backend=learned"};
    if (testing_size::Reduced()) set.push_back("scan.length_mm=60");
    Scenario s = LoadScenario(file, set);
    const RunResult r = RunScenario(s);
    ASSERT_NE(r.segmentation, nullptr);
    const double iou = r.segmentation->quality.mean_iou;
    RecordProperty(std::string("iou_") + fs::path(file).stem().string(), std::to_string(iou));
    EXPECT_GE(iou, 0.8) << file << " seed 3";
  }
}

// Debian's interpreter (tools/setup.sh installs python3-torch for it), not one a PATH may put
// first.
constexpr const char* kPython = "/usr/bin/python3";

bool TorchAvailable() {
  const std::string cmd = std::string(kPython) + " -c 'import torch, numpy, PIL' >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

TEST(LearnedBackend, OneEpochOnATinyDataSetExportsAModelTheBackendLoads) {
  if (!TorchAvailable())
    GTEST_SKIP() << kPython << " cannot import torch, numpy and PIL: install python3-torch python3-numpy "
                 << "python3-pil (tools/setup.sh does)";
  const fs::path root = fs::temp_directory_path() / ("bifurc_train_" + std::to_string(::getpid()));
  fs::remove_all(root);
  // Two short human scans (12 frames each, every 4th kept): one train, one val anatomy.
  CliRun r = Cli("dataset scenarios/default.yaml --seeds 1..2 --every 4 --set scan.length_mm=20 --quiet --out " +
                 (root / "data").string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream manifest(root / "data/manifest.csv");
  std::string header;
  std::getline(manifest, header);
  EXPECT_EQ(header, "image,mask,labels,anatomy,scenario,preset,seed,frame,time_s,split,vessel_fraction");

  const fs::path model = root / "model.onnx";
  const std::string train = std::string(kPython) + " tools/scripts/train_segmentation.py " + (root / "data").string() +
                            " --epochs 1 --size 64 --base 4 --levels 2 --quiet --out " + model.string() + " > " +
                            (root / "train.log").string() + " 2>&1";
  ASSERT_EQ(std::system(train.c_str()), 0) << std::ifstream(root / "train.log").rdbuf();
  ASSERT_TRUE(fs::exists(model));
  ASSERT_TRUE(fs::exists(root / "model.json"));

  // The C++ backend loads it with its own checks; the card has the held-out IoU per anatomy.
  LearnedSegmenter net(model.string(), 0.5);
  EXPECT_EQ(net.input_width(), 64);
  EXPECT_EQ(net.input_height(), 64);
  std::ifstream card_file(root / "model.json");
  const nlohmann::json card = nlohmann::json::parse(card_file);
  EXPECT_EQ(card["held_out_iou_per_anatomy"].size(), 1u) << card.dump(2);
  EXPECT_EQ(card["train"]["anatomies"].size(), 1u);

  // And bifurc run segments a scan with it.
  r = Cli("run scenarios/default.yaml --set scan.length_mm=20 --set segmentation.backend=learned "
          "--set segmentation.model=" + model.string() + " --no-figures --quiet --out " + (root / "run").string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream result_file(root / "run/result.json");
  const nlohmann::json result = nlohmann::json::parse(result_file);
  EXPECT_EQ(result["segmentation"]["backend"], "learned") << result["segmentation"].dump();
  fs::remove_all(root);
}

}  // namespace
}  // namespace bifurc

namespace bifurc {
namespace {

std::string ReadText(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// bifurc dataset: every frame of an anatomy in one split; with 4 anatomies, test 0.2 and val
// 0.2 give round(0.8) = 1 test, 1 val, 2 train; the same command gives the same bytes.
TEST(Dataset, SplitsByAnatomyReproduciblyWithTheDocumentedCounts) {
  const fs::path root = fs::temp_directory_path() / ("bifurc_dataset_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string args = "dataset scenarios/default.yaml --seeds 1..4 --every 3 --set scan.length_mm=10 "
                           "--val-fraction 0.2 --test-fraction 0.2 --quiet --out ";
  ASSERT_EQ(Cli(args + (root / "a").string()).code, 0);
  ASSERT_EQ(Cli(args + (root / "b").string()).code, 0);
  const std::string manifest = ReadText(root / "a/manifest.csv");
  EXPECT_EQ(manifest, ReadText(root / "b/manifest.csv"));
  std::map<std::string, std::set<std::string>> splits_of;
  std::map<std::string, int> anatomies_in;
  std::istringstream lines(manifest);
  std::string line;
  std::getline(lines, line);
  int rows = 0;
  while (std::getline(lines, line)) {
    std::vector<std::string> f;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    ASSERT_EQ(f.size(), 11u) << line;
    splits_of[f[3]].insert(f[9]);
    EXPECT_TRUE(fs::exists(root / "a" / f[0])) << f[0];
    EXPECT_TRUE(fs::exists(root / "a" / f[1])) << f[1];
    EXPECT_TRUE(fs::exists(root / "a" / f[2])) << f[2];
    ++rows;
  }
  ASSERT_EQ(splits_of.size(), 4u);
  for (const auto& [anatomy, splits] : splits_of) {
    EXPECT_EQ(splits.size(), 1u) << anatomy;
    ++anatomies_in[*splits.begin()];
  }
  EXPECT_EQ(anatomies_in["test"], 1);
  EXPECT_EQ(anatomies_in["val"], 1);
  EXPECT_EQ(anatomies_in["train"], 2);
  EXPECT_EQ(rows, 4 * 3);  // 10 mm at 50 mm/s, 30 fps: 7 frames, every 3rd: 0, 3, 6
  fs::remove_all(root);
}

TEST(Dataset, BadInputIsOneLineExitTwoNoResult) {
  const fs::path out = fs::temp_directory_path() / ("bifurc_dataset_bad_" + std::to_string(::getpid()));
  fs::create_directories(out);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"scenarios/default.yaml --seeds 1..x", "bifurc: --seeds 1..x: must be N, A..B or [N, M, ...]\n"},
      {"scenarios/suites/regression.yaml --seeds 1..3",
       "bifurc: --seeds 1..3: scenarios/suites/regression.yaml is a suite, which lists its own seeds\n"},
      {"scenarios/default.yaml --split holdout", "bifurc: --split holdout: must be auto | train | val | test\n"},
      {"scenarios/missing.yaml", "bifurc: scenarios/missing.yaml: cannot open file\n"},
  };
  for (const auto& [args, expected] : cases) {
    std::ofstream(out / "result.json") << "{}";
    const CliRun r = Cli("dataset " + args + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(r.err, expected) << args;
    EXPECT_FALSE(fs::exists(out / "result.json")) << args;
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace bifurc
