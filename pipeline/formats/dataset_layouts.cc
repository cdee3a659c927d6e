#include "pipeline/formats/dataset_layouts.h"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "pipeline/core/check.h"
#include "pipeline/core/image_io.h"

namespace bifurc::formats {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string NnUnetCaseId(const std::string& anatomy, int frame) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "_f%05d", frame);
  return anatomy + buf;
}

void WriteNnUnetFrame(const std::string& root, const DatasetFrame& f, const cv::Mat& bmode, const cv::Mat& mask) {
  BIFURC_CHECK(bmode.type() == CV_8UC1 && mask.type() == CV_8UC1 && bmode.size() == mask.size());
  const bool test = f.split == "test";
  const fs::path images = fs::path(root) / (test ? "imagesTs" : "imagesTr");
  const fs::path labels = fs::path(root) / (test ? "labelsTs" : "labelsTr");
  std::error_code ec;
  fs::create_directories(images, ec);
  fs::create_directories(labels, ec);
  if (ec) throw InputError(images.string() + ": cannot create directory: " + ec.message());
  const std::string id = NnUnetCaseId(f.anatomy, f.frame);
  cv::Mat label;
  cv::threshold(mask, label, 0, 1, cv::THRESH_BINARY);
  WritePng((images / (id + "_0000.png")).string(), bmode);
  WritePng((labels / (id + ".png")).string(), label);
}

json NnUnetDatasetJson(const std::vector<DatasetFrame>& frames, const std::string& classes) {
  int training = 0, test = 0;
  for (const DatasetFrame& f : frames) (f.split == "test" ? test : training) += 1;
  return {{"name", "BifurcVessels"},
          {"description", "bifurc dataset: simulated B-mode frames of femoral vessels with exact labels (" + classes +
                              "); case ids ANATOMY_fNNNNN, one anatomy per phantom and seed"},
          {"channel_names", {{"0", "B-mode"}}},
          {"labels", {{"background", 0}, {"vessel", 1}}},
          {"numTraining", training},
          {"numTest", test},
          {"file_ending", ".png"},
          {"overwrite_image_reader_writer", "NaturalImage2DIO"},
          {"reference", "docs/segmentation.md (bifurc)"}};
}

json NnUnetSplitsJson(const std::vector<DatasetFrame>& frames) {
  json train = json::array(), val = json::array();
  for (const DatasetFrame& f : frames) {
    if (f.split == "train") train.push_back(NnUnetCaseId(f.anatomy, f.frame));
    else if (f.split == "val") val.push_back(NnUnetCaseId(f.anatomy, f.frame));
  }
  return json::array({{{"train", train}, {"val", val}}});
}

json MonaiDatalistJson(const std::vector<DatasetFrame>& frames, const std::string& classes) {
  json training = json::array(), validation = json::array(), test = json::array();
  for (const DatasetFrame& f : frames) {
    json item{{"image", f.image}, {"label", f.mask}, {"anatomy", f.anatomy}, {"frame", f.frame}};
    (f.split == "train" ? training : f.split == "val" ? validation : test).push_back(item);
  }
  return {{"name", "BifurcVessels"},
          {"description", "bifurc dataset (" + classes + "): labels are 8-bit 0/255 masks; splits by anatomy"},
          {"modality", {{"0", "US"}}},
          {"labels", {{"0", "background"}, {"1", "vessel"}}},
          {"numTraining", training.size()},
          {"numTest", test.size()},
          {"training", training},
          {"validation", validation},
          {"test", test}};
}

}  // namespace bifurc::formats
