// The bifurc CLI as a user runs it: exit codes, one-line errors, no result on failure.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "pipeline/core/image_io.h"
#include "pipeline/core/recorded_sweep.h"
#include "tests/tools/cli/cli_run.h"
#include "sim/analytic_tubes.h"

namespace bifurc {
namespace {

namespace fs = std::filesystem;

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("bifurc_cli_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    sweep_ = (root_ / "sweep").string();
    out_ = (root_ / "out").string();
    AnalyticSweepSpec spec;
    spec.frames = 60;
    WriteAnalyticSweep(sweep_, MakeAnalyticSweep(MakeY(YSpec{}), spec));
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
  std::string sweep_, out_;
};

TEST_F(CliTest, DetectWritesEveryOutputAndASummary) {
  const CliRun r = Cli("detect " + sweep_ + " --out " + out_);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("1 bifurcation(s)"), std::string::npos) << r.out;
  for (const char* f : {"result.json", "config.resolved.yaml", "detections.csv", "tracks.csv",
                        "merges.csv", "bifurcations.csv"})
    EXPECT_TRUE(fs::exists(fs::path(out_) / f)) << f;
  // The resolved configuration reproduces the run: feeding it back gives the same result.
  const std::string again = (root_ / "again").string();
  const CliRun r2 = Cli("detect " + sweep_ + " --config " + out_ + "/config.resolved.yaml --out " + again);
  ASSERT_EQ(r2.code, 0) << r2.err;
  std::ifstream a(fs::path(out_) / "bifurcations.csv"), b(fs::path(again) / "bifurcations.csv");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
}

TEST_F(CliTest, TruthScoresDetectionsAgainstCarinaAndJunction) {
  const std::string truth = (root_ / "truth.json").string();
  const YGeometry g = YGroundTruth(YSpec{});
  std::ofstream(truth) << "{\"bifurcations\": [{\"name\": \"Y\", \"carina_mm\": [" << g.carina_W.x() * 1e3
                       << ", " << g.carina_W.y() * 1e3 << ", " << g.carina_W.z() * 1e3
                       << "], \"junction_mm\": [0, 60, -20]}, {\"name\": \"far\", \"carina_mm\": [0, "
                          "500, -20], \"junction_mm\": [0, 500, -20]}]}";
  const CliRun r = Cli("detect " + sweep_ + " --out " + out_ + " --truth " + truth);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("vs Y: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("false positives: 0, missed: none; not covered by the sweep: far"),
            std::string::npos) << r.out;
  std::ofstream(truth) << "{\"bifurcations\": [{\"carina_mm\": [1, 2]}]}";
  const CliRun bad = Cli("detect " + sweep_ + " --out " + out_ + " --truth " + truth);
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err, "bifurc: " + truth + ": bifurcations[0].carina_mm: must be a list of 3 numbers (mm) (got [1,2])\n");
}

// The insertion point is scored against the true range: parent-centreline samples with radius.
// The Y's parent runs along y at x = 0, z = -20 mm (r = 3.5 mm); BIFURC's bifurcation lies near
// the carina (y = 65.2 mm), so its insertion point is near y = 45 mm: inside a range measured
// 20-50 mm from the carina, outside one measured 20-50 mm from the junction (y = 60 mm).
TEST_F(CliTest, TruthScoresTheInsertionPointAgainstTheRange) {
  const std::string truth = (root_ / "truth.json").string();
  auto write_truth = [&](double from_y_mm) {
    std::ofstream t(truth);
    t << "{\"bifurcations\": [{\"carina_mm\": [0, 65.2, -20], \"junction_mm\": [0, 60, -20]}],"
      << " \"insertion\": {\"reference\": \"carina\", \"range_mm\": [20, 50], \"samples\": [";
    for (int k = 20; k <= 50; ++k)
      t << (k > 20 ? ", " : "") << "{\"point_mm\": [0, " << from_y_mm - k << ", -20], \"radius_mm\": 3.5}";
    t << "]}}";
  };
  write_truth(65.2);
  const CliRun in = Cli("detect " + sweep_ + " --out " + out_ + " --truth " + truth);
  ASSERT_EQ(in.code, 0) << in.err;
  EXPECT_NE(in.out.find("insertion point inside the true insertion range"), std::string::npos) << in.out;
  write_truth(60);
  const CliRun out = Cli("detect " + sweep_ + " --out " + out_ + " --truth " + truth);
  ASSERT_EQ(out.code, 0) << out.err;
  EXPECT_NE(out.out.find("insertion point OUTSIDE the true insertion range"), std::string::npos) << out.out;
}

