// tools/report/ without a browser: the CSV reader, lumen outlines against the masks
// they outline (filled back by OpenCV), the JPEG writer against OpenCV's decoder, the ranking of
// sweep configurations against hand-ranked tables, the page data of a real run against its
// files, `bifurc report` redrawing the page a run wrote, and its one-line errors with exit 2.
// The pages in a browser: report_pages_test.mjs (ctest ReportPages.*).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>

#include "pipeline/core/check.h"
#include "tests/tools/cli/cli_run.h"
#include "tools/report/assets.h"
#include "tools/report/csv_table.h"
#include "tools/report/jpeg_writer.h"
#include "tools/report/report.h"
#include "tools/report/sweep_rank.h"
#include "tools/report/viewer_data.h"

namespace bifurc::report {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("bifurc_report_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST(Csv, ReadsQuotedCellsAndRejectsRaggedRows) {
  const CsvTable t = ParseCsv("a,b,c\n1,\"x,y\",\"say \"\"hi\"\"\"\n2,,3.5\n", "t.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], "x,y");
  EXPECT_EQ(t.rows[0][2], "say \"hi\"");
  EXPECT_EQ(CellJson(t.rows[1][1]), json(nullptr));
  EXPECT_EQ(CellJson(t.rows[1][2]), json(3.5));
  EXPECT_EQ(CellJson(t.rows[0][0]), json(1));
  EXPECT_EQ(t.Column("c"), 2);
  try {
    ParseCsv("a,b\n1,2\n3\n", "t.csv");
    FAIL() << "a short row was read";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.csv:3: 1 cells, the header has 2");
  }
  try {
    (void)t.Column("zz");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.csv: no column zz");
  }
}

// The polygons of an SVG path of OutlinePath ("M x y L x y ... Z" subpaths).
std::vector<std::vector<cv::Point2d>> Polygons(const std::string& path) {
  std::vector<std::vector<cv::Point2d>> out;
  const std::regex token("([MLZ])|(-?[0-9]+(\\.[0-9]+)?)");
  std::vector<double> numbers;
  char op = 0;
  auto flush = [&] {
    for (size_t i = 0; i + 1 < numbers.size(); i += 2) out.back().push_back({numbers[i], numbers[i + 1]});
    numbers.clear();
  };
  for (auto it = std::sregex_iterator(path.begin(), path.end(), token); it != std::sregex_iterator(); ++it) {
    const std::string t = it->str();
    if (t == "M" || t == "L" || t == "Z") {
      if (op) flush();
      op = t[0];
      if (op == 'M') out.emplace_back();
    } else {
      EXPECT_TRUE(op == 'M' || op == 'L') << path;
      numbers.push_back(std::stod(t));
    }
  }
  if (op) flush();
  return out;
}

TEST(OutlinePath, FilledBackItIsTheMaskItOutlines) {
  cv::Mat mask = cv::Mat::zeros(64, 80, CV_8UC1);
  cv::rectangle(mask, cv::Point(2, 3), cv::Point(9, 7), 255, cv::FILLED);  // pixels 2..9 x 3..7
  cv::ellipse(mask, cv::Point(45, 35), cv::Size(20, 12), 30, 0, 360, 255, cv::FILLED);
  const std::string path = OutlinePath(mask, 0.5);
  const auto polygons = Polygons(path);
  ASSERT_EQ(polygons.size(), 2u) << path;
  // The rectangle's corners are its corner pixels' centres.
  bool found_rectangle = false;
  for (const auto& p : polygons) {
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const auto& q : p) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
    if (x1 < 20) {
      found_rectangle = true;
      EXPECT_EQ(p.size(), 4u);
      EXPECT_DOUBLE_EQ(x0, 2.5);
      EXPECT_DOUBLE_EQ(x1, 9.5);
      EXPECT_DOUBLE_EQ(y0, 3.5);
      EXPECT_DOUBLE_EQ(y1, 7.5);
    }
  }
  EXPECT_TRUE(found_rectangle) << path;
  // Filled by OpenCV's polygon fill at the pixel centres, the outline gives the mask back but
  // for pixels the simplification cut off along the boundary.
  cv::Mat filled = cv::Mat::zeros(mask.size(), CV_8UC1);
  std::vector<std::vector<cv::Point>> ints;
  for (const auto& p : polygons) {
    ints.emplace_back();
    for (const auto& q : p) ints.back().push_back({static_cast<int>(q.x - 0.5), static_cast<int>(q.y - 0.5)});
  }
  cv::fillPoly(filled, ints, 255);
  cv::polylines(filled, ints, true, 255);
  cv::Mat diff;
  cv::bitwise_xor(mask, filled, diff);
  EXPECT_LE(cv::countNonZero(diff), 0.03 * cv::countNonZero(mask)) << path;
}

TEST(Jpeg, OpenCvDecodesWhatItWrites) {
  cv::Mat gray(48, 64, CV_8UC1);
  for (int v = 0; v < gray.rows; ++v)
    for (int u = 0; u < gray.cols; ++u) gray.at<uint8_t>(v, u) = static_cast<uint8_t>((u * 4 + v * 2) % 256);
  const std::string bytes = EncodeJpegGray(gray, 95, "test.jpg");
  ASSERT_GT(bytes.size(), 100u);
  EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 0xFF);
  EXPECT_EQ(static_cast<unsigned char>(bytes[1]), 0xD8);
  const cv::Mat decoded = cv::imdecode(std::vector<uchar>(bytes.begin(), bytes.end()), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(decoded.type(), CV_8UC1);
  ASSERT_EQ(decoded.size(), gray.size());
  EXPECT_LT(cv::norm(decoded, gray, cv::NORM_L1) / gray.total(), 3.0);
}

TEST(RankConfigurations, ObjectiveThenSuccessThenFewerFalsePositivesThenError) {
  // Configurations 0..4 ranked by hand: success_rate (higher); ties by success (same), fewer
  // false positives, lower mean error; an empty objective last.
  const CsvTable t = ParseCsv(
      "config,success_rate,false_positives_per_scan,target_error_mean_mm\n"
      "0,0.5,0,1\n"
      "1,1,0.5,1\n"
      "2,1,0,2\n"
      "3,,0,0\n"
      "4,1,0,1.5\n",
      "aggregate.csv");
  EXPECT_EQ(RankConfigurations(t, "success_rate"), (std::vector<size_t>{4, 2, 1, 0, 3}));
  // Lower is better; empty last; ties (1 and 0 at 1 mm) by success rate.
  EXPECT_EQ(RankConfigurations(t, "target_error_mean_mm"), (std::vector<size_t>{3, 1, 0, 4, 2}));
  try {
    RankConfigurations(t, "speed");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "aggregate.csv: unknown objective speed");
  }
}

