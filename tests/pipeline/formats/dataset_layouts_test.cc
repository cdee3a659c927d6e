#include "pipeline/formats/dataset_layouts.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>

#include "pipeline/core/image_io.h"
#include "tests/pipeline/formats/test_sweep.h"

namespace bifurc::formats {
namespace {

namespace fs = std::filesystem;

std::vector<DatasetFrame> Frames() {
  std::vector<DatasetFrame> f;
  const std::vector<std::pair<std::string, std::string>> anatomies{
      {"default-seed1", "train"}, {"default-seed2", "train"}, {"default-seed3", "val"}, {"pig-seed4", "test"}};
  for (const auto& [a, split] : anatomies)
    for (int k = 0; k < 3; ++k)
      f.push_back({a, 3 * k, split, "images/" + a + "/x.png", "masks/" + a + "/x.png"});
  return f;
}

// nnU-Net v2's raw layout (its documentation, dataset_format.md): imagesTr/{CASE}_{XXXX}.png
// with a 4-digit channel, labelsTr/{CASE}.png with consecutive integer labels, dataset.json
// with channel_names, labels (background 0), numTraining, file_ending.
TEST(DatasetLayouts, NnUnetFilesFollowItsNamingAndLabels) {
  const std::string dir = TestDir("nnunet");
  cv::Mat bmode(8, 9, CV_8UC1, cv::Scalar(40)), mask(8, 9, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(2, 2, 3, 3)) = 255;
  const std::vector<DatasetFrame> frames = Frames();
  for (const DatasetFrame& f : frames) WriteNnUnetFrame(dir, f, bmode, mask);
  const std::regex image_name(R"((.+)_(\d{4})\.png)");
  std::set<std::string> image_cases, label_cases;
  for (const auto& e : fs::directory_iterator(dir + "/imagesTr")) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    ASSERT_TRUE(std::regex_match(name, m, image_name)) << name;
    EXPECT_EQ(m[2], "0000");
    image_cases.insert(m[1]);
  }
  for (const auto& e : fs::directory_iterator(dir + "/labelsTr")) {
    label_cases.insert(e.path().stem().string());
    const cv::Mat l = ReadPng(e.path().string());
    double lo, hi;
    cv::minMaxLoc(l, &lo, &hi);
    EXPECT_EQ(lo, 0);
    EXPECT_EQ(hi, 1);
    EXPECT_EQ(cv::countNonZero(l), 9);
  }
  EXPECT_EQ(image_cases, label_cases);
  EXPECT_EQ(image_cases.size(), 9u);  // train and val: nnU-Net's imagesTr holds both
  EXPECT_TRUE(image_cases.count("default-seed3_f00006"));
  EXPECT_TRUE(fs::exists(dir + "/imagesTs/pig-seed4_f00000_0000.png"));
  const nlohmann::json d = NnUnetDatasetJson(frames, "vessels");
  EXPECT_EQ(d["channel_names"]["0"], "B-mode");
  EXPECT_EQ(d["labels"]["background"], 0);
  EXPECT_EQ(d["labels"]["vessel"], 1);
  EXPECT_EQ(d["numTraining"], 9);
  EXPECT_EQ(d["file_ending"], ".png");
  // One fold whose validation cases are exactly the val anatomy's: no anatomy on both sides.
  const nlohmann::json s = NnUnetSplitsJson(frames);
  ASSERT_EQ(s.size(), 1u);
  std::set<std::string> train_anatomies, val_anatomies;
  for (const auto& c : s[0]["train"]) train_anatomies.insert(c.get<std::string>().substr(0, c.get<std::string>().rfind("_f")));
  for (const auto& c : s[0]["val"]) val_anatomies.insert(c.get<std::string>().substr(0, c.get<std::string>().rfind("_f")));
  EXPECT_EQ(val_anatomies, std::set<std::string>{"default-seed3"});
  EXPECT_EQ(train_anatomies, (std::set<std::string>{"default-seed1", "default-seed2"}));
  fs::remove_all(dir);
}

// MONAI's decathlon datalist (monai.data.load_decathlon_datalist): lists under "training",
// "validation", "test" of {"image", "label"} paths relative to the file.
TEST(DatasetLayouts, MonaiDatalistHasTheDecathlonKeys) {
  const nlohmann::json j = MonaiDatalistJson(Frames(), "vessels");
  EXPECT_EQ(j["training"].size(), 6u);
  EXPECT_EQ(j["validation"].size(), 3u);
  EXPECT_EQ(j["test"].size(), 3u);
  EXPECT_EQ(j["numTraining"], 6);
  for (const char* key : {"training", "validation", "test"})
    for (const auto& item : j[key]) {
      EXPECT_TRUE(item["image"].is_string());
      EXPECT_TRUE(item["label"].is_string());
    }
  EXPECT_EQ(j["test"][0]["image"], "images/pig-seed4/x.png");
}

}  // namespace
}  // namespace bifurc::formats