TEST_F(CliTest, BadInputIsOneLineExitTwoAndNoResult) {
  // A previous successful run's result must not survive a failed run.
  ASSERT_EQ(Cli("detect " + sweep_ + " --out " + out_).code, 0);
  fs::remove(fs::path(sweep_) / "masks/0010.png");
  const CliRun r = Cli("detect " + sweep_ + " --out " + out_);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "bifurc: " + sweep_ + "/masks/0010.png (frame 10): mask file missing\n");
  EXPECT_FALSE(fs::exists(fs::path(out_) / "result.json"));
}

TEST_F(CliTest, BadOptionsNameKeyAndValue) {
  struct Case {
    std::string args, err;
  } cases[] = {
      {"detect " + sweep_ + " --out " + out_ + " --set pipeline.delta_bd_mm=-1",
       "bifurc: --set pipeline.delta_bd_mm=-1: pipeline.delta_bd_mm: must be in (0, 1000] (got -1)\n"},
      {"detect " + sweep_ + " --out " + out_ + " --set pipeline.delta_q=1",
       "bifurc: --set pipeline.delta_q=1: pipeline.delta_q: unknown key"},
      {"detect " + sweep_ + " --out " + out_ + " --set pipeline.erosion_rule=shrink",
       "bifurc: --set pipeline.erosion_rule=shrink: pipeline.erosion_rule: must be one of erode | "
       "box_threshold (got shrink)\n"},
      {"detect " + root_.string() + "/none --out " + out_,
       "bifurc: " + root_.string() + "/none: not a directory (expected a recorded sweep)\n"},
      {"detect " + sweep_ + " --out " + out_ + " --config " + root_.string() + "/missing.yaml",
       "bifurc: " + root_.string() + "/missing.yaml: cannot open file\n"},
      {"detect " + sweep_ + " --out " + out_ + " --preset cows", "bifurc: --preset: cows not in"},
      {"detect " + sweep_, "bifurc: --out is required"},
  };
  for (const auto& c : cases) {
    const CliRun r = Cli(c.args);
    EXPECT_EQ(r.code, 2) << c.args;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.substr(0, c.err.size()), c.err) << c.args;
    EXPECT_FALSE(fs::exists(fs::path(out_) / "result.json"));
  }
}

TEST_F(CliTest, ConfigFileKeysAreStrict) {
  const std::string cfg = (root_ / "c.yaml").string();
  std::ofstream(cfg) << "pipeline:\n  preset: phantom\n  delta_sd_mm: ten\n";
  const CliRun r = Cli("detect " + sweep_ + " --out " + out_ + " --config " + cfg);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "bifurc: " + cfg + ":3:16: pipeline.delta_sd_mm: must be a number (got 'ten')\n");
  std::ofstream(cfg) << "pipline:\n  preset: phantom\n";
  const CliRun r2 = Cli("detect " + sweep_ + " --out " + out_ + " --config " + cfg);
  EXPECT_EQ(r2.code, 2);
  EXPECT_EQ(r2.err, "bifurc: " + cfg + ":1:1: pipline: unknown key (a --config file holds only a 'pipeline' section)\n");
}