TEST_F(ReportTest, RunPageDataIsTheRunsFilesAndReportRedrawsTheSamePage) {
  const fs::path out = root_ / "run";
  const CliRun r = Cli("run scenarios/default.yaml --set scan.length_mm=30 --save images,masks --no-figures --quiet --out " +
                       out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "report.html"));
  const json result = json::parse(Read(out / "result.json"));
  PageKind kind;
  const json data = ReportPageData(out.string(), &kind);
  EXPECT_EQ(kind, PageKind::kRun);
  EXPECT_EQ(data["result"]["metrics"], result["metrics"]);
  EXPECT_EQ(data["result"]["timing_s"], result["timing_s"]);
  const json& frames = data["frames"]["frames"];
  ASSERT_EQ(frames.size(), result["frames"].get<size_t>());
  // Each frame's image exists, and its truth outlines filled back cover the exact labels of the
  // recorded sweep (sweep/masks, 16-bit vessel ids).
  for (size_t k = 0; k < frames.size(); k += 7) {
    const json& f = frames[k];
    ASSERT_TRUE(fs::exists(out / "report_data" / f["image"].get<std::string>())) << f["image"];
    char name[32];
    std::snprintf(name, sizeof(name), "%05d.png", f["frame"].get<int>());
    const cv::Mat labels = cv::imread((out / "sweep" / "masks" / name).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(labels.type(), CV_16UC1) << name;
    for (const json& t : f["truth"]) {
      const cv::Mat truth = labels == t["id"].get<int>();
      cv::Mat filled = cv::Mat::zeros(labels.size(), CV_8UC1);
      std::vector<std::vector<cv::Point>> ints;
      for (const auto& p : Polygons(t["path"].get<std::string>())) {
        ints.emplace_back();
        for (const auto& q : p) ints.back().push_back({static_cast<int>(q.x - 0.5), static_cast<int>(q.y - 0.5)});
      }
      cv::fillPoly(filled, ints, 255);
      cv::polylines(filled, ints, true, 255);
      cv::Mat both, either;
      cv::bitwise_and(truth, filled, both);
      cv::bitwise_or(truth, filled, either);
      EXPECT_GT(cv::countNonZero(both), 0.9 * cv::countNonZero(either)) << "frame " << k << " vessel " << t["id"];
    }
  }
  // The true centrelines, in W: the scored carina lies near one of them.
  ASSERT_TRUE(data["centrelines"].is_object());
  const json& carina = result["ground_truth"]["bifurcations"][0]["carina_mm"];
  double nearest = 1e9;
  for (const json& v : data["centrelines"]["vessels"])
    for (const json& p : v["points_mm"])
      nearest = std::min(nearest, std::hypot(p[0].get<double>() - carina[0].get<double>(),
                                             p[1].get<double>() - carina[1].get<double>(),
                                             p[2].get<double>() - carina[2].get<double>()));
  EXPECT_LT(nearest, 10.0);
  // The page: its data inline and parseable, the 3D bundle inline, nothing from the network.
  const std::string html = Read(out / "report.html");
  const std::string open_tag = "<script type=\"application/json\" id=\"bifurc-data\">";
  const size_t begin = html.find(open_tag);
  ASSERT_NE(begin, std::string::npos);
  const size_t end = html.find("</script>", begin);
  ASSERT_NE(end, std::string::npos);
  const std::string blob = html.substr(begin + open_tag.size(), end - begin - open_tag.size());
  EXPECT_EQ(blob.find('<'), std::string::npos);
  EXPECT_EQ(json::parse(blob)["result"]["metrics"], result["metrics"]);
  ASSERT_TRUE(HasPlottingLibrary()) << "plotly.js was missing at build time: run tools/setup.sh";
  EXPECT_NE(html.find("plotly.js (gl3d - minified)"), std::string::npos);
  EXPECT_EQ(html.find("<script src="), std::string::npos);
  EXPECT_EQ(html.find("<link rel=\"stylesheet\""), std::string::npos);
  // bifurc report redraws the page the run wrote, byte for byte.
  const std::string before = html;
  fs::remove(out / "report.html");
  const CliRun again = Cli("report --quiet " + out.string());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(Read(out / "report.html"), before);
}