// bifurc export writes a recorded sweep that bifurc detect reads: images and 16-bit masks on
// the header's grid, bytes identical for the same seed, and bad values rejected up front.
TEST(CliExport, WritesARecordedSweepThatDetectReads) {
  const fs::path root = fs::temp_directory_path() / ("bifurc_cli_export_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string a = (root / "a").string(), b = (root / "b").string();
  const std::string args = "export scenarios/default.yaml --set scan.length_mm=5 --out ";
  const CliRun r = Cli(args + a);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(Cli(args + b).code, 0);
  const RecordedSweep s = ReadSweep(a);
  ASSERT_EQ(s.frames.size(), 4u);  // 5 mm at 50 mm/s and 30 Hz
  const cv::Mat mask = LoadSweepMask(s, 0);
  EXPECT_EQ(mask.cols, s.header.image_width_px);
  EXPECT_GT(cv::countNonZero(mask), 0) << "the default scene's vessels are in view";
  for (const auto& f : s.frames) {
    ASSERT_FALSE(f.image.empty());
    std::ifstream ia(fs::path(a) / f.image, std::ios::binary), ib(fs::path(b) / f.image, std::ios::binary);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(ia), {}), std::string(std::istreambuf_iterator<char>(ib), {}))
        << f.image << " differs between two runs with the same seed";
  }
  EXPECT_TRUE(fs::exists(fs::path(a) / "ground_truth.json"));
  EXPECT_EQ(Cli("detect " + a + " --out " + (root / "d").string()).code, 0);
  const CliRun bad = Cli("export scenarios/default.yaml --set probe.depth_mm=-5 --out " + (root / "c").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(Lines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("probe.depth_mm"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(root / "c" / "result.json"));
  fs::remove_all(root);
}

// The same seed gives the same mesh bytes from two separate runs of bifurc phantom (in one
// process too: tests/phantoms/phantom_test.cc, PhantomDeterminism).
TEST(CliPhantom, SameSeedGivesIdenticalMeshBytesAcrossRuns) {
  const fs::path root = fs::temp_directory_path() / ("bifurc_cli_phantom_" + std::to_string(::getpid()));
  fs::remove_all(root);
  for (const char* run : {"a", "b"})
    ASSERT_EQ(Cli("phantom scenarios/default.yaml --set seed=11 --out " + (root / run).string()).code, 0);
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(root / "a")) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".stl" && ext != ".ply") continue;
    std::ifstream ia(entry.path(), std::ios::binary), ib(root / "b" / entry.path().filename(), std::ios::binary);
    const std::string da(std::istreambuf_iterator<char>(ia), {}), db(std::istreambuf_iterator<char>(ib), {});
    EXPECT_GT(da.size(), 1000u);
    EXPECT_TRUE(da == db) << entry.path().filename() << " differs between runs";
    ++compared;
  }
  EXPECT_EQ(compared, 4);  // arterial and venous trees, STL and PLY
  fs::remove_all(root);
}