TEST_F(ReportTest, FoldersThatAreNoResultAreOneLineAndExitTwo) {
  auto expect = [](const std::string& dir, const std::string& message) {
    const CliRun r = Cli("report " + dir);
    EXPECT_EQ(r.code, 2) << dir << ": " << r.err;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err, "bifurc: " + message + "\n");
    EXPECT_TRUE(r.out.empty()) << r.out;
  };
  expect((root_ / "missing").string(), (root_ / "missing").string() + ": no such folder");
  Write(root_ / "file.txt", "x");
  expect((root_ / "file.txt").string(), (root_ / "file.txt").string() + ": not a folder");
  fs::create_directories(root_ / "empty");
  expect((root_ / "empty").string(), (root_ / "empty").string() +
                                         ": not a bifurc output folder (no result.json; a run that failed or is still "
                                         "running has none)");
  Write(root_ / "bad" / "result.json", "{\"command\": ");
  const CliRun bad = Cli("report " + (root_ / "bad").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err.rfind("bifurc: " + (root_ / "bad" / "result.json").string() + ": not JSON (", 0), 0u) << bad.err;
  Write(root_ / "export" / "result.json", "{\"command\": \"export\"}");
  expect((root_ / "export").string(), (root_ / "export").string() +
                                          ": a `bifurc export` folder; report.html is written for run, suite and sweep folders");
  Write(root_ / "shard" / "result.json", "{\"command\": \"sweep\", \"shard\": 1, \"shards\": 3}");
  expect((root_ / "shard").string(), (root_ / "shard").string() +
                                         ": a shard of a sweep (shard 1 of 3); combine the shards with bifurc merge, which "
                                         "writes the sweep's report.html");
  // A run folder missing a file the page needs names it.
  Write(root_ / "run" / "result.json", "{\"command\": \"run\", \"metrics\": {}}");
  expect((root_ / "run").string(), (root_ / "run" / "tracks.csv").string() + ": cannot open file");
  EXPECT_FALSE(fs::exists(root_ / "run" / "report.html"));
}

}  // namespace
}  // namespace bifurc::report