// Start-up: bifurc itself must not link the ~250 shared libraries of OpenCV's imgcodecs and
// videoio and of OSMesa (0.2 s before main); only the render helper it execs does.
std::string Ldd(const std::string& binary) {
  FILE* p = popen(("ldd " + binary + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  pclose(p);
  return out;
}

TEST(CliStartup, OnlyTheRenderHelperLinksVideoImageCodecsAndGl) {
  // The front users type (tools/cli/front_main.cc) loads none of the heavy libraries; bifurc-full,
  // which it hands the commands to, loads OpenCV's core but no codec, video or GL library.
  const std::string front = Ldd(BIFURC_CLI);
  for (const char* lib : {"libopencv", "libmujoco", "libgmp", "libyaml-cpp", "libOSMesa"})
    EXPECT_EQ(front.find(lib), std::string::npos) << lib << " is linked by the bifurc front: " << front;
  const std::string bifurc = Ldd((fs::path(BIFURC_CLI).parent_path() / "bifurc-full").string());
  ASSERT_NE(bifurc.find("libopencv_core"), std::string::npos) << bifurc;
  for (const char* lib : {"libopencv_imgcodecs", "libopencv_videoio", "libOSMesa", "libgdal", "libavcodec",
                          "libtiff"})
    EXPECT_EQ(bifurc.find(lib), std::string::npos) << lib << " is linked by bifurc";
  const std::string helper = Ldd((fs::path(BIFURC_CLI).parent_path() / "bifurc-render").string());
  for (const char* lib : {"libopencv_videoio", "libOSMesa"})
    EXPECT_NE(helper.find(lib), std::string::npos) << lib << " missing from bifurc-render";
}

// libtiff is loaded on first use (pipeline/core/image_io.cc): export --save-envelope still writes
// float TIFFs of the native grid, one per frame.
TEST(CliStartup, EnvelopeTiffsAreWrittenWithLibtiffLoadedOnDemand) {
  const fs::path out = fs::temp_directory_path() / ("bifurc_cli_envelope_" + std::to_string(::getpid()));
  const CliRun r = Cli("export scenarios/default.yaml --set scan.length_mm=2 --save-envelope --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const RecordedSweep s = ReadSweep(out.string());
  ASSERT_EQ(s.frames.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "envelope/%05d.tiff", k);
    const cv::Mat e = ReadFloatTiff((out / name).string());
    EXPECT_EQ(e.type(), CV_32FC1);
    EXPECT_GT(e.rows * e.cols, 1000);
    double lo = 0, hi = 0;
    cv::minMaxLoc(e, &lo, &hi);
    EXPECT_GE(lo, 0);
    EXPECT_GT(hi, 0);
  }
  fs::remove_all(out);
}

TEST(CliStartup, RenderRunsTheHelperWithTheSameOptionsAndErrors) {
  const CliRun help = Cli("render --help");
  EXPECT_EQ(help.code, 0);
  for (const char* opt : {"--set", "--out", "scenario"}) EXPECT_NE(help.out.find(opt), std::string::npos) << opt;
  // An error only the helper can find (it loads the scenario): one line, exit 2, no result.
  const fs::path out = fs::temp_directory_path() / ("bifurc_cli_render_" + std::to_string(::getpid()));
  const CliRun bad = Cli("render scenarios/default.yaml --set render.width_px=5 --out " + out.string());
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_EQ(Lines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("render.width_px"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(out / "result.json"));
  fs::remove_all(out);
}

TEST(CliDocs, ScenarioKeyReferenceIsCurrent) {
  // docs/scenario-keys.md must hold exactly what `bifurc keys` prints (regenerate it with
  // tools/scripts/update-docs.sh after changing a config struct).
  const CliRun r = Cli("keys");
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in("docs/scenario-keys.md");
  const std::string doc(std::istreambuf_iterator<char>(in), {});
  const auto table = doc.find("| key |");
  ASSERT_NE(table, std::string::npos);
  EXPECT_EQ(doc.substr(table), r.out) << "docs/scenario-keys.md is stale: run tools/scripts/update-docs.sh";
}

TEST_F(CliTest, HelpExplainsEveryOption) {
  const CliRun r = Cli("detect --help");
  EXPECT_EQ(r.code, 0);
  for (const char* opt : {"--preset", "--config", "--set", "--out", "sweep_dir"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  const CliRun top = Cli("--help");
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.out.find("detect"), std::string::npos);
}

// On pig seed 12 the femoral vein runs 7.6-8.5 mm beside the artery for the whole
// sweep (closer than delta_bd_mm), and single-linkage grouping chained every pair into one
// false bifurcation at t = 0. The per-source-pair runs find the arterial carina.
TEST(CliIssue15, PigSeed12FindsTheArterialCarina) {
  const fs::path root = fs::temp_directory_path() / ("bifurc_p12_" + std::to_string(::getpid()));
  fs::remove_all(root);
  ASSERT_EQ(Cli("export scenarios/pig.yaml --set seed=12 --out " + (root / "s").string()).code, 0);
  const CliRun r = Cli("detect " + (root / "s").string() + " --truth " + (root / "s/ground_truth.json").string() +
                       " --out " + (root / "d").string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(root / "d/result.json");
  const nlohmann::json result = nlohmann::json::parse(in);
  const nlohmann::json& m = result["score"]["metrics"];
  ASSERT_TRUE(m["target_found"].get<bool>()) << r.out;
  EXPECT_LT(m["target_bifurcation_error_mm"].get<double>(), 5.0) << r.out;
  fs::remove_all(root);
}

// bifurc run: bad backend keys and values are one line naming the key and value, exit 2, and
// no result.json, even where an earlier run left one.
TEST(CliRun, BadSegmentationKeysAreOneLineExitTwoNoResult) {
  const fs::path out = fs::temp_directory_path() / ("bifurc_runbad_" + std::to_string(::getpid()));
  fs::create_directories(out);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--set segmentation.backend=unet",
       "bifurc: --set segmentation.backend=unet: segmentation.backend: must be one of oracle | degraded | "
       "classical | learned | command | python (got unet)\n"},
      {"--set segmentation.backend=learned --set segmentation.model=/nonexistent/m.onnx",
       "bifurc: segmentation.model: /nonexistent/m.onnx: cannot open file\n"},
      {"--set segmentation.backend=learned --set segmentation.model=scenarios/default.yaml",
       "bifurc: segmentation.model: scenarios/default.yaml: not an ONNX model (unknown wire type 3)\n"},
      {"--set segmentation.threshold=1",
       "bifurc: --set segmentation.threshold=1: segmentation.threshold: must be in (0, 1) (got 1)\n"},
      {"--set segmentation.target_iou=0",
       "bifurc: --set segmentation.target_iou=0: segmentation.target_iou: must be in (0, 1] (got 0)\n"},
      {"--set segmentation.target_iou=1.5",
       "bifurc: --set segmentation.target_iou=1.5: segmentation.target_iou: must be in (0, 1] (got 1.5)\n"},
      {"--save pictures", "bifurc: --save pictures: must be a list of images | masks | segmentation | plus | slicer | doppler | needle\n"},
  };
  for (const auto& [args, expected] : cases) {
    std::ofstream(out / "result.json") << "{}";  // a stale result must not survive
    const CliRun r = Cli("run scenarios/default.yaml " + args + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(r.err, expected);
    EXPECT_FALSE(fs::exists(out / "result.json")) << args;
  }
  fs::remove_all(out);
}

// bifurc run draws its figures (the tracks figure by gnuplot, started once the bifurcations are
// known, beside the rest of the run): both PNGs are there, decode, and result.json names them;
// without gnuplot the tracks figure is skipped and the note says so.
TEST(CliRun, FiguresAreDrawnAndNamedInTheResult) {
  const fs::path out = fs::temp_directory_path() / ("bifurc_runfig_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const CliRun r = Cli("run scenarios/default.yaml --set scan.length_mm=30 --quiet --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json result = nlohmann::json::parse(std::ifstream(out / "result.json"));
  const cv::Mat strip = ReadPng((out / "fig_frames.png").string());
  EXPECT_EQ(strip.type(), CV_8UC3);
  EXPECT_GT(strip.cols, strip.rows);  // a row of tiles over a legend
  EXPECT_EQ(result["figures"]["frames"], (out / "fig_frames.png").string());
  const bool gnuplot = std::system("command -v gnuplot > /dev/null 2>&1") == 0;
  if (gnuplot) {
    const cv::Mat tracks = ReadPng((out / "fig_tracks.png").string());
    EXPECT_EQ(tracks.cols, 1400);
    EXPECT_EQ(tracks.rows, 1000);
    EXPECT_EQ(result["figures"]["tracks"], (out / "fig_tracks.png").string());
    EXPECT_TRUE(fs::exists(out / "figures" / "fig_tracks.gp"));
    EXPECT_FALSE(result["figures"].contains("note"));
  } else {
    EXPECT_TRUE(result["figures"]["tracks"].is_null());
    EXPECT_NE(result["figures"]["note"].get<std::string>().find("gnuplot not found"), std::string::npos);
  }
  fs::remove_all(out);
}

// bifurc run --save writes a recorded sweep that bifurc detect reproduces.
TEST(CliRun, SavedSweepReproducesTheRunWithDetect) {
  const fs::path out = fs::temp_directory_path() / ("bifurc_runsave_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const CliRun r = Cli("run scenarios/default.yaml --set scan.length_mm=70 --set segmentation.backend=classical "
                       "--save images,segmentation --no-figures --out " + (out / "run").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("target femoral_bifurcation: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[8/9] scoring"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[9/9] diagnosis"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");
  const CliRun d = Cli("detect " + (out / "run/sweep").string() + " --out " + (out / "det").string());
  ASSERT_EQ(d.code, 0) << d.err;
  std::ifstream a(out / "run/bifurcations.csv"), b(out / "det/bifurcations.csv");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
  std::ifstream res(out / "run/result.json");
  const nlohmann::json j = nlohmann::json::parse(res);
  for (const char* k : {"target_found", "target_bifurcation_error_mm", "junction_error_mm", "true_positives",
                        "false_positives", "false_negatives", "success", "insertion_hit",
                        "insertion_distance_to_range_mm", "mean_iou", "mean_dice"})
    EXPECT_TRUE(j["metrics"].contains(k)) << k;
  for (const char* k : {"anatomy", "poses", "frames", "segmentation", "detection", "pipeline", "scoring", "diagnosis", "total"})
    EXPECT_TRUE(j["timing_s"].contains(k)) << k;
  EXPECT_TRUE(j.contains("ground_truth") && j.contains("resolved_scenario") && j.contains("detections"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace bifurc
